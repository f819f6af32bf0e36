;;;; Tests of an experiment's summary: statistics without the error runs, comparisons with the baseline.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(defun summary-run (variant seed navigation-distance &key error (status :succeeded))
  "A run of VARIANT for SEED that navigated NAVIGATION-DISTANCE."
  (cram-xform.evaluation:make-run
   :experiment-name "walks" :variant variant :seed seed :status status :wall-seconds 1d0
   :metrics (when (eq status :succeeded)
              (list :navigation-distance navigation-distance :actions 10
                    :error (if error 1 0)))))

(defun summary-experiment ()
  "The experiment the summary tests summarize."
  (cram-xform.evaluation:make-experiment :name "walks" :variants '("original" "transformed")
                                         :seeds '(1 2 3 4) :sample-function 'constant-sample))

(defun hand-made-summary ()
  "The summary of runs whose statistics are easy by hand."
  (cram-xform.evaluation:summarize-experiment
   (summary-experiment)
   (list (summary-run "original" 1 10d0) (summary-run "original" 2 12d0)
         (summary-run "original" 3 14d0) (summary-run "original" 4 100d0 :error t)
         (summary-run "transformed" 1 6d0) (summary-run "transformed" 2 9d0)
         (summary-run "transformed" 3 0d0 :status :failed) (summary-run "transformed" 4 9d0)
         (summary-run "unlisted" 1 1d0))))

(test error-runs-are-left-out-of-the-statistics-and-counted
  (destructuring-bind (original transformed)
      (cram-xform.evaluation:experiment-summary-variants (hand-made-summary))
    (is (string= "original" (cram-xform.evaluation:variant-summary-variant original)))
    (is (= 4 (cram-xform.evaluation:variant-summary-runs original)))
    (is (= 1 (cram-xform.evaluation:variant-summary-errors original)))
    (is (close-p 25 (cram-xform.evaluation:variant-summary-error-percent original)))
    (is (close-p 12 (cram-xform.evaluation:variant-statistic original :navigation-distance :mean)))
    (is (close-p 4 (cram-xform.evaluation:variant-statistic original :navigation-distance :variance)))
    (is (= 3 (cram-xform.evaluation:variant-statistic original :navigation-distance :count)))
    (is (close-p 8 (cram-xform.evaluation:variant-statistic transformed :navigation-distance :mean)))
    (is (= 1 (cram-xform.evaluation:variant-summary-errors transformed)))))

(test variants-are-compared-with-the-baseline
  (destructuring-bind (original transformed)
      (cram-xform.evaluation:experiment-summary-variants (hand-made-summary))
    (is (null (cram-xform.evaluation:variant-comparison original :navigation-distance
                                                        :percent-change)))
    (is (close-p (* 100 (/ (- 8 12) 12d0))
                 (cram-xform.evaluation:variant-comparison transformed :navigation-distance
                                                           :percent-change)))
    (is (close-p (cram-xform.evaluation:welch-p-value-lower '(10 12 14) '(6 9 9))
                 (cram-xform.evaluation:variant-comparison transformed :navigation-distance
                                                           :p-value)))
    (is (close-p 0 (cram-xform.evaluation::variant-summary-error-percent-change transformed)))
    ;; Equal constants: no test is possible.
    (is (null (cram-xform.evaluation:variant-comparison transformed :actions :p-value)))
    (is (close-p 0 (cram-xform.evaluation:variant-comparison transformed :actions
                                                             :percent-change)))))

(test a-variant-without-runs-has-no-statistics
  (let ((summary (cram-xform.evaluation:summarize-experiment
                  (summary-experiment) (list (summary-run "original" 1 10d0)))))
    (destructuring-bind (original transformed)
        (cram-xform.evaluation:experiment-summary-variants summary)
      (is (= 1 (cram-xform.evaluation:variant-summary-runs original)))
      (is (= 0 (cram-xform.evaluation:variant-summary-runs transformed)))
      (is (null (cram-xform.evaluation:variant-summary-error-percent transformed)))
      (is (null (cram-xform.evaluation:variant-statistic transformed :navigation-distance :mean)))
      (is (null (cram-xform.evaluation:variant-comparison transformed :navigation-distance
                                                          :percent-change))))))
