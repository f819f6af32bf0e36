;;;; URDF objects (robots and environments): one body per link, joint states within limits, link poses by forward kinematics.

(in-package #:cram-xform.world)

(defclass robot-object (object)
  ((urdf :initarg :urdf :reader urdf
         :documentation "The object's `ffi:urdf-description'.")
   (links :initarg :links :reader link-table
          :documentation "Link indices by link name.")
   (joints :initarg :joints :reader joint-table
           :documentation "URDF joints by joint name.")
   (body-links :initarg :body-links :reader body-links
               :documentation "The link index of each body, in body order.")
   (root-pose :initform (cl-tf:make-identity-pose) :accessor root-pose
              :documentation "The root link's pose in the world, a cl-tf pose.")
   (joint-positions :initarg :joint-positions :accessor joint-positions
                    :documentation "The position of each joint variable of the kinematic model.")
   (link-poses :initarg :link-poses :accessor link-poses
               :documentation "Every link's pose relative to the root link (7 doubles each)."))
  (:documentation "An object made from a URDF: a robot, or an environment such as
a kitchen with doors and drawers, with a body for each collision geometry of
each link.  Its pose is its root link's."))

(defun kinematic-model (robot)
  "The `ffi:kinematic-model' of ROBOT's URDF."
  (ffi:urdf-description-kinematic-model (urdf robot)))

;;; Shapes of links

(defun geometry-shape (geometry)
  "The collision shape of the `ffi:urdf-geometry' GEOMETRY."
  (let ((size (ffi:urdf-geometry-size geometry)))
    (ecase (ffi:urdf-geometry-type geometry)
      (:box (apply #'box-shape size))
      (:cylinder (cylinder-shape (first size) (second size)))
      (:sphere (sphere-shape (first size)))
      (:mesh
       (unless (ffi:urdf-geometry-mesh-found-p geometry)
         (error 'ffi:mesh-file-error :path (ffi:urdf-geometry-mesh-file geometry)
                                     :function 'geometry-shape :status :cxb-file-error
                                     :message (format nil "the mesh file ~a (~a) does not exist"
                                                      (ffi:urdf-geometry-mesh-file geometry)
                                                      (ffi:urdf-geometry-mesh-uri geometry))))
       (mesh-shape (ffi:urdf-geometry-mesh-file geometry)
                   :scale (ffi:urdf-geometry-mesh-scale geometry))))))

(defun link-body-specs (link)
  "The body specs of the `ffi:urdf-link' LINK: one per collision geometry, at
its origin in the link's frame.  Separate bodies rather than a compound keep
contact queries cheap: Bullet makes an algorithm per child for every compound
it tests."
  (let ((color (some #'ffi:urdf-geometry-color (ffi:urdf-link-visuals link))))
    (mapcar (lambda (geometry)
              (make-body-spec (ffi:urdf-link-name link) (geometry-shape geometry) :static 0d0
                              (ffi:to-double-array (ffi:urdf-geometry-origin geometry)) color))
            (ffi:urdf-link-collisions link))))

;;; Making URDF objects

(defun ensure-urdf-description (urdf search-path missing-meshes)
  "URDF as a `ffi:urdf-description': itself, or loaded from the file it names."
  (etypecase urdf
    (ffi:urdf-description urdf)
    ((or string pathname)
     (ffi:load-urdf urdf :search-path search-path :missing-meshes missing-meshes))))

(defmethod add-object ((world bt-reasoning-world) (type (eql :urdf)) name pose
                       &key urdf search-path (missing-meshes :error) joint-states)
  (check-new-name world name)
  (let* ((description (ensure-urdf-description urdf search-path missing-meshes))
         (model (ffi:urdf-description-kinematic-model description))
         (links (make-hash-table :test #'equal))
         (joints (make-hash-table :test #'equal))
         (specs '())
         (body-links '()))
    (loop for link across (ffi:urdf-description-links description)
          do (setf (gethash (ffi:urdf-link-name link) links) (ffi:urdf-link-index link))
             (dolist (spec (link-body-specs link))
               (push spec specs)
               (push (ffi:urdf-link-index link) body-links)))
    (loop for joint across (ffi:urdf-description-joints description)
          do (setf (gethash (ffi:urdf-joint-name joint) joints) joint))
    (let* ((positions (ffi:clamp-joint-positions model (ffi:make-joint-positions model)))
           (robot (make-instance 'robot-object
                                 :name name :world world :object-id (allocate-object-id world)
                                 :body-specs (nreverse specs) :urdf description
                                 :links links :joints joints
                                 :body-links (coerce (nreverse body-links) 'vector)
                                 :joint-positions positions
                                 :link-poses (ffi:compute-link-poses model positions))))
      (register-object world robot)
      (setf (root-pose robot) (ensure-pose pose))
      (if joint-states
          (set-robot-state-from-joints joint-states robot)
          (place-object robot (root-pose robot)))
      robot)))

;;; Poses

(defmethod pose ((robot robot-object))
  (root-pose robot))

(defmethod place-object ((robot robot-object) pose)
  (setf (root-pose robot) pose)
  (let* ((bodies (object-bodies robot))
         (root (pose->array pose))
         (link-poses (link-poses robot))
         (link-pose (ffi:make-double-array 7))
         (poses (ffi:make-double-array (* 7 (length bodies)))))
    (loop for spec in (body-specs robot)
          for link across (body-links robot)
          for start from 0 by 7
          do (compose-poses root 0 link-poses (* 7 link) link-pose 0)
             (compose-poses link-pose 0 (body-spec-offset spec) 0 poses start))
    (when (plusp (length bodies))
      (ffi:set-bodies-poses bodies poses))))

(defun link-index (robot link-name)
  "The index of ROBOT's link LINK-NAME; an `unknown-link-error' when there is none."
  (or (gethash link-name (link-table robot))
      (error 'unknown-link-error :object (name robot) :link link-name)))

(defun link-pose (robot link-name)
  "The pose of ROBOT's link LINK-NAME in the world, a cl-tf pose."
  (let ((robot (find-object robot))
        (pose (ffi:make-double-array 7)))
    (compose-poses (pose->array (root-pose robot)) 0 (link-poses robot)
                   (* 7 (link-index robot link-name)) pose 0)
    (array->pose pose)))

(defmethod attachment-frame ((robot robot-object) link)
  (if link (link-pose robot link) (root-pose robot)))

(defun link-names (robot)
  "The names of ROBOT's links, the root first."
  (map 'list #'ffi:urdf-link-name (ffi:urdf-description-links (urdf (find-object robot)))))

(defun joint-names (robot)
  "The names of ROBOT's joints."
  (map 'list #'ffi:urdf-joint-name (ffi:urdf-description-joints (urdf (find-object robot)))))

;;; Joint states

(defun find-joint (robot joint-name)
  "ROBOT's `ffi:urdf-joint' JOINT-NAME; an `unknown-joint-error' when there is none."
  (or (gethash joint-name (joint-table robot))
      (error 'unknown-joint-error :object (name robot) :joint joint-name)))

(defun joint-state (robot joint-name)
  "The position of ROBOT's joint JOINT-NAME (rad or m; mimic joints follow
their masters, fixed joints are 0)."
  (let* ((robot (find-object robot))
         (joint (find-joint robot joint-name))
         (model (kinematic-model robot))
         (variable (ffi:kinematic-variable-index model joint-name :errorp nil)))
    (if variable
        (aref (joint-positions robot) variable)
        (aref (ffi:all-joint-positions model (joint-positions robot)) (ffi:urdf-joint-index joint)))))

(defun joint-variable (robot joint-name)
  "The variable index of ROBOT's joint JOINT-NAME, which must be settable."
  (let* ((joint (find-joint robot joint-name))
         (variable (ffi:kinematic-variable-index (kinematic-model robot) joint-name :errorp nil)))
    (or variable
        (error 'joint-error
               :object (name robot) :joint joint-name
               :message (if (ffi:urdf-joint-mimic-joint joint)
                            (format nil "it mimics the joint ~s; set that one"
                                    (ffi:urdf-joint-name
                                     (aref (ffi:urdf-description-joints (urdf robot))
                                           (ffi:urdf-joint-mimic-joint joint))))
                            (format nil "a ~(~a~) joint has no position to set"
                                    (ffi:urdf-joint-type joint)))))))

(defun joint-limits (robot joint-name)
  "The lower and upper limits of ROBOT's joint JOINT-NAME, as two values (NIL
NIL for a joint without limits)."
  (let ((joint (find-joint (find-object robot) joint-name)))
    (if (ffi:urdf-joint-limits-p joint)
        (values (ffi:urdf-joint-lower joint) (ffi:urdf-joint-upper joint))
        (values nil nil))))

(defun clamp-joint-value (robot variable value)
  "VALUE for ROBOT's joint VARIABLE, moved into the joint's limits."
  (let ((model (kinematic-model robot))
        (value (float value 1d0)))
    (if (= 1 (bit (ffi:kinematic-model-continuous model) variable))
        value
        (max (aref (ffi:kinematic-model-lower-limits model) variable)
             (min (aref (ffi:kinematic-model-upper-limits model) variable) value)))))

(defun update-robot-links (robot)
  "Recompute ROBOT's link poses for its joint positions and move its bodies and
the objects attached to it."
  (ffi:compute-link-poses (kinematic-model robot) (joint-positions robot) (link-poses robot))
  (place-object robot (root-pose robot))
  (move-attached-objects robot))

(defun set-robot-state-from-joints (joint-states robot)
  "Set the joints of ROBOT (an object or a name) from JOINT-STATES, a list of
(name value) or (name . value), each clamped into its limits, as CRAM's
function of that name.  Mimic joints follow."
  (let* ((robot (find-object robot))
         (positions (copy-seq (joint-positions robot))))
    (dolist (entry joint-states)
      (destructuring-bind (name . value) entry
        (let ((variable (joint-variable robot name)))
          (setf (aref positions variable)
                (clamp-joint-value robot variable (if (consp value) (first value) value))))))
    (setf (joint-positions robot) positions)
    (update-robot-links robot)
    robot))

(defun (setf joint-state) (value robot joint-name)
  "Set ROBOT's joint JOINT-NAME to VALUE, clamped into its limits."
  (set-robot-state-from-joints (list (cons joint-name value)) robot)
  value)

(defun joint-states (robot)
  "The positions of ROBOT's settable joints, as an alist (name . value)."
  (let* ((robot (find-object robot))
         (model (kinematic-model robot)))
    (loop for name across (ffi:kinematic-model-variable-names model)
          for value across (joint-positions robot)
          collect (cons name value))))

(setf (documentation 'urdf 'function) "The URDF object's `ffi:urdf-description'.")
