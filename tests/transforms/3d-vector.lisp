;;;; Tests of 3D vectors and their arithmetic.

(in-package #:cram-xform.transforms.tests)

(in-suite transforms)

(test make-3d-vector-coerces-any-real-to-double-floats
  (let ((vector (cl-tf:make-3d-vector 1 1/2 0.25d0)))
    (is (typep (cl-tf:x vector) 'double-float))
    (is (vector-is 1 0.5d0 0.25d0 vector 0))))

(test copy-3d-vector-changes-only-the-coordinates-given
  (is (vector-is 1 9 3 (cl-tf:copy-3d-vector (v 1 2 3) :y 9) 0))
  (is (vector-is 0 0 0 (cl-tf:make-identity-vector) 0)))

(test vector-arithmetic
  (is (vector-is 5 7 9 (cl-tf:v+ (v 1 2 3) (v 4 5 6)) 0))
  (is (vector-is -3 -3 -3 (cl-tf:v- (v 1 2 3) (v 4 5 6)) 0))
  (is (vector-is 2 4 6 (cl-tf:v* (v 1 2 3) 2) 0))
  (is (vector-is 4 10 18 (cl-tf:v*-pairwise (v 1 2 3) (v 4 5 6)) 0))
  (is (vector-is -1 -2 -3 (cl-tf:v-inv (v 1 2 3)) 0)))

(test dot-and-cross-products
  (is (= 32d0 (cl-tf:dot-product (v 1 2 3) (v 4 5 6))))
  (is (vector-is 0 0 1 (cl-tf:cross-product (v 1 0 0) (v 0 1 0)) 0))
  (is (vector-is -3 6 -3 (cl-tf:cross-product (v 1 2 3) (v 4 5 6)) 0)))

(test norms-and-distances
  (is (= 5d0 (cl-tf:v-norm (v 3 4 0))))
  (is (= 3d0 (cl-tf:v-dist (v 1 2 3) (v 3 4 4))))
  (is (= 9d0 (cl-tf:v-dist-squared (v 1 2 3) (v 3 4 4))))
  (is (= 5d0 (cl-tf:planar-distance (v 0 0 7) (v 3 4 -2)))))

(test normalize-vector-gives-length-one-in-the-same-direction
  (is (vector-is 0.6d0 0.8d0 0 (cl-tf:normalize-vector (v 3 4 0))))
  (signals cl-tf:transforms-error (cl-tf:normalize-vector (v 0 0 0))))

(test angle-between-vectors
  (is (close-p (/ pi 2) (cl-tf:angle-between-vectors (v 1 0 0) (v 0 5 0))))
  (is (close-p pi (cl-tf:angle-between-vectors (v 1 0 0) (v -2 0 0))))
  (is (close-p (/ pi 4) (cl-tf:angle-between-vectors (v 1 0 0) (v 1 1 0))))
  (is (close-p 0 (cl-tf:angle-between-vectors (v 1 1 1) (v 2 2 2))))
  (signals cl-tf:transforms-error (cl-tf:angle-between-vectors (v 0 0 0) (v 1 0 0))))

(test interpolate-vector-goes-along-the-line
  (is (vector-is 0 0 0 (cl-tf:interpolate-vector (v 0 0 0) (v 2 4 6) 0)))
  (is (vector-is 1 2 3 (cl-tf:interpolate-vector (v 0 0 0) (v 2 4 6) 1/2)))
  (is (vector-is 2 4 6 (cl-tf:interpolate-vector (v 0 0 0) (v 2 4 6) 1))))

(test v=-compares-with-a-tolerance
  (is (cl-tf:v= (v 1 2 3) (v 1 2 3)))
  (is (cl-tf:v= (v 1 2 3) (v 1.001d0 2 3) 0.01d0))
  (is (not (cl-tf:v= (v 1 2 3) (v 1.001d0 2 3))))
  (is (not (cl-tf:v= (v 1 2 3) (v 1 2 3.1d0) 0.01d0))))

(test vectors-are-immutable-values-compared-by-equalp
  (is (equalp (v 1 2 3) (v 1.0d0 2 3)))
  (is (not (equalp (v 1 2 3) (v 1 2 4)))))
