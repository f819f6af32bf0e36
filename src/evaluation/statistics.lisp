;;;; Sample statistics and the one-tailed Welch t-test, with our own Student t distribution.
;;;;
;;;; The thesis (chapter 4) asks of each transformed plan whether its mean is
;;;; lower than the original's: a one-tailed Welch t-test, the p-value from the
;;;; Student t distribution.  The t CDF goes through the regularized incomplete
;;;; beta function, evaluated by its continued fraction (modified Lentz) with a
;;;; Lanczos log-gamma; tests/fixtures/welch-reference.R checks all of it against R.

(in-package #:cram-xform.evaluation)

(define-condition statistics-error (simple-error)
  ()
  (:documentation "Signalled when a statistic is asked of too few values or of
arguments outside its domain; the message names the function and the values."))

(defun statistics-error (control &rest arguments)
  "Signal a `statistics-error' whose message is CONTROL formatted with ARGUMENTS."
  (error 'statistics-error :format-control control :format-arguments arguments))

(defun sample-values (values function minimum-count)
  "VALUES, a sequence of reals, as a list of double floats; a `statistics-error'
naming FUNCTION when there are fewer than MINIMUM-COUNT of them."
  (let ((list (map 'list (lambda (value)
                           (unless (realp value)
                             (statistics-error "~(~a~): ~s is not a real number." function value))
                           (float value 1d0))
                   values)))
    (when (< (length list) minimum-count)
      (statistics-error "~(~a~) needs at least ~d value~:p, got ~d: ~s."
                        function minimum-count minimum-count (length list) list))
    list))

(defun mean (values)
  "The arithmetic mean of VALUES, a non-empty sequence of reals, as a double float."
  (let ((values (sample-values values 'mean 1)))
    (/ (reduce #'+ values) (length values))))

(defun variance (values)
  "The sample variance of VALUES (divided by n - 1), a sequence of at least two reals."
  (let* ((values (sample-values values 'variance 2))
         (mean (mean values)))
    (/ (reduce #'+ values :key (lambda (value) (expt (- value mean) 2)))
       (1- (length values)))))

(defun standard-deviation (values)
  "The sample standard deviation of VALUES, the square root of their `variance'."
  (sqrt (variance values)))

(defun percent-change (original transformed)
  "The change from the real ORIGINAL to the real TRANSFORMED in percent of
ORIGINAL: (percent-change 40 30) is -25.  From 0 the change is 0 when
TRANSFORMED is 0 too and NIL (undefined) otherwise."
  (let ((original (float original 1d0)) (transformed (float transformed 1d0)))
    (cond ((/= original 0d0) (* 100d0 (/ (- transformed original) (abs original))))
          ((= transformed 0d0) 0d0)
          (t nil))))

;;; The Student t distribution.

(defparameter *lanczos-coefficients*
  #(0.99999999999980993d0 676.5203681218851d0 -1259.1392167224028d0
    771.32342877765313d0 -176.61502916214059d0 12.507343278686905d0
    -0.13857109526572012d0 9.9843695780195716d-6 1.5056327351493116d-7)
  "The coefficients of Lanczos' approximation of the gamma function with g = 7.")

(defun log-gamma (x)
  "The natural logarithm of the gamma function at the positive real X."
  (let ((x (float x 1d0)))
    (unless (plusp x)
      (statistics-error "log-gamma: ~a is not positive." x))
    (if (< x 0.5d0)
        ;; The reflection formula: the series is accurate for x >= 1/2 only.
        (- (log (/ pi (sin (* pi x)))) (log-gamma (- 1d0 x)))
        (let* ((x (- x 1d0))
               (sum (aref *lanczos-coefficients* 0))
               (shifted (+ x 7.5d0)))
          (loop for index from 1 below 9
                do (incf sum (/ (aref *lanczos-coefficients* index) (+ x index))))
          (+ (* 0.5d0 (log (* 2 pi)))
             (* (+ x 0.5d0) (log shifted))
             (- shifted)
             (log sum))))))

(defun incomplete-beta-continued-fraction (x a b)
  "The continued fraction of the incomplete beta function I_X(A, B), by the
modified Lentz method; it converges fast for X < (A + 1) / (A + B + 2)."
  (declare (type double-float x a b))
  (let* ((tiny 1d-300)
         (epsilon 1d-15)
         (c 1d0)
         (d (- 1d0 (/ (* (+ a b) x) (+ a 1d0))))
         (d (/ (if (< (abs d) tiny) tiny d)))
         (fraction d))
    (declare (type double-float c d fraction))
    (flet ((step-with (numerator)
             (setf d (+ 1d0 (* numerator d))
                   d (/ (if (< (abs d) tiny) tiny d))
                   c (+ 1d0 (/ numerator c))
                   c (if (< (abs c) tiny) tiny c))
             (* d c)))
      (loop for m from 1 to 100000
            for m2 = (* 2 m)
            do (setf fraction (* fraction (step-with (/ (* m (- b m) x)
                                                        (* (+ a -1d0 m2) (+ a m2))))))
               (let ((delta (step-with (- (/ (* (+ a m) (+ a b m) x)
                                             (* (+ a m2) (+ a 1d0 m2)))))))
                 (setf fraction (* fraction delta))
                 (when (< (abs (- delta 1d0)) epsilon)
                   (return-from incomplete-beta-continued-fraction fraction))))
      (statistics-error "regularized-incomplete-beta: no convergence at x = ~a, a = ~a, b = ~a."
                        x a b))))

(defun regularized-incomplete-beta (x a b)
  "The regularized incomplete beta function I_X(A, B) for X in [0, 1] and
positive A and B: the CDF of the beta distribution, R's pbeta(X, A, B)."
  (let ((x (float x 1d0)) (a (float a 1d0)) (b (float b 1d0)))
    (unless (and (<= 0d0 x 1d0) (plusp a) (plusp b))
      (statistics-error "regularized-incomplete-beta: needs 0 <= x <= 1, a > 0, b > 0; ~
                         got x = ~a, a = ~a, b = ~a." x a b))
    (cond ((= x 0d0) 0d0)
          ((= x 1d0) 1d0)
          (t
           (let ((front (exp (+ (- (log-gamma (+ a b)) (log-gamma a) (log-gamma b))
                                (* a (log x))
                                (* b (log (- 1d0 x)))))))
             ;; Each side of the mean uses the fraction that converges there,
             ;; by the symmetry I_x(a, b) = 1 - I_(1-x)(b, a).
             (if (< x (/ (+ a 1d0) (+ a b 2d0)))
                 (/ (* front (incomplete-beta-continued-fraction x a b)) a)
                 (- 1d0 (/ (* front (incomplete-beta-continued-fraction (- 1d0 x) b a))
                           b))))))))

(defun student-t-cdf (statistic degrees-of-freedom)
  "The probability that a Student t variable with DEGREES-OF-FREEDOM (a
positive real, not necessarily an integer) is at most STATISTIC: R's pt."
  (let ((statistic (float statistic 1d0))
        (degrees-of-freedom (float degrees-of-freedom 1d0)))
    (unless (plusp degrees-of-freedom)
      (statistics-error "student-t-cdf: ~a degrees of freedom are not positive."
                        degrees-of-freedom))
    (let ((tail (* 0.5d0 (regularized-incomplete-beta
                          (/ degrees-of-freedom
                             (+ degrees-of-freedom (* statistic statistic)))
                          (* 0.5d0 degrees-of-freedom) 0.5d0))))
      (if (plusp statistic) (- 1d0 tail) tail))))

;;; Welch's t-test.

(defstruct (welch-test (:constructor make-welch-test (t-statistic degrees-of-freedom p-value)))
  "The outcome of a one-tailed Welch t-test that the transformed plan's mean is
lower than the original's.  T-STATISTIC is (mean transformed - mean original) /
standard error, negative when the transformed plan does better;
DEGREES-OF-FREEDOM the Welch-Satterthwaite approximation; P-VALUE the
probability of a t this low if the means were equal.  A slot is NIL when the
samples do not define it (see `welch-t-test')."
  (t-statistic nil :type (or null double-float) :read-only t)
  (degrees-of-freedom nil :type (or null double-float) :read-only t)
  (p-value nil :type (or null double-float) :read-only t))

;; The functions defstruct made, documented like every exported function.
(setf (documentation 'welch-test-t-statistic 'function)
      "The t statistic of the welch-test TEST, or NIL."
      (documentation 'welch-test-degrees-of-freedom 'function)
      "The Welch-Satterthwaite degrees of freedom of the welch-test TEST, or NIL."
      (documentation 'welch-test-p-value 'function)
      "The one-tailed p-value of the welch-test TEST, or NIL.")

(defun welch-t-statistic (original transformed)
  "Welch's t statistic of the samples TRANSFORMED against ORIGINAL (sequences of
at least two reals each): (mean TRANSFORMED - mean ORIGINAL) divided by the
standard error of that difference, which must not be zero."
  (let ((standard-error (sqrt (+ (/ (variance original) (length original))
                                 (/ (variance transformed) (length transformed))))))
    (when (zerop standard-error)
      (statistics-error "welch-t-statistic: both samples are constant (~s, ~s)."
                        original transformed))
    (/ (- (mean transformed) (mean original)) standard-error)))

(defun welch-degrees-of-freedom (original transformed)
  "The Welch-Satterthwaite degrees of freedom of the samples ORIGINAL and
TRANSFORMED (at least two reals each, not both constant)."
  (let ((original-term (/ (variance original) (length original)))
        (transformed-term (/ (variance transformed) (length transformed))))
    (when (zerop (+ original-term transformed-term))
      (statistics-error "welch-degrees-of-freedom: both samples are constant (~s, ~s)."
                        original transformed))
    (/ (expt (+ original-term transformed-term) 2)
       (+ (/ (expt original-term 2) (1- (length original)))
          (/ (expt transformed-term 2) (1- (length transformed)))))))

(defun welch-t-test (original transformed)
  "The one-tailed Welch t-test, a `welch-test', that the mean of the sample
TRANSFORMED is lower than the mean of the sample ORIGINAL (sequences of reals),
as R's t.test(TRANSFORMED, ORIGINAL, alternative = \"less\").  Degenerate
samples give what they support: with fewer than two values in either sample
nothing (all NIL); with both samples constant no t and no degrees of freedom,
and the p-value 0 when TRANSFORMED's constant is lower, 1 when it is higher,
NIL when they are equal (R refuses such data)."
  (let ((original (sample-values original 'welch-t-test 0))
        (transformed (sample-values transformed 'welch-t-test 0)))
    (cond ((or (< (length original) 2) (< (length transformed) 2))
           (make-welch-test nil nil nil))
          ((and (zerop (variance original)) (zerop (variance transformed)))
           (let ((difference (- (mean transformed) (mean original))))
             (make-welch-test nil nil (cond ((minusp difference) 0d0)
                                            ((plusp difference) 1d0)))))
          (t
           (let ((statistic (welch-t-statistic original transformed))
                 (degrees-of-freedom (welch-degrees-of-freedom original transformed)))
             (make-welch-test statistic degrees-of-freedom
                              (student-t-cdf statistic degrees-of-freedom)))))))

(defun welch-p-value-lower (original transformed)
  "The one-tailed Welch p-value that the mean of the sample TRANSFORMED is lower
than that of ORIGINAL; NIL when the samples do not define one (see `welch-t-test')."
  (welch-test-p-value (welch-t-test original transformed)))

(defun sample-summary (values)
  "The property list (:count :mean :variance :standard-deviation) of the sequence
of reals VALUES; a statistic the values do not define (the mean of none, the
variance of one) is NIL."
  (let ((count (length values)))
    (list :count count
          :mean (when (>= count 1) (mean values))
          :variance (when (>= count 2) (variance values))
          :standard-deviation (when (>= count 2) (standard-deviation values)))))
