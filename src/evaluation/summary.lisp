;;;; The summary of an experiment: per variant the statistics of each metric and the tests against the baseline.
;;;;
;;;; As in the thesis, error runs (a failed fetch or delivery, or a sample that
;;;; did not finish) are left out of every metric's statistics and counted as
;;;; the variant's error share.  Each variant after the first is compared with
;;;; the first: percent change of each metric's mean, the one-tailed Welch test
;;;; that its mean is lower, and the change of the error share in points.

(in-package #:cram-xform.evaluation)

(defparameter *report-metrics*
  '((:navigation-distance "nav_dist" "Navigation distance" "m")
    (:gripper-distance "grip_dist" "Gripper distance" "m")
    (:total-distance "total_dist" "Total distance" "m")
    (:actions "actions" "Actions" "")
    (:error "error" "Error" "")
    (:duration "duration" "Projected duration" "s")
    (:container-work "container_work" "Container work" "")
    (:goal-reached "goal_reached" "Goals reached" ""))
  "The metrics the reports know, as (key column label unit): the key the sample
function returns, the column of samples.csv, a label and a unit for plots.")

(defparameter *statistics-metrics*
  (remove :error (mapcar #'first *report-metrics*))
  "The metrics summarized by mean and variance (the error is a share instead).")

(defun metric-column (key)
  "The samples.csv column of the metric KEY, or its lower-case name when the reports do not know it."
  (or (second (assoc key *report-metrics*)) (metric-name key)))

(defun metric-label (key)
  "A label for plots of the metric KEY."
  (or (third (assoc key *report-metrics*)) (metric-name key)))

(defun metric-unit (key)
  "The unit of the metric KEY, a string, empty when it has none."
  (or (fourth (assoc key *report-metrics*)) ""))

(defstruct (variant-summary (:copier nil))
  "What the runs of one VARIANT amount to: RUNS stored, ERRORS among them
(FAILED and CRASHED of those did not finish), ERROR-PERCENT, METRICS an alist
(key . `sample-summary' plist) over the runs without error, COMPARISONS an
alist (key . (:percent-change :t-statistic :degrees-of-freedom :p-value)) and
ERROR-PERCENT-CHANGE against the baseline (NIL for the baseline itself), and
WALL-SECONDS the mean wall time of a run."
  (variant "" :type string)
  (runs 0 :type (integer 0))
  (errors 0 :type (integer 0))
  (failed 0 :type (integer 0))
  (crashed 0 :type (integer 0))
  (error-percent nil)
  (metrics '())
  (comparisons '())
  (error-percent-change nil)
  (wall-seconds nil)
  (failures '()))

(defstruct (experiment-summary (:copier nil))
  "The summary of an experiment NAME: its DESCRIPTION, the BASELINE variant,
VARIANTS (`variant-summary's, baseline first), the SHARD it covers, the
PLOTS written for it (pathnames) and its other FIGURES ((caption . pathname))."
  (name "" :type string)
  (description "" :type string)
  (baseline "" :type string)
  (variants '())
  (shard nil)
  (plots '())
  (figures '()))

;; The functions defstruct made, documented like every exported function.
(setf (documentation 'experiment-summary-name 'function)
      "The name of the experiment SUMMARY summarizes."
      (documentation 'experiment-summary-baseline 'function)
      "The baseline variant of the experiment SUMMARY summarizes."
      (documentation 'experiment-summary-variants 'function)
      "The variant-summaries of SUMMARY, the baseline first."
      (documentation 'variant-summary-variant 'function)
      "The variant SUMMARY summarizes."
      (documentation 'variant-summary-runs 'function)
      "How many runs of its variant SUMMARY covers."
      (documentation 'variant-summary-errors 'function)
      "How many of SUMMARY's runs are error runs."
      (documentation 'variant-summary-error-percent 'function)
      "The share of error runs in SUMMARY, in percent, or NIL without runs.")

(defun metric-values (runs key)
  "The values of the metric KEY of those RUNS without error that have it."
  (loop for run in runs
        for value = (run-metric run key)
        when (and value (not (error-run-p run)))
          collect value))

(defun metric-keys (runs)
  "The statistics metrics, known ones first and then any others, that some of RUNS have."
  (let ((present (remove-duplicates (loop for run in runs
                                          nconc (loop for key in (run-metrics run) by #'cddr
                                                      collect key)))))
    (append (remove-if-not (lambda (key) (member key present)) *statistics-metrics*)
            (sort (set-difference present (mapcar #'first *report-metrics*)) #'string<))))

(defun failure-counts (runs)
  "The distinct failure messages of RUNS with how often each occurred, most frequent first."
  (let ((counts (make-hash-table :test #'equal)))
    (dolist (run runs)
      (alexandria:when-let ((failure (run-failure run)))
        (incf (gethash failure counts 0))))
    (sort (alexandria:hash-table-alist counts) #'> :key #'cdr)))

(defun summarize-variant (variant runs keys)
  "The `variant-summary' of RUNS, the runs of VARIANT, for the metrics KEYS."
  (let ((errors (count-if #'error-run-p runs)))
    (make-variant-summary
     :variant variant
     :runs (length runs)
     :errors errors
     :failed (count :failed runs :key #'run-status)
     :crashed (count :crashed runs :key #'run-status)
     :error-percent (when runs (* 100d0 (/ errors (length runs))))
     :metrics (loop for key in keys collect (cons key (sample-summary (metric-values runs key))))
     :wall-seconds (when runs (mean (mapcar #'run-wall-seconds runs)))
     :failures (failure-counts runs))))

(defun compare-variants (baseline-runs runs keys)
  "For each metric of KEYS, RUNS against BASELINE-RUNS: the percent change of
the mean and the one-tailed Welch test that RUNS' mean is lower."
  (loop for key in keys
        collect (let* ((original (metric-values baseline-runs key))
                       (transformed (metric-values runs key))
                       (test (welch-t-test original transformed)))
                  (list key
                        :percent-change (when (and original transformed)
                                          (percent-change (mean original) (mean transformed)))
                        :t-statistic (welch-test-t-statistic test)
                        :degrees-of-freedom (welch-test-degrees-of-freedom test)
                        :p-value (welch-test-p-value test)))))

(defun summarize-experiment (experiment runs &key shard plots figures)
  "The `experiment-summary' of EXPERIMENT from RUNS, its stored runs (of any
variants; those of other variants are ignored); SHARD, PLOTS and FIGURES are
recorded."
  (let* ((variants (experiment-variants experiment))
         (keys (metric-keys runs))
         (runs-by-variant (mapcar (lambda (variant)
                                    (remove variant runs :key #'run-variant :test #'string/=))
                                  variants))
         (baseline-runs (first runs-by-variant))
         (baseline-summary (summarize-variant (first variants) baseline-runs keys)))
    (make-experiment-summary
     :name (experiment-name experiment)
     :description (experiment-description experiment)
     :baseline (first variants)
     :shard shard
     :plots plots
     :figures figures
     :variants (cons baseline-summary
                     (loop for variant in (rest variants)
                           for variant-runs in (rest runs-by-variant)
                           collect (let ((summary (summarize-variant variant variant-runs keys)))
                                     (setf (variant-summary-comparisons summary)
                                           (mapcar (lambda (entry) (cons (first entry) (rest entry)))
                                                   (compare-variants baseline-runs variant-runs keys))
                                           (variant-summary-error-percent-change summary)
                                           (let ((before (variant-summary-error-percent
                                                          baseline-summary))
                                                 (after (variant-summary-error-percent summary)))
                                             (when (and before after) (- after before))))
                                     summary))))))

(defun variant-statistic (summary key statistic)
  "The STATISTIC (:count, :mean, :variance or :standard-deviation) of the metric
KEY in the variant SUMMARY, or NIL."
  (getf (cdr (assoc key (variant-summary-metrics summary))) statistic))

(defun variant-comparison (summary key item)
  "The ITEM (:percent-change, :t-statistic, :degrees-of-freedom or :p-value) of
the metric KEY of the variant SUMMARY against the baseline, or NIL."
  (getf (cdr (assoc key (variant-summary-comparisons summary))) item))
