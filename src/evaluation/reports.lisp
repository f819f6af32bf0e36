;;;; Writing an experiment's reports: samples.csv, summary.json, report.md, box plots, the stdout table.

(in-package #:cram-xform.evaluation)

(defun experiment-figures (experiment directory)
  "The figures EXPERIMENT's figures function draws into DIRECTORY, as a list of
(caption . pathname); none when it has no such function."
  (alexandria:when-let ((function (experiment-figures-function experiment)))
    (let ((figures (funcall function directory)))
      (unless (and (alexandria:proper-list-p figures)
                   (every (lambda (figure) (and (consp figure) (stringp (car figure))
                                                (pathnamep (cdr figure))))
                          figures))
        (experiment-error "The figures function of ~a returned ~s, not a list of ~
                           (caption . pathname)." (experiment-name experiment) figures))
      figures)))

(defun write-reports (experiment store out &key shard (stream *standard-output*))
  "Write the reports of EXPERIMENT's runs in STORE (those of its variants and of
the seeds of SHARD) into the directory OUT: samples.csv, summary.json,
report.md, a box plot PNG per plotted metric and the figures of the
experiment's figures function; print its table on STREAM
(NIL: no table).  Returns the `experiment-summary'."
  (let* ((out (ensure-directories-exist (output-directory out)))
         (runs (stored-runs store (experiment-name experiment)
                            :variants (experiment-variants experiment)
                            :seeds (shard-seeds (experiment-seeds experiment) shard)))
         (summary (summarize-experiment experiment runs
                                        :shard shard
                                        :plots (write-box-plots experiment runs out)
                                        :figures (experiment-figures experiment out))))
    (write-samples-csv runs (merge-pathnames "samples.csv" out))
    (write-summary-json (list summary) (merge-pathnames "summary.json" out))
    (write-markdown-report (list summary) (merge-pathnames "report.md" out))
    (when stream
      (print-report-table summary stream))
    summary))
