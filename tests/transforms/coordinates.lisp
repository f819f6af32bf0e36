;;;; Tests of the shared readers x, y, z and w.

(in-package #:cram-xform.transforms.tests)

(in-suite transforms)

(test x-y-z-read-vectors-and-quaternions
  (let ((vector (v 1 2 3))
        (quaternion (cl-tf:make-quaternion 4 5 6 7)))
    (is (equal '(1d0 2d0 3d0) (list (cl-tf:x vector) (cl-tf:y vector) (cl-tf:z vector))))
    (is (equal '(4d0 5d0 6d0 7d0) (list (cl-tf:x quaternion) (cl-tf:y quaternion)
                                        (cl-tf:z quaternion) (cl-tf:w quaternion))))))

(test x-reads-a-stamped-point
  (is (= 4d0 (cl-tf:x (cl-tf:make-point-stamped "map" 0 (v 4 5 6))))))

(test x-of-something-else-is-a-type-error
  (locally (declare (notinline cl-tf:x cl-tf:w))
    (signals type-error (cl-tf:x (cl-tf:make-identity-pose)))
    (signals type-error (cl-tf:w (v 1 2 3)))))
