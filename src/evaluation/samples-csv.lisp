;;;; samples.csv: one line per run, the columns of the thesis' data set.

(in-package #:cram-xform.evaluation)

(defparameter *samples-csv-columns*
  '("variant" "seed" "nav_dist" "grip_dist" "total_dist" "actions" "error" "duration"
    "container_work" "wall_s")
  "The header of samples.csv.")

(defun csv-field (text)
  "TEXT as a CSV field: quoted, with quotes doubled, when it holds a comma, a
quote or a line break."
  (if (find-if (lambda (character) (find character '(#\, #\" #\Newline #\Return))) text)
      (format nil "\"~a\"" (cl-ppcre:regex-replace-all "\"" text "\"\""))
      text))

(defun run-csv-fields (run)
  "The fields of RUN's line in samples.csv: an empty field for a metric it
lacks; the error column 1 for an error run (see `error-run-p') and 0 otherwise."
  (flet ((metric (key)
           (let ((value (run-metric run key)))
             (if value (exact-number-text value) ""))))
    (list (run-variant run)
          (exact-number-text (run-seed run))
          (metric :navigation-distance)
          (metric :gripper-distance)
          (metric :total-distance)
          (metric :actions)
          (if (error-run-p run) "1" "0")
          (metric :duration)
          (metric :container-work)
          (exact-number-text (run-wall-seconds run)))))

(defun write-samples-csv (runs path)
  "Write RUNS, in their order, to the CSV file PATH, one line per run, under the
header `*samples-csv-columns*'.  Returns PATH."
  (with-open-file (stream path :direction :output :if-exists :supersede
                               :external-format :utf-8)
    (format stream "~{~a~^,~}~%" *samples-csv-columns*)
    (dolist (run runs)
      (format stream "~{~a~^,~}~%" (mapcar #'csv-field (run-csv-fields run)))))
  path)

(defun write-experiments-samples-csv (experiment-runs path)
  "Write the runs of several experiments to the CSV file PATH: EXPERIMENT-RUNS
is a list of (experiment-name . runs), written in order, one line per run
under the header `*samples-csv-columns*' with a first column, experiment.
Returns PATH."
  (with-open-file (stream path :direction :output :if-exists :supersede
                               :external-format :utf-8)
    (format stream "experiment,~{~a~^,~}~%" *samples-csv-columns*)
    (loop for (name . runs) in experiment-runs
          do (dolist (run runs)
               (format stream "~{~a~^,~}~%"
                       (mapcar #'csv-field (cons name (run-csv-fields run)))))))
  path)
