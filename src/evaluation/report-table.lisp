;;;; The report tables, like the thesis' Tables 4.1 to 4.6: on stdout as text, in report.md as Markdown.

(in-package #:cram-xform.evaluation)

(defparameter *report-table-columns*
  '("variant" "samples" "nav_dist_mean" "nav_dist_var" "p_nav" "grip_dist_mean"
    "total_dist_mean" "actions_mean" "error_pct" "duration_mean")
  "The columns of an experiment's table.")

(defun variant-row (summary)
  "The table row of the `variant-summary' SUMMARY."
  (flet ((mean-of (key) (rounded-number-text (variant-statistic summary key :mean))))
    (list (variant-summary-variant summary)
          (princ-to-string (variant-summary-runs summary))
          (mean-of :navigation-distance)
          (rounded-number-text (variant-statistic summary :navigation-distance :variance))
          (if (variant-summary-comparisons summary)
              (p-value-text (variant-comparison summary :navigation-distance :p-value))
              "")
          (mean-of :gripper-distance)
          (mean-of :total-distance)
          (mean-of :actions)
          (rounded-number-text (variant-summary-error-percent summary) 1)
          (mean-of :duration))))

(defun change-row (summary)
  "The row of percent changes of the `variant-summary' SUMMARY against the
baseline; the error share changes in percentage points."
  (flet ((change-of (key) (percent-change-text (variant-comparison summary key :percent-change))))
    (list (format nil "change ~a" (variant-summary-variant summary))
          ""
          (change-of :navigation-distance)
          "" ""
          (change-of :gripper-distance)
          (change-of :total-distance)
          (change-of :actions)
          (let ((points (variant-summary-error-percent-change summary)))
            (if points (format nil "~:[~;+~]~,1f" (>= points 0) points) "-"))
          (change-of :duration))))

(defun report-table-rows (summary)
  "The rows of the `experiment-summary' SUMMARY's table: the baseline, then
each other variant followed by its row of changes."
  (destructuring-bind (baseline &rest others) (experiment-summary-variants summary)
    (cons (variant-row baseline)
          (loop for other in others
                collect (variant-row other)
                collect (change-row other)))))

(defun print-text-table (header rows stream)
  "Print HEADER and ROWS (lists of strings) on STREAM as aligned text columns,
the first left-aligned and the others right-aligned."
  (let ((widths (apply #'mapcar (lambda (&rest cells) (reduce #'max cells :key #'length))
                       header rows)))
    (flet ((print-row (row)
             (loop for cell in row
                   for width in widths
                   for first = t then nil
                   do (if first
                          (format stream "~va" width cell)
                          (format stream "  ~v@a" width cell)))
             (terpri stream)))
      (print-row header)
      (print-row (mapcar (lambda (width) (make-string width :initial-element #\-)) widths))
      (mapc #'print-row rows))))

(defun print-markdown-table (header rows stream)
  "Print HEADER and ROWS (lists of strings) on STREAM as a Markdown table."
  (format stream "| ~{~a~^ | ~} |~%" header)
  (format stream "|~{~a~^|~}|~%" (cons ":---" (make-list (1- (length header))
                                                          :initial-element "---:")))
  (dolist (row rows)
    (format stream "| ~{~a~^ | ~} |~%" row)))

(defun print-report-table (summary &optional (stream *standard-output*))
  "Print the table of the `experiment-summary' SUMMARY on STREAM, under its name."
  (format stream "~&~%~a~@[ (shard ~a)~]~%" (experiment-summary-name summary)
          (experiment-summary-shard summary))
  (print-text-table *report-table-columns* (report-table-rows summary) stream)
  (finish-output stream))

(defun comparison-rows (summary)
  "The rows of the per-metric comparison of the `experiment-summary' SUMMARY:
metric, variant, mean, baseline mean, change, t, df and one-tailed p."
  (destructuring-bind (baseline &rest others) (experiment-summary-variants summary)
    (loop for other in others
          nconc (loop for (key . nil) in (variant-summary-comparisons other)
                      collect (list (metric-column key)
                                    (variant-summary-variant other)
                                    (rounded-number-text (variant-statistic other key :mean))
                                    (rounded-number-text (variant-statistic baseline key :mean))
                                    (percent-change-text (variant-comparison other key
                                                                             :percent-change))
                                    (rounded-number-text (variant-comparison other key
                                                                             :t-statistic))
                                    (rounded-number-text (variant-comparison other key
                                                                             :degrees-of-freedom))
                                    (let ((p (variant-comparison other key :p-value)))
                                      (cond ((null p) "-")
                                            ((< p 0.001d0) (format nil "~,2,,,,,'eE" p))
                                            (t (format nil "~,4f" p)))))))))

(defun write-markdown-section (summary directory stream)
  "Write the report.md section of the `experiment-summary' SUMMARY on STREAM,
linking its plots relative to DIRECTORY."
  (format stream "## ~a~@[ (shard ~a)~]~%~%" (experiment-summary-name summary)
          (experiment-summary-shard summary))
  (when (plusp (length (experiment-summary-description summary)))
    (format stream "~a~%~%" (experiment-summary-description summary)))
  (format stream "Means over the runs without error; error_pct is the share of runs with a ~
                  failed fetch or delivery (or that did not finish), left out of the ~
                  statistics as in the thesis.  p_nav is the one-tailed Welch p-value that ~
                  the variant navigates less than ~a; the change rows give percent changes ~
                  of the means and the error share's change in points.~%~%"
          (experiment-summary-baseline summary))
  (print-markdown-table *report-table-columns* (report-table-rows summary) stream)
  (let ((rows (comparison-rows summary)))
    (when rows
      (format stream "~%Every metric against ~a (one-tailed Welch t-test that the ~
                      variant's mean is lower):~%~%"
              (experiment-summary-baseline summary))
      (print-markdown-table '("metric" "variant" "mean" "baseline mean" "change" "t" "df"
                              "p (lower)")
                            rows stream)))
  (format stream "~%Runs:~%~%")
  (dolist (variant (experiment-summary-variants summary))
    (format stream "- ~a: ~d run~:p, ~d with error (~d failed, ~d crashed)~@[, ~,3f s wall time ~
                    per run~]~%"
            (variant-summary-variant variant) (variant-summary-runs variant)
            (variant-summary-errors variant) (variant-summary-failed variant)
            (variant-summary-crashed variant) (variant-summary-wall-seconds variant))
    (loop for (message . count) in (variant-summary-failures variant)
          repeat 5
          do (format stream "  - ~d x `~a`~%" count
                     (substitute #\Space #\Newline (substitute #\' #\` message)))))
  (when (experiment-summary-plots summary)
    (format stream "~%")
    (dolist (plot (experiment-summary-plots summary))
      (format stream "![~a](~a)~%" (pathname-name plot)
              (uiop:native-namestring (uiop:enough-pathname plot directory)))))
  (when (experiment-summary-figures summary)
    (format stream "~%Figures:~%~%")
    (loop for (caption . path) in (experiment-summary-figures summary)
          do (format stream "- ~a: ![~a](~a)~%" caption caption
                     (uiop:native-namestring (uiop:enough-pathname path directory)))))
  (terpri stream))

(defun write-markdown-report (summaries path)
  "Write report.md at PATH: a section per `experiment-summary' of SUMMARIES.
Returns PATH."
  (with-open-file (stream path :direction :output :if-exists :supersede
                               :external-format :utf-8)
    (format stream "# cram-xform evaluation~%~%")
    (dolist (summary summaries)
      (write-markdown-section summary (uiop:pathname-directory-pathname path) stream)))
  path)
