;;;; The readers x, y, z and w, shared by 3d-vectors and quaternions as in CRAM.

(in-package #:cram-xform.transforms)

(declaim (inline x y z w))

(defun x (object)
  "The x coordinate of the 3d-vector or quaternion OBJECT."
  (etypecase object
    (3d-vector (3d-vector-x object))
    (quaternion (quaternion-x object))))

(defun y (object)
  "The y coordinate of the 3d-vector or quaternion OBJECT."
  (etypecase object
    (3d-vector (3d-vector-y object))
    (quaternion (quaternion-y object))))

(defun z (object)
  "The z coordinate of the 3d-vector or quaternion OBJECT."
  (etypecase object
    (3d-vector (3d-vector-z object))
    (quaternion (quaternion-z object))))

(defun w (quaternion)
  "The scalar part w of QUATERNION."
  (quaternion-w quaternion))
