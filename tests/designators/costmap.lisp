;;;; Tests of costmaps: cost functions, their product, and sampling by weight.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(test cost-functions-weigh-points-as-their-shapes-say
  (let ((gaussian (desig:gaussian-cost-function 1 2 0.5))
        (ring (desig:range-cost-function 0 0 1 2))
        (occupancy (desig:occupancy-cost-function '((0 0 0 1 1 1)) 0.5)))
    (is (= 1d0 (funcall gaussian 1d0 2d0)))
    (is (< (abs (- (exp -2d0) (funcall gaussian 2d0 2d0))) 1d-12))
    (is (= 0d0 (funcall ring 0.5d0 0d0)))
    (is (= 1d0 (funcall ring 0d0 1.5d0)))
    (is (= 0d0 (funcall ring 2.1d0 0d0)))
    (is (= 0d0 (funcall occupancy 0.5d0 0.5d0)))
    (is (= 0d0 (funcall occupancy 1.4d0 0.5d0)))
    (is (= 0d0 (funcall occupancy 1.3d0 1.3d0)))
    (is (= 1d0 (funcall occupancy 1.4d0 1.4d0)))
    (is (= 1d0 (funcall occupancy -0.6d0 0.5d0)))))

(test a-costmap-is-the-product-of-its-cost-functions
  (let ((costmap (desig:make-costmap 0 0 2 :resolution 0.1)))
    (desig:costmap-multiply costmap (desig:range-cost-function 0 0 0.5 1))
    (desig:costmap-multiply costmap (desig:occupancy-cost-function '((0 -2 0 2 2 1)) 0))
    (is (= 0d0 (desig:costmap-weight-at costmap 0.75d0 0.05d0)))
    (is (= 1d0 (desig:costmap-weight-at costmap -0.75d0 0.05d0)))
    (is (= 0d0 (desig:costmap-weight-at costmap 0.05d0 0.05d0)))
    (is (= 0d0 (desig:costmap-weight-at costmap 5d0 0d0)))
    (is (plusp (desig:costmap-total-weight costmap)))))

(test samples-come-from-the-cells-that-weigh
  (let ((costmap (desig:make-costmap 0 0 2 :resolution 0.1)))
    (desig:costmap-multiply costmap (desig:range-cost-function 0 0 0.5 1))
    (desig:costmap-multiply costmap (desig:occupancy-cost-function '((0 -2 0 2 2 1)) 0))
    (let ((*random-state* (sb-ext:seed-random-state 7)))
      (loop repeat 500
            do (multiple-value-bind (x y) (desig:costmap-sample costmap)
                 (unless (and (plusp (desig:costmap-weight-at costmap x y)) (< x 0))
                   (fail "The sample ~,3f ~,3f lies in a cell of weight 0." x y)
                   (return)))
            finally (pass)))))

(test samples-follow-the-weights
  (let ((costmap (desig:make-costmap 0 0 1 :resolution 1)))
    ;; Four cells; the ones at x > 0 weigh three times the others.
    (desig:costmap-multiply costmap (lambda (x y) (declare (ignore y)) (if (plusp x) 3 1)))
    (let* ((*random-state* (sb-ext:seed-random-state 11))
           (right (loop repeat 4000 count (plusp (desig:costmap-sample costmap)))))
      (is (< 2850 right 3150)))))

(test an-empty-costmap-has-no-samples
  (let ((costmap (desig:make-costmap 0 0 1)))
    (desig:costmap-multiply costmap (constantly 0))
    (is (null (desig:costmap-sample costmap)))
    (is (null (desig:costmap-samples costmap #'list)))))

(test the-same-seed-gives-the-same-samples
  (let ((costmap (desig:make-costmap 0 0 2 :resolution 0.1)))
    (desig:costmap-multiply costmap (desig:gaussian-cost-function 0 0 1))
    (flet ((samples (seed)
             (let ((*random-state* (sb-ext:seed-random-state seed)))
               (cut:force-ll (cut:lazy-take 20 (desig:costmap-samples costmap #'list))))))
      (is (equal (samples 3) (samples 3)))
      (is (not (equal (samples 3) (samples 4)))))))
