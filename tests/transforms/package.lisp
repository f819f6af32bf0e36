;;;; The transforms layer's test package and suite.

(defpackage #:cram-xform.transforms.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.transforms.tests)

(def-suite transforms :in cram-xform.tests:cram-xform
  :description "Tests of the transforms layer.")

(defun close-p (expected actual &optional (tolerance 1d-12))
  "True when the real ACTUAL is within TOLERANCE of EXPECTED."
  (<= (abs (- expected actual)) tolerance))

(defun vector-is (expected-x expected-y expected-z vector &optional (tolerance 1d-12))
  "True when the 3d-vector VECTOR has the coordinates EXPECTED-X, -Y, -Z, each
within TOLERANCE."
  (and (typep vector 'cl-tf:3d-vector)
       (close-p expected-x (cl-tf:x vector) tolerance)
       (close-p expected-y (cl-tf:y vector) tolerance)
       (close-p expected-z (cl-tf:z vector) tolerance)))

(defun quaternion-is (expected-x expected-y expected-z expected-w quaternion
                      &optional (tolerance 1d-12))
  "True when QUATERNION has the components EXPECTED-X, -Y, -Z, -W, each within
TOLERANCE."
  (and (typep quaternion 'cl-tf:quaternion)
       (close-p expected-x (cl-tf:x quaternion) tolerance)
       (close-p expected-y (cl-tf:y quaternion) tolerance)
       (close-p expected-z (cl-tf:z quaternion) tolerance)
       (close-p expected-w (cl-tf:w quaternion) tolerance)))

(defun v (x y z)
  "The 3d-vector (X Y Z), for short."
  (cl-tf:make-3d-vector x y z))

(defun about-z (angle)
  "The rotation by ANGLE radians about the z axis."
  (cl-tf:axis-angle->quaternion (v 0 0 1) angle))
