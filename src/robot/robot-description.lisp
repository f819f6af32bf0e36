;;;; The PR2's URDF description and kinematic model, loaded once from urdf/pr2.urdf.

(in-package #:cram-xform.robot)

(defparameter *pr2-urdf-pathname*
  (asdf:system-relative-pathname "cram-xform/robot" "urdf/pr2.urdf")
  "The PR2's URDF file.")

(defvar *pr2-description* nil
  "The PR2's `urdf-description', loaded by `pr2-description' on first use.")

(defvar *pr2-description-lock* (sb-thread:make-mutex :name "PR2 description")
  "Keeps two threads from loading the description at once.")

(defun pr2-description ()
  "The PR2's URDF description (a cram-xform.ffi:urdf-description), loaded from
`*pr2-urdf-pathname*' the first time it is needed."
  (or *pr2-description*
      (sb-thread:with-mutex (*pr2-description-lock*)
        (or *pr2-description*
            (setf *pr2-description* (ffi:load-urdf *pr2-urdf-pathname*))))))

(defun pr2-kinematic-model ()
  "The PR2's kinematic model (a cram-xform.ffi:kinematic-model)."
  (ffi:urdf-description-kinematic-model (pr2-description)))

(defun pose-vector->pose (vector &optional (start 0))
  "The cl-tf pose of the 7 doubles of VECTOR from START (x y z qx qy qz qw)."
  (cl-tf:make-pose (cl-tf:make-3d-vector (aref vector start) (aref vector (+ start 1))
                                         (aref vector (+ start 2)))
                   (cl-tf:make-quaternion (aref vector (+ start 3)) (aref vector (+ start 4))
                                          (aref vector (+ start 5)) (aref vector (+ start 6)))))

(defun pose->pose-vector (pose)
  "The cl-tf POSE as a vector of 7 doubles, x y z qx qy qz qw."
  (ffi:double-vector (cl-tf:pose->list pose)))
