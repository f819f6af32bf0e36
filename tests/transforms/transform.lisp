;;;; Tests of rigid transforms.

(in-package #:cram-xform.transforms.tests)

(in-suite transforms)

(defun some-transform ()
  "A transform with both a translation and a rotation about a skew axis."
  (cl-tf:make-transform (v 1 -2 0.5d0) (cl-tf:axis-angle->quaternion (v 1 2 3) 1.1d0)))

(test transform-point-rotates-then-translates
  (let ((transform (cl-tf:make-transform (v 1 2 3) (about-z (/ pi 2)))))
    (is (vector-is 1 3 3 (cl-tf:transform-point transform (v 1 0 0)) 1d-15))
    (is (vector-is 1 2 3 (cl-tf:transform-point transform (v 0 0 0)) 0))))

(test transform-accessors-and-copy
  (let ((transform (cl-tf:make-transform (v 1 2 3) (about-z 1))))
    (is (vector-is 1 2 3 (cl-tf:translation transform) 0))
    (is (cl-tf:q= (about-z 1) (cl-tf:rotation transform) 0))
    (is (vector-is 7 7 7 (cl-tf:translation (cl-tf:copy-transform transform
                                                                  :translation (v 7 7 7)))
                   0))
    (is (cl-tf:q= (about-z 1) (cl-tf:rotation (cl-tf:copy-transform transform
                                                                    :translation (v 7 7 7)))
                  0))))

(test transform*-applies-the-right-transform-first
  (let* ((map->base (cl-tf:make-transform (v 2 0 0) (about-z (/ pi 2))))
         (base->hand (cl-tf:make-transform (v 1 0 0) (cl-tf:make-identity-rotation)))
         (map->hand (cl-tf:transform* map->base base->hand)))
    ;; The hand is 1 m ahead of a base that stands at (2 0) facing +y.
    (is (vector-is 2 1 0 (cl-tf:translation map->hand) 1d-15))
    (is (cl-tf:q= (about-z (/ pi 2)) (cl-tf:rotation map->hand) 1d-12))
    (let ((point (v 0.3d0 -0.4d0 2)))
      (is (cl-tf:v= (cl-tf:transform-point map->base (cl-tf:transform-point base->hand point))
                    (cl-tf:transform-point map->hand point) 1d-12)))))

(test transform*-of-several-and-of-one
  (let ((a (some-transform))
        (b (cl-tf:make-transform (v 0 1 0) (about-z 0.4d0)))
        (c (cl-tf:make-transform (v 0 0 1) (cl-tf:euler->quaternion :ax 0.3d0))))
    (is (cl-tf:transform= (cl-tf:transform* (cl-tf:transform* a b) c)
                          (cl-tf:transform* a b c) 1d-12 1d-12))
    (is (cl-tf:transform= (cl-tf:transform* a (cl-tf:transform* b c))
                          (apply #'cl-tf:transform* a (list b c)) 1d-12 1d-12))
    (is (eq a (cl-tf:transform* a)))))

(test a-transform-times-its-inverse-is-the-identity
  (let ((transform (some-transform)))
    (is (cl-tf:transform= (cl-tf:make-identity-transform)
                          (cl-tf:transform* transform (cl-tf:transform-inv transform))
                          1d-12 1d-12))
    (is (cl-tf:transform= (cl-tf:make-identity-transform)
                          (cl-tf:transform* (cl-tf:transform-inv transform) transform)
                          1d-12 1d-12))
    (is (cl-tf:v= (v 4 5 6)
                  (cl-tf:transform-point (cl-tf:transform-inv transform)
                                         (cl-tf:transform-point transform (v 4 5 6)))
                  1d-12))))

(test transform-inv-by-hand
  ;; Standing at (1 0 0) turned 90 degrees: the map origin is at (0 1 0) seen from there.
  (let ((inverse (cl-tf:transform-inv (cl-tf:make-transform (v 1 0 0) (about-z (/ pi 2))))))
    (is (vector-is 0 1 0 (cl-tf:translation inverse) 1d-15))
    (is (cl-tf:q= (about-z (- (/ pi 2))) (cl-tf:rotation inverse) 1d-12))))

(test transform=-compares-with-tolerances
  (let ((transform (some-transform)))
    (is (cl-tf:transform= transform transform))
    (is (not (cl-tf:transform= transform (cl-tf:copy-transform transform :translation (v 0 0 0)))))
    (is (not (cl-tf:transform= (cl-tf:make-transform (v 0 0 0) (about-z 0))
                               (cl-tf:make-transform (v 0 0 0) (about-z 0.01d0)))))
    (is (cl-tf:transform= (cl-tf:make-transform (v 0 0 0) (about-z 0))
                          (cl-tf:make-transform (v 0 0 0) (about-z 0.01d0)) 0 0.02d0))))

(test homogeneous-matrices-round-trip
  (let* ((transform (some-transform))
         (matrix (cl-tf:transform->matrix transform)))
    (is (equal '(4 4) (array-dimensions matrix)))
    (is (= 1d0 (aref matrix 3 3)))
    (is (= 1d0 (aref matrix 0 3)))
    (is (cl-tf:transform= transform (cl-tf:matrix->transform matrix) 1d-12 1d-12)))
  (signals cl-tf:transforms-error (cl-tf:matrix->transform (make-array '(3 3)))))

(test transform-lists-in-the-c-layout
  (is (equal '(1d0 2d0 3d0 0d0 0d0 0d0 1d0)
             (cl-tf:transform->list (cl-tf:make-transform (v 1 2 3) (cl-tf:make-identity-rotation)))))
  (is (equalp (some-transform)
              (cl-tf:list->transform (cl-tf:transform->list (some-transform)))))
  (signals cl-tf:transforms-error (cl-tf:list->transform '(1 2 3)))
  (signals cl-tf:transforms-error (cl-tf:list->transform '(1 2 3 0 0 0 :one))))
