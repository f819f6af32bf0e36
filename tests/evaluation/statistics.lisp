;;;; Tests of the sample statistics and the Welch t-test, against values by hand and by R.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(defun relatively-close-p (expected actual tolerance)
  "True when ACTUAL is within TOLERANCE of EXPECTED, both absolutely and
relative to EXPECTED's size, so that tiny p-values are checked too."
  (and (realp actual)
       (<= (abs (- expected actual)) tolerance)
       (<= (abs (- expected actual)) (* tolerance (abs expected)))))

(test mean-variance-and-standard-deviation-by-hand
  (is (= 2.5d0 (cram-xform.evaluation:mean '(1 2 3 4))))
  (is (= 5d0 (cram-xform.evaluation:mean #(5))))
  ;; Squared deviations 2.25 0.25 0.25 2.25 sum to 5, over n - 1 = 3.
  (is (close-p 5/3 (cram-xform.evaluation:variance '(1 2 3 4))))
  (is (close-p (sqrt (/ 5d0 3)) (cram-xform.evaluation:standard-deviation '(1 2 3 4))))
  (is (= 0d0 (cram-xform.evaluation:variance '(7 7 7)))))

(test too-few-values-are-a-statistics-error
  (signals cram-xform.evaluation:statistics-error (cram-xform.evaluation:mean '()))
  (signals cram-xform.evaluation:statistics-error (cram-xform.evaluation:variance '(1)))
  (signals cram-xform.evaluation:statistics-error (cram-xform.evaluation:mean '(1 :two))))

(test percent-change-by-hand
  (is (close-p -25 (cram-xform.evaluation:percent-change 40 30)))
  (is (close-p 50 (cram-xform.evaluation:percent-change 2 3)))
  (is (close-p 0 (cram-xform.evaluation:percent-change 0 0)))
  (is (null (cram-xform.evaluation:percent-change 0 1))))

(test log-gamma-at-known-points
  (is (close-p 0 (cram-xform.evaluation:log-gamma 1)))
  (is (close-p 0 (cram-xform.evaluation:log-gamma 2)))
  (is (close-p (log 6d0) (cram-xform.evaluation:log-gamma 4)))
  (is (close-p (log (sqrt pi)) (cram-xform.evaluation:log-gamma 1/2)))
  (signals cram-xform.evaluation:statistics-error (cram-xform.evaluation:log-gamma 0)))

(test log-gamma-matches-r
  (dolist (row (read-reference-csv "log-gamma-reference.csv"))
    (destructuring-bind (x value) (mapcar (lambda (text) (first (parse-numbers text))) row)
      (is (close-p value (cram-xform.evaluation:log-gamma x) (* 1d-12 (max 1 (abs value))))
          "lgamma(~a) = ~a, ours ~a" x value (cram-xform.evaluation:log-gamma x)))))

(test regularized-incomplete-beta-by-hand
  ;; I_x(1, 1) = x; I_x(a, 1) = x^a; I_x(1, b) = 1 - (1 - x)^b; I_1/2(a, a) = 1/2.
  (is (close-p 0.3d0 (cram-xform.evaluation:regularized-incomplete-beta 0.3d0 1 1)))
  (is (close-p (expt 0.3d0 2.5d0) (cram-xform.evaluation:regularized-incomplete-beta 0.3d0 2.5 1)))
  (is (close-p (- 1 (expt 0.7d0 4)) (cram-xform.evaluation:regularized-incomplete-beta 0.3d0 1 4)))
  (is (close-p 0.5 (cram-xform.evaluation:regularized-incomplete-beta 0.5d0 17 17)))
  (is (= 0 (cram-xform.evaluation:regularized-incomplete-beta 0 2 3)))
  (is (= 1 (cram-xform.evaluation:regularized-incomplete-beta 1 2 3)))
  (signals cram-xform.evaluation:statistics-error
    (cram-xform.evaluation:regularized-incomplete-beta 1.5 2 3))
  (signals cram-xform.evaluation:statistics-error
    (cram-xform.evaluation:regularized-incomplete-beta 0.5 0 3)))

(test regularized-incomplete-beta-matches-r
  (dolist (row (read-reference-csv "incomplete-beta-reference.csv"))
    (destructuring-bind (x a b value) (mapcar (lambda (text) (first (parse-numbers text))) row)
      (let ((ours (cram-xform.evaluation:regularized-incomplete-beta x a b)))
        (is (close-p value ours 1d-10) "pbeta(~a, ~a, ~a) = ~a, ours ~a" x a b value ours)))))

(test student-t-cdf-by-hand
  ;; One degree of freedom is the Cauchy distribution: 1/2 + atan(t)/pi.
  (is (close-p (+ 0.5 (/ (atan 2d0) pi)) (cram-xform.evaluation:student-t-cdf 2 1)))
  ;; Two: 1/2 + t / (2 sqrt(2 + t^2)).
  (is (close-p (+ 0.5 (/ 1.5d0 (* 2 (sqrt 4.25d0)))) (cram-xform.evaluation:student-t-cdf 1.5 2)))
  (is (close-p 0.5 (cram-xform.evaluation:student-t-cdf 0 13.7)))
  (signals cram-xform.evaluation:statistics-error (cram-xform.evaluation:student-t-cdf 1 0)))

(test student-t-cdf-matches-r
  (dolist (row (read-reference-csv "student-t-reference.csv"))
    (destructuring-bind (statistic degrees-of-freedom cdf)
        (mapcar (lambda (text) (first (parse-numbers text))) row)
      (let ((ours (cram-xform.evaluation:student-t-cdf statistic degrees-of-freedom)))
        (is (relatively-close-p cdf ours 1d-6)
            "pt(~a, ~a) = ~a, ours ~a" statistic degrees-of-freedom cdf ours)))))

(test welch-t-test-matches-r
  (let ((rows (read-reference-csv "welch-reference.csv")))
    (is (= 9 (length rows)))
    (dolist (row rows)
      (destructuring-bind (name original transformed statistic degrees-of-freedom p-value) row
        (let ((test (cram-xform.evaluation:welch-t-test (parse-numbers original)
                                                        (parse-numbers transformed)))
              (statistic (first (parse-numbers statistic)))
              (degrees-of-freedom (first (parse-numbers degrees-of-freedom)))
              (p-value (first (parse-numbers p-value))))
          (is (close-p statistic (cram-xform.evaluation:welch-test-t-statistic test) 1d-9)
              "~a: t = ~a, ours ~a" name statistic (cram-xform.evaluation:welch-test-t-statistic test))
          (is (close-p degrees-of-freedom
                       (cram-xform.evaluation:welch-test-degrees-of-freedom test) 1d-9)
              "~a: df = ~a, ours ~a" name degrees-of-freedom
              (cram-xform.evaluation:welch-test-degrees-of-freedom test))
          (is (close-p p-value (cram-xform.evaluation:welch-test-p-value test) 1d-6)
              "~a: p = ~a, ours ~a" name p-value (cram-xform.evaluation:welch-test-p-value test))
          (is (relatively-close-p p-value (cram-xform.evaluation:welch-test-p-value test) 1d-6)
              "~a: p = ~a, ours ~a (relative)" name p-value
              (cram-xform.evaluation:welch-test-p-value test)))))))

(test welch-t-statistic-and-degrees-of-freedom-by-hand
  ;; Means 5 and 2, variances 1 and 1, n = 3 each: se = sqrt(2/3), t = -3 / sqrt(2/3);
  ;; df = (2/3)^2 / (2 (1/3)^2 / 2) = 4.
  (is (close-p (- (/ 3 (sqrt (/ 2d0 3)))) (cram-xform.evaluation:welch-t-statistic '(4 5 6) '(1 2 3))))
  (is (close-p 4 (cram-xform.evaluation:welch-degrees-of-freedom '(4 5 6) '(1 2 3))))
  (is (close-p (cram-xform.evaluation:student-t-cdf (- (/ 3 (sqrt (/ 2d0 3)))) 4)
               (cram-xform.evaluation:welch-p-value-lower '(4 5 6) '(1 2 3)))))

(test welch-test-of-equal-samples-is-a-coin-toss
  (let ((test (cram-xform.evaluation:welch-t-test '(1 2 3 4) '(1 2 3 4))))
    (is (= 0 (cram-xform.evaluation:welch-test-t-statistic test)))
    (is (close-p 0.5 (cram-xform.evaluation:welch-test-p-value test)))))

(test welch-test-of-constant-samples
  (let ((lower (cram-xform.evaluation:welch-t-test '(5 5 5) '(3 3)))
        (higher (cram-xform.evaluation:welch-t-test '(3 3) '(5 5 5)))
        (same (cram-xform.evaluation:welch-t-test '(4 4) '(4 4 4))))
    (is (= 0 (cram-xform.evaluation:welch-test-p-value lower)))
    (is (null (cram-xform.evaluation:welch-test-t-statistic lower)))
    (is (= 1 (cram-xform.evaluation:welch-test-p-value higher)))
    (is (null (cram-xform.evaluation:welch-test-p-value same))))
  (signals cram-xform.evaluation:statistics-error
    (cram-xform.evaluation:welch-t-statistic '(4 4) '(4 4))))

(test welch-test-with-one-constant-sample-uses-the-other-samples-freedom
  ;; Only the transformed sample varies: df is its n - 1.
  (let ((test (cram-xform.evaluation:welch-t-test '(2 2 2 2) '(1 2 3))))
    (is (close-p 2 (cram-xform.evaluation:welch-test-degrees-of-freedom test)))
    (is (close-p 0.5 (cram-xform.evaluation:welch-test-p-value test)))))

(test welch-test-of-tiny-samples-is-undefined
  (let ((test (cram-xform.evaluation:welch-t-test '(1) '(1 2 3))))
    (is (null (cram-xform.evaluation:welch-test-t-statistic test)))
    (is (null (cram-xform.evaluation:welch-test-degrees-of-freedom test)))
    (is (null (cram-xform.evaluation:welch-test-p-value test))))
  (is (null (cram-xform.evaluation:welch-p-value-lower '() '()))))

(test sample-summary-leaves-out-what-the-values-do-not-define
  (is (equal '(:count 0 :mean nil :variance nil :standard-deviation nil)
             (cram-xform.evaluation:sample-summary '())))
  (is (equal '(:count 1 :mean 3d0 :variance nil :standard-deviation nil)
             (cram-xform.evaluation:sample-summary '(3))))
  (is (equal '(:count 2 :mean 2d0 :variance 2d0) (subseq (cram-xform.evaluation:sample-summary '(1 3)) 0 6))))
