;;;; Objects: named things made of rigid bodies, their poses, items with types, and add-object for primitives and meshes.

(in-package #:cram-xform.world)

(defstruct (body-spec (:constructor make-body-spec (name shape kind mass offset color)))
  "How to make one body of an object: its SHAPE, KIND (:static, :dynamic or
:kinematic), MASS, OFFSET (a pose array: where it sits in its frame) and COLOR."
  (name nil)
  (shape nil :type ffi:collision-shape)
  (kind :static :type keyword)
  (mass 0d0 :type double-float)
  (offset nil :type pose-array)
  (color nil :type list))

(defclass object ()
  ((name :initarg :name :reader name
         :documentation "The object's name, as CRAM's: usually a keyword.")
   (world :initarg :world :reader world
          :documentation "The world the object is in, NIL once removed.")
   (object-id :initarg :object-id :reader object-id
              :documentation "The object's pixels' id in segmentations.")
   (body-specs :initarg :body-specs :reader body-specs
               :documentation "How to make its bodies, so that it can be put back.")
   (bodies :initform (ffi:body-handle-array '()) :accessor object-bodies
           :documentation "The handles of its bodies, in BODY-SPECS' order.")
   (attachment :initform nil :accessor object-attachment
               :documentation "The `attachment' this object follows, or NIL.")
   (attached-objects :initform '() :accessor attached-objects
                     :documentation "The names of the objects attached to this one."))
  (:documentation "A named object of a world, made of rigid bodies."))

;; Where an object hangs when attached (attachments.lisp attaches and moves).
(defstruct (attachment (:constructor make-attachment (parent link offset)))
  "Where an object hangs: its PARENT object, the LINK of the parent (or NIL for
the parent's own frame), and its OFFSET, its cl-tf pose in that frame."
  (parent nil :type object)
  (link nil :type (or null string))
  (offset nil :type cl-tf:pose))

(setf (documentation 'attachment-parent 'function) "The object the attached object follows."
      (documentation 'attachment-link 'function)
      "The link of the parent the attached object follows, or NIL for the parent itself."
      (documentation 'attachment-offset 'function)
      "The attached object's pose in the frame it follows.")

(defclass item (object)
  ((types :initarg :types :reader item-types
          :documentation "The item's types, keywords such as :cup."))
  (:documentation "A movable object with types: a box, a cup, a tray."))

(defun item-type (item)
  "The first of ITEM's types."
  (first (item-types item)))

(defmethod print-object ((object object) stream)
  (print-unreadable-object (object stream :type t)
    (format stream "~s" (name object))))

;;; Bodies

(defun make-object-bodies (object)
  "Make the bodies of OBJECT from its body specs, at the world's origin: placing
the object puts them where they belong."
  (let* ((world (world object))
         (physics (physics-world world)))
    (setf (object-bodies object)
          (ffi:body-handle-array
           (loop for spec in (body-specs object)
                 collect (let ((body (ffi:make-rigid-body physics (body-spec-shape spec)
                                                          :kind (body-spec-kind spec)
                                                          :mass (body-spec-mass spec))))
                           (ffi:set-body-object-id body (object-id object))
                           (when (body-spec-color spec)
                             (ffi:set-body-color body (body-spec-color spec)))
                           (setf (gethash body (body-owners world)) object)
                           body))))))

(defun destroy-object-bodies (object)
  "Destroy OBJECT's bodies."
  (let ((world (world object)))
    (loop for body across (object-bodies object)
          do (remhash body (body-owners world))
             (ffi:destroy-rigid-body body))
    (setf (object-bodies object) (ffi:body-handle-array '()))))

(defun register-object (world object)
  "Put OBJECT into WORLD under its name, with its bodies."
  (setf (gethash (name object) (object-table world)) object
        (object-order world) (cons object (object-order world)))
  (make-object-bodies object)
  object)

(defun check-new-name (world name)
  "Signal an `object-exists-error' when WORLD already has an object named NAME."
  (when (object world name)
    (error 'object-exists-error :name name)))

(defun allocate-object-id (world)
  "A new segmentation id of WORLD."
  (prog1 (next-object-id world)
    (incf (next-object-id world))))

;;; Poses

(defgeneric pose (object)
  (:documentation "The pose of OBJECT in the world, a cl-tf pose."))

(defgeneric place-object (object pose)
  (:documentation "Put OBJECT at POSE (a cl-tf pose) with its bodies, without
touching its attachment."))

(defmethod pose ((object object))
  (array->pose (ffi:body-pose (aref (object-bodies object) 0))))

(defmethod pose ((name symbol))
  (pose (find-object name)))

(defmethod place-object ((object object) pose)
  (let* ((bodies (object-bodies object))
         (frame (pose->array pose))
         (poses (ffi:make-double-array (* 7 (length bodies)))))
    (loop for spec in (body-specs object)
          for start from 0 by 7
          do (compose-poses frame 0 (body-spec-offset spec) 0 poses start))
    (ffi:set-bodies-poses bodies poses)))

(defgeneric (setf pose) (new-pose object)
  (:documentation "Move OBJECT to NEW-POSE (a cl-tf pose or a list, see
`ensure-pose'); the objects attached to it follow.  An attached object stays
attached, now at its new place relative to its parent."))

(defmethod (setf pose) (new-pose (object object))
  (let ((pose (ensure-pose new-pose)))
    (place-object object pose)
    (move-attached-objects object)
    (when (object-attachment object)
      (remember-attachment-offset object))
    new-pose))

(defmethod (setf pose) (new-pose (name symbol))
  (setf (pose (find-object name)) new-pose))

(defun object-pose (name &optional (world *current-bullet-world*))
  "The pose of the object of WORLD named NAME (an `unknown-object-error' when
there is none)."
  (pose (find-object name world)))

(defun object-mass (object)
  "The total mass of OBJECT's bodies in kg."
  (reduce #'+ (body-specs object) :key #'body-spec-mass))

(defun aabb (object)
  "The axis-aligned bounding box of OBJECT's bodies in the world, as two values:
its lower and its upper corner, cl-tf 3d-vectors."
  (let* ((object (find-object object (world object)))
         (boxes (ffi:bodies-aabbs (object-bodies object)))
         (lower (list most-positive-double-float most-positive-double-float
                      most-positive-double-float))
         (upper (list most-negative-double-float most-negative-double-float
                      most-negative-double-float)))
    (loop for start from 0 below (length boxes) by 6
          do (setf lower (loop for axis below 3
                               collect (min (nth axis lower) (aref boxes (+ start axis))))
                   upper (loop for axis below 3
                               collect (max (nth axis upper) (aref boxes (+ start 3 axis))))))
    (values (apply #'cl-tf:make-3d-vector lower) (apply #'cl-tf:make-3d-vector upper))))

;;; Adding and removing

(defgeneric add-object (world type name pose &key &allow-other-keys)
  (:documentation "Add to WORLD an object of TYPE named NAME at POSE (a cl-tf
pose or a list, see `ensure-pose') and return it, as CRAM's btr:add-object:
:box (:size (x y z), :mass, :color, :types), :sphere (:radius ...),
:cylinder (:radius, :height ...), :static-plane (:normal, :constant), :mesh
(:mesh file, :scale, :shape :convex-hull or :triangle-mesh ...) and :urdf
(:urdf description or file, :search-path ...).  A MASS of 0 makes a static
object.  An `object-exists-error' when NAME is taken."))

(defmethod add-object ((world bt-reasoning-world) type name pose &key)
  (declare (ignore pose))
  (world-error "Cannot add ~s: ~s is not a type of object add-object knows." name type))

(defun make-item (world name pose shape &key (mass 0) color types (default-type :item))
  "Add the item NAME of one body of SHAPE to WORLD at POSE."
  (check-new-name world name)
  (let* ((mass (float mass 1d0))
         (spec (make-body-spec name shape (if (plusp mass) :dynamic :static) mass
                               (pose->array (cl-tf:make-identity-pose))
                               (and color (coerce color 'list))))
         (item (make-instance 'item :name name :world world :object-id (allocate-object-id world)
                                    :body-specs (list spec)
                                    :types (or (alexandria:ensure-list types)
                                               (list default-type)))))
    (register-object world item)
    (place-object item (ensure-pose pose))
    item))

(defmethod add-object ((world bt-reasoning-world) (type (eql :box)) name pose
                       &key (size '(0.1d0 0.1d0 0.1d0)) (mass 0) color types)
  (destructuring-bind (x y z) (coerce size 'list)
    (make-item world name pose (box-shape x y z)
               :mass mass :color color :types types :default-type :box)))

(defmethod add-object ((world bt-reasoning-world) (type (eql :sphere)) name pose
                       &key (radius 0.05d0) (mass 0) color types)
  (make-item world name pose (sphere-shape radius)
             :mass mass :color color :types types :default-type :sphere))

(defmethod add-object ((world bt-reasoning-world) (type (eql :cylinder)) name pose
                       &key (radius 0.05d0) (height 0.1d0) (mass 0) color types)
  (make-item world name pose (cylinder-shape radius height)
             :mass mass :color color :types types :default-type :cylinder))

(defmethod add-object ((world bt-reasoning-world) (type (eql :static-plane)) name pose
                       &key (normal '(0 0 1)) (constant 0) color)
  (make-item world name pose (plane-shape normal constant)
             :color color :types '(:static-plane)))

(defmethod add-object ((world bt-reasoning-world) (type (eql :mesh)) name pose
                       &key mesh (scale 1) (mass 0) color types (shape :convex-hull))
  (unless (or (stringp mesh) (pathnamep mesh))
    (world-error "Cannot add the mesh ~s: :mesh ~s is not a file name." name mesh))
  (check-new-name world name)
  (make-item world name pose (mesh-shape mesh :scale scale :kind shape)
             :mass mass :color color :types types :default-type :mesh))

(defun remove-object (world name)
  "Remove the object named NAME (or the object NAME) from WORLD, detaching it
from what it follows and what follows it."
  (let ((object (find-object name world)))
    (detach-all-objects object)
    (when (object-attachment object)
      (detach-object (attachment-parent (object-attachment object)) object))
    (destroy-object-bodies object)
    (remhash (name object) (object-table world))
    (setf (object-order world) (remove object (object-order world))
          (slot-value object 'world) nil)
    object))

(setf (documentation 'name 'function) "The object's name."
      (documentation 'world 'function) "The world the object is in, NIL once removed."
      (documentation 'object-id 'function) "The id of the object's pixels in segmentations."
      (documentation 'object-bodies 'function) "The handles of the object's bodies."
      (documentation 'item-types 'function) "The item's types, keywords such as :cup."
      (documentation 'object-attachment 'function)
      "The `attachment' the object follows, or NIL."
      (documentation 'attached-objects 'function)
      "The names of the objects attached to the object.")
