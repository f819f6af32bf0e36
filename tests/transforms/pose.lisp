;;;; Tests of poses.

(in-package #:cram-xform.transforms.tests)

(in-suite transforms)

(test pose-accessors-and-copy
  (let ((pose (cl-tf:make-pose (v 1 2 3) (about-z 1))))
    (is (vector-is 1 2 3 (cl-tf:origin pose) 0))
    (is (cl-tf:q= (about-z 1) (cl-tf:orientation pose) 0))
    (let ((moved (cl-tf:copy-pose pose :origin (v 0 0 1))))
      (is (vector-is 0 0 1 (cl-tf:origin moved) 0))
      (is (cl-tf:q= (about-z 1) (cl-tf:orientation moved) 0))
      (is (eq 'cl-tf:pose (type-of moved))))
    (is (cl-tf:pose= (cl-tf:make-pose (v 0 0 0) (cl-tf:make-identity-rotation))
                     (cl-tf:make-identity-pose) 0 0))))

(test poses-and-transforms-convert-both-ways
  (let* ((pose (cl-tf:make-pose (v 1 2 3) (about-z 1)))
         (transform (cl-tf:pose->transform pose)))
    (is (typep transform 'cl-tf:transform))
    (is (vector-is 1 2 3 (cl-tf:translation transform) 0))
    (is (cl-tf:pose= pose (cl-tf:transform->pose transform) 0 0))))

(test transform-pose-by-hand
  ;; A cup 1 m ahead of a base at (2 0 0) facing +y, turned 90 degrees itself,
  ;; is at (2 1 0) in the map, turned 180 degrees.
  (let* ((map->base (cl-tf:make-transform (v 2 0 0) (about-z (/ pi 2))))
         (cup-in-base (cl-tf:make-pose (v 1 0 0) (about-z (/ pi 2))))
         (cup-in-map (cl-tf:transform-pose map->base cup-in-base)))
    (is (vector-is 2 1 0 (cl-tf:origin cup-in-map) 1d-15))
    (is (cl-tf:q= (about-z pi) (cl-tf:orientation cup-in-map) 1d-12))))

(test pose-distances
  (let ((a (cl-tf:make-pose (v 0 0 0) (about-z 1)))
        (b (cl-tf:make-pose (v 3 4 12) (about-z 2))))
    (is (= 13d0 (cl-tf:pose-distance a b)))
    (is (= 5d0 (cl-tf:planar-pose-distance a b)))))

(test interpolate-pose-halfway
  (let ((halfway (cl-tf:interpolate-pose (cl-tf:make-pose (v 0 0 0) (about-z 0))
                                         (cl-tf:make-pose (v 2 4 0) (about-z 1))
                                         0.5d0)))
    (is (vector-is 1 2 0 (cl-tf:origin halfway)))
    (is (cl-tf:q= (about-z 0.5d0) (cl-tf:orientation halfway) 1d-12))))

(test pose=-compares-position-and-rotation
  (let ((pose (cl-tf:make-pose (v 1 2 3) (about-z 1))))
    (is (cl-tf:pose= pose (cl-tf:make-pose (v 1 2 3) (about-z 1))))
    (is (not (cl-tf:pose= pose (cl-tf:make-pose (v 1 2 3.01d0) (about-z 1)))))
    (is (cl-tf:pose= pose (cl-tf:make-pose (v 1 2 3.01d0) (about-z 1)) 0.1d0))
    (is (not (cl-tf:pose= pose (cl-tf:make-pose (v 1 2 3) (about-z 1.01d0)) 0.1d0)))))

(test pose-lists-in-the-c-layout
  (is (equal '(1d0 2d0 3d0 0d0 0d0 0.6d0 0.8d0)
             (cl-tf:pose->list (cl-tf:make-pose (v 1 2 3) (cl-tf:make-quaternion 0 0 0.6d0 0.8d0)))))
  (is (cl-tf:pose= (cl-tf:make-pose (v 1 2 3) (cl-tf:make-quaternion 0 0 0.6d0 0.8d0))
                   (cl-tf:list->pose '(1 2 3 0 0 0.6d0 0.8d0)) 1d-7 1d-7))
  (signals cl-tf:transforms-error (cl-tf:list->pose '(1 2 3 0 0 0)))
  (signals cl-tf:transforms-error (cl-tf:list->pose "1 2 3 0 0 0 1")))
