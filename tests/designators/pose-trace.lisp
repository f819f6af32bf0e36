;;;; Tests of cl-tf objects in execution traces: they load back exactly.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(defun round-trip (object)
  "OBJECT written with its trace encoding, read back and decoded, as a trace file does."
  (let* ((description (cpl:encode-trace-object object))
         (text (with-standard-io-syntax
                 (let ((*package* (find-package :keyword)) (*print-readably* t))
                   (prin1-to-string (rest description)))))
         (data (with-standard-io-syntax
                 (let ((*package* (find-package :keyword)) (*read-eval* nil))
                   (read-from-string text)))))
    (cpl:decode-trace-object (first description) data)))

(test poses-vectors-quaternions-and-transforms-come-back-exactly
  (let* ((origin (cl-tf:make-3d-vector (/ 1d0 3) -2.718281828459045d0 1d-17))
         (orientation (cl-tf:normalize (cl-tf:make-quaternion 0.1d0 0.2d0 (/ 1d0 7) 0.9d0)))
         (objects (list origin orientation
                        (cl-tf:make-pose origin orientation)
                        (cl-tf:make-pose-stamped "map" 12.25d0 origin orientation)
                        (cl-tf:make-transform origin orientation)
                        (cl-tf:make-transform-stamped "map" "base_footprint" 3d0 origin orientation)
                        (cl-tf:make-point-stamped "odom" 1d0 origin))))
    (dolist (object objects)
      (let ((loaded (round-trip object)))
        (is (eq (type-of object) (type-of loaded)))
        (is (equalp object loaded))))))
