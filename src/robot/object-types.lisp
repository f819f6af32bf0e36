;;;; The object types of the scenarios: their URDF models, sizes and masses.

(in-package #:cram-xform.robot)

(defparameter *object-types*
  '(:cup :milk :breakfast-cereal :spoon :bowl :tray :tray-base)
  "The object types the PR2 knows, each modelled by urdf/objects/<type>.urdf.")

(defparameter *object-urdf-directory*
  (asdf:system-relative-pathname "cram-xform/robot" "urdf/objects/")
  "Where the object types' URDF files are.")

(defvar *object-type-descriptions* (make-hash-table)
  "The loaded `urdf-description' of each object type, by type.")

(defvar *object-type-lock* (sb-thread:make-mutex :name "object type descriptions")
  "Guards `*object-type-descriptions*'.")

(defun check-object-type (type)
  "Signal an error naming TYPE unless it is one of `*object-types*'."
  (unless (member type *object-types*)
    (error "~s is no known object type; the types are ~{~(~s~)~^, ~}." type *object-types*)))

(defun object-type-urdf-pathname (type)
  "The URDF file modelling objects of TYPE: one link, named after the type, with
a mesh visual and primitive collisions, its frame at the centre of its bounding
box (the cup's at the centre of its cylinder)."
  (check-object-type type)
  (merge-pathnames (make-pathname :name (string-downcase (symbol-name type)) :type "urdf")
                   *object-urdf-directory*))

(defun object-type-description (type)
  "The `urdf-description' of objects of TYPE, loaded once."
  (check-object-type type)
  (sb-thread:with-mutex (*object-type-lock*)
    (or (gethash type *object-type-descriptions*)
        (setf (gethash type *object-type-descriptions*)
              (ffi:load-urdf (object-type-urdf-pathname type))))))

(defun object-type-link (type)
  "The one link of TYPE's model."
  (aref (ffi:urdf-description-links (object-type-description type)) 0))

(defun object-type-mass (type)
  "The mass of an object of TYPE in kg."
  (ffi:urdf-link-mass (object-type-link type)))

(defun geometry-corners (geometry)
  "The corners (lists x y z) of the box around GEOMETRY, in its link's frame."
  (destructuring-bind (x y z qx qy qz qw) (ffi:urdf-geometry-origin geometry)
    (let* ((size (ffi:urdf-geometry-size geometry))
           (half (ecase (ffi:urdf-geometry-type geometry)
                   (:box (mapcar (lambda (edge) (/ edge 2)) size))
                   (:cylinder (list (first size) (first size) (/ (second size) 2)))
                   (:sphere (list (first size) (first size) (first size)))))
           (rotation (cl-tf:make-quaternion qx qy qz qw))
           (origin (cl-tf:make-3d-vector x y z)))
      (loop for sx in '(-1 1)
            append (loop for sy in '(-1 1)
                         append (loop for sz in '(-1 1)
                                      collect (let ((corner (cl-tf:v+ origin
                                                                      (cl-tf:rotate rotation
                                                                                    (cl-tf:make-3d-vector
                                                                                     (* sx (first half))
                                                                                     (* sy (second half))
                                                                                     (* sz (third half)))))))
                                                (list (cl-tf:x corner) (cl-tf:y corner) (cl-tf:z corner)))))))))

(defun object-type-bounds (type)
  "The axis-aligned box around TYPE's collision geometry in its own frame, as
two lists: the minimum x y z and the maximum x y z."
  (let ((corners (loop for geometry in (ffi:urdf-link-collisions (object-type-link type))
                       append (geometry-corners geometry))))
    (values (loop for axis below 3 collect (reduce #'min corners :key (lambda (c) (nth axis c))))
            (loop for axis below 3 collect (reduce #'max corners :key (lambda (c) (nth axis c)))))))

(defun object-type-surface-height (type x y)
  "The height, in the frame of an object of TYPE, of the top of its collision
geometry over the point X Y of that frame: what stands on the object there
stands at this height; NIL when none of its geometry is under X Y."
  (loop for geometry in (ffi:urdf-link-collisions (object-type-link type))
        for corners = (geometry-corners geometry)
        when (and (<= (reduce #'min corners :key #'first) x (reduce #'max corners :key #'first))
                  (<= (reduce #'min corners :key #'second) y (reduce #'max corners :key #'second)))
          maximize (reduce #'max corners :key #'third) into top
          and count t into under
        finally (return (and (plusp under) top))))

(defun object-type-dimensions (type)
  "The size of TYPE's bounding box along its x, y and z, a cl-tf 3d-vector."
  (multiple-value-bind (minimum maximum) (object-type-bounds type)
    (apply #'cl-tf:make-3d-vector (mapcar #'- maximum minimum))))

(defun object-type-bottom-height (type)
  "How far above its bottom an object of TYPE has its frame: standing upright on
a surface at height H, its frame is at H plus this."
  (- (third (object-type-bounds type))))

(defun standing-pose (type surface-height x y &key (yaw 0d0))
  "The pose in the map of an object of TYPE standing upright at X Y on a surface
whose top is at SURFACE-HEIGHT, turned by YAW about z."
  (cl-tf:make-pose (cl-tf:make-3d-vector x y (+ surface-height (object-type-bottom-height type)))
                   (cl-tf:axis-angle->quaternion (cl-tf:make-3d-vector 0 0 1) yaw)))
