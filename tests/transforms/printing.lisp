;;;; Tests of how transforms objects print.

(in-package #:cram-xform.transforms.tests)

(in-suite transforms)

(test objects-print-the-cram-way
  (let ((*package* (find-package '#:cram-xform.transforms)))
    (is (string= "#<3D-VECTOR (1.0d0 2.0d0 3.0d0)>" (prin1-to-string (v 1 2 3))))
    (is (string= "#<QUATERNION (0.0d0 0.0d0 0.0d0 1.0d0)>"
                 (prin1-to-string (cl-tf:make-identity-rotation))))
    (is (string= "#<POSE #<3D-VECTOR (1.0d0 0.0d0 0.0d0)> #<QUATERNION (0.0d0 0.0d0 0.0d0 1.0d0)>>"
                 (prin1-to-string (cl-tf:make-pose (v 1 0 0) (cl-tf:make-identity-rotation)))))))

(test objects-print-readably-and-read-back-equal
  (let ((objects (list (v 1 2.5d0 -3)
                       (cl-tf:make-quaternion 0 0 0.6d0 0.8d0)
                       (cl-tf:make-transform (v 1 2 3) (about-z 0.3d0))
                       (cl-tf:make-pose (v 1 2 3) (about-z 0.3d0))
                       (cl-tf:make-pose-stamped "map" 2 (v 1 2 3) (about-z 0.3d0))
                       (cl-tf:make-transform-stamped "map" "base" 1 (v 1 2 3) (about-z 0.3d0))
                       (cl-tf:make-point-stamped "map" 1 (v 4 5 6)))))
    (dolist (object objects)
      (let ((copy (let ((*read-eval* t))
                    (read-from-string (let ((*print-readably* t) (*read-eval* t))
                                        (prin1-to-string object))))))
        (is (equalp object copy))
        (is (eq (type-of object) (type-of copy)))))))

(test printing-readably-without-read-eval-is-refused
  (signals print-not-readable
    (let ((*print-readably* t) (*read-eval* nil))
      (prin1 (v 1 2 3) (make-broadcast-stream)))))
