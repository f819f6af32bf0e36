;;;; Tests of stamped poses, transforms and points.

(in-package #:cram-xform.transforms.tests)

(in-suite transforms)

(test a-pose-stamped-is-a-pose-with-a-frame-and-a-stamp
  (let ((pose (cl-tf:make-pose-stamped "map" 3 (v 1 2 3) (about-z 1))))
    (is (typep pose 'cl-tf:pose))
    (is (string= "map" (cl-tf:frame-id pose)))
    (is (eql 3d0 (cl-tf:stamp pose)))
    (is (vector-is 1 2 3 (cl-tf:origin pose) 0))
    (is (= 5d0 (cl-tf:pose-distance pose (cl-tf:make-pose (v 4 6 3) (about-z 0)))))))

(test copying-a-pose-stamped-keeps-frame-and-stamp
  (let* ((pose (cl-tf:make-pose-stamped "map" 3 (v 1 2 3) (about-z 1)))
         (moved (cl-tf:copy-pose pose :origin (v 0 0 0)))
         (reframed (cl-tf:copy-pose-stamped pose :frame-id "base_footprint")))
    (is (typep moved 'cl-tf:pose-stamped))
    (is (string= "map" (cl-tf:frame-id moved)))
    (is (vector-is 0 0 0 (cl-tf:origin moved) 0))
    (is (string= "base_footprint" (cl-tf:frame-id reframed)))
    (is (vector-is 1 2 3 (cl-tf:origin reframed) 0))))

(test stamping-and-unstamping-poses
  (let* ((plain (cl-tf:make-pose (v 1 2 3) (about-z 1)))
         (stamped (cl-tf:pose->pose-stamped "map" 0 plain)))
    (is (string= "map" (cl-tf:frame-id stamped)))
    (is (cl-tf:pose= plain stamped 0 0))
    (is (eq 'cl-tf:pose (type-of (cl-tf:pose-stamped->pose stamped))))
    (is (cl-tf:pose= plain (cl-tf:pose-stamped->pose stamped) 0 0))))

(test a-transform-stamped-is-a-transform-between-two-frames
  (let ((transform (cl-tf:make-transform-stamped "map" "base_footprint" 2
                                                 (v 2 0 0) (about-z (/ pi 2)))))
    (is (typep transform 'cl-tf:transform))
    (is (string= "map" (cl-tf:frame-id transform)))
    (is (string= "base_footprint" (cl-tf:child-frame-id transform)))
    (is (eql 2d0 (cl-tf:stamp transform)))
    (is (vector-is 2 1 0 (cl-tf:transform-point transform (v 1 0 0)) 1d-15))
    (let ((copy (cl-tf:copy-transform transform :translation (v 0 0 0))))
      (is (typep copy 'cl-tf:transform-stamped))
      (is (string= "base_footprint" (cl-tf:child-frame-id copy))))
    (is (eq 'cl-tf:transform (type-of (cl-tf:transform-stamped->transform transform))))))

(test stamped-poses-and-transforms-convert-both-ways
  (let* ((pose (cl-tf:make-pose-stamped "map" 1 (v 1 2 3) (about-z 1)))
         (transform (cl-tf:pose-stamped->transform-stamped pose "cup")))
    (is (string= "map" (cl-tf:frame-id transform)))
    (is (string= "cup" (cl-tf:child-frame-id transform)))
    (is (cl-tf:pose= pose (cl-tf:transform-stamped->pose-stamped transform) 0 0))
    (is (string= "map" (cl-tf:frame-id (cl-tf:transform-stamped->pose-stamped transform))))
    (is (string= "odom" (cl-tf:frame-id (cl-tf:transform->transform-stamped
                                         "odom" "base" 0 (cl-tf:make-identity-transform)))))))

(test a-point-stamped-is-a-vector-with-a-frame
  (let ((point (cl-tf:make-point-stamped "map" 0.5d0 (v 1 2 3))))
    (is (typep point 'cl-tf:3d-vector))
    (is (string= "map" (cl-tf:frame-id point)))
    (is (eql 0.5d0 (cl-tf:stamp point)))
    (is (= 1d0 (cl-tf:v-dist point (v 1 2 4))))))

(test stamped-constructors-check-their-arguments
  (locally (declare (notinline cl-tf:make-pose-stamped cl-tf:frame-id))
    (signals type-error (cl-tf:make-pose-stamped :map 0 (v 1 2 3) (about-z 1)))
    (signals type-error (cl-tf:frame-id (cl-tf:make-identity-pose)))))
