;;;; Rigid bodies: handles owned by their physics world, with poses, states, kinds, mass and filters.

(in-package #:cram-xform.ffi)

;;; A body is its handle, an (unsigned-byte 64): its world owns and frees it,
;;; so it needs no finalizer.  Batched calls take handle vectors, which
;;; `body-handle-array' makes.

(deftype body-handle-array (&optional (length '*))
  "A simple vector of body handles, as the batched calls take them."
  `(simple-array (unsigned-byte 64) (,length)))

(defun body-handle-array (handles)
  "HANDLES, a sequence of body handles, as a `body-handle-array'."
  (if (typep handles 'body-handle-array)
      handles
      (map 'body-handle-array #'identity handles)))

(defparameter *body-kinds* '(:static :dynamic :kinematic)
  "The body kinds, in the order of their codes.")

(defparameter *activation-states*
  '(:active :sleeping :wants-deactivation :always-active :simulation-disabled)
  "The activation states, in the order of their codes from 1.")

(defun body-kind-code (kind)
  "The code of the body kind KIND."
  (or (position kind *body-kinds*)
      (error "~s is not a body kind (one of ~{~s~^ ~})." kind *body-kinds*)))

(defun make-rigid-body (world shape &key (kind :static) (mass 0) (pose '(0 0 0 0 0 0 1)))
  "A new body of SHAPE in the physics world WORLD: KIND is :static, :dynamic
(MASS > 0) or :kinematic, POSE 7 reals.  Returns its handle."
  (let ((values (to-double-array pose)))
    (with-double-pointers ((pointer values))
      (with-out-handle (out)
        (check-status (%body-create (physics-world-handle world) (collision-shape-handle shape)
                                    (body-kind-code kind) (float mass 1d0) pointer out))))))

(defun destroy-rigid-body (body)
  "Remove the body BODY from its world and free it."
  (check-status (%body-destroy body)))

(defun body-pose (body)
  "The pose of BODY, a double array x y z qx qy qz qw."
  (let ((pose (make-double-array 7)))
    (with-double-pointers ((pointer pose))
      (check-status (%body-get-pose body pointer)))
    pose))

(defun (setf body-pose) (pose body)
  "Teleport BODY to POSE (7 reals)."
  (let ((values (to-double-array pose)))
    (with-double-pointers ((pointer values))
      (check-status (%body-set-pose body pointer))))
  pose)

(defun bodies-poses (bodies &optional poses)
  "The poses of BODIES (a `body-handle-array'), 7 doubles each, in POSES or a new double array."
  (let ((poses (or poses (make-double-array (* 7 (length bodies))))))
    (with-double-pointers ((pointer poses))
      (cffi:with-pointer-to-vector-data (handles bodies)
        (check-status (%bodies-get-poses (length bodies) handles pointer))))
    poses))

(defun set-bodies-poses (bodies poses)
  "Teleport each of BODIES (a `body-handle-array') to its pose in POSES (7 doubles each)."
  (with-double-pointers ((pointer poses))
    (cffi:with-pointer-to-vector-data (handles bodies)
      (check-status (%bodies-set-poses (length bodies) handles pointer)))))

(defun bodies-states (bodies)
  "The states of BODIES (a `body-handle-array'): `+body-state-doubles+' doubles
each, which `set-bodies-states' restores bit for bit."
  (let ((states (make-double-array (* +body-state-doubles+ (length bodies)))))
    (with-double-pointers ((pointer states))
      (cffi:with-pointer-to-vector-data (handles bodies)
        (check-status (%bodies-get-states (length bodies) handles pointer))))
    states))

(defun set-bodies-states (bodies states)
  "Put BODIES back into STATES, as `bodies-states' returned them."
  (with-double-pointers ((pointer states))
    (cffi:with-pointer-to-vector-data (handles bodies)
      (check-status (%bodies-set-states (length bodies) handles pointer)))))

(defun body-velocity (body)
  "The linear then angular velocity of BODY, a double array of 6."
  (let ((velocity (make-double-array 6)))
    (with-double-pointers ((pointer velocity))
      (check-status (%body-get-velocity body pointer)))
    velocity))

(defun (setf body-velocity) (velocity body)
  "Set the linear and angular velocity of the dynamic BODY (6 reals)."
  (let ((values (to-double-array velocity)))
    (with-double-pointers ((pointer values))
      (check-status (%body-set-velocity body pointer))))
  velocity)

(defun body-kind (body)
  "The kind of BODY: :static, :dynamic or :kinematic."
  (cffi:with-foreign-object (kind :int32)
    (check-status (%body-get-kind body kind))
    (nth (cffi:mem-ref kind :int32) *body-kinds*)))

(defun (setf body-kind) (kind body)
  "Make BODY KIND (:static, :dynamic or :kinematic), keeping its mass and pose."
  (check-status (%body-set-kind body (body-kind-code kind)))
  kind)

(defun body-mass (body)
  "The mass of BODY in kg."
  (cffi:with-foreign-object (mass :double)
    (check-status (%body-get-mass body mass))
    (cffi:mem-ref mass :double)))

(defun (setf body-mass) (mass body)
  "Set the mass of BODY (its inertia follows from its shape)."
  (check-status (%body-set-mass body (float mass 1d0)))
  mass)

(defun set-body-material (body &key (friction 0.5d0) (rolling-friction 0d0) (restitution 0d0))
  "Set the FRICTION, ROLLING-FRICTION and RESTITUTION of BODY."
  (check-status (%body-set-material body (float friction 1d0) (float rolling-friction 1d0)
                                    (float restitution 1d0))))

(defun body-activation (body)
  "The activation state of BODY, one of `*activation-states*'."
  (cffi:with-foreign-object (state :int32)
    (check-status (%body-get-activation body state))
    (nth (1- (cffi:mem-ref state :int32)) *activation-states*)))

(defun (setf body-activation) (state body)
  "Set the activation state of BODY to STATE, one of `*activation-states*'."
  (let ((code (position state *activation-states*)))
    (unless code
      (error "~s is not an activation state (one of ~{~s~^ ~})." state *activation-states*))
    (check-status (%body-set-activation body (1+ code))))
  state)

(defun body-collision-filter (body)
  "The collision group and mask of BODY, as two values."
  (cffi:with-foreign-objects ((group :int32) (mask :int32))
    (check-status (%body-get-collision-filter body group mask))
    (values (cffi:mem-ref group :int32) (cffi:mem-ref mask :int32))))

(defun set-body-collision-filter (body group mask)
  "Put BODY into the collision GROUP colliding with the groups of MASK."
  (check-status (%body-set-collision-filter body group mask)))

(defun body-aabb (body)
  "The bounding box of BODY: a double array min x y z, max x y z."
  (let ((aabb (make-double-array 6)))
    (with-double-pointers ((pointer aabb))
      (check-status (%body-get-aabb body pointer)))
    aabb))

(defun bodies-aabbs (bodies)
  "The bounding boxes of BODIES (a `body-handle-array'), 6 doubles each."
  (let ((aabbs (make-double-array (* 6 (length bodies)))))
    (with-double-pointers ((pointer aabbs))
      (cffi:with-pointer-to-vector-data (handles bodies)
        (check-status (%bodies-get-aabbs (length bodies) handles pointer))))
    aabbs))

(defun body-world-handle (body)
  "The handle of the physics world BODY is in."
  (with-out-handle (out) (check-status (%body-get-world body out))))
