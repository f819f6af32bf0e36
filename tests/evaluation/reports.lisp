;;;; Tests of writing an experiment's reports from its store.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(defparameter *report-files*
  '("samples.csv" "summary.json" "report.md" "nav_dist.png" "grip_dist.png" "actions.png")
  "The files an experiment's reports consist of.")

(test write-reports-writes-every-file-from-the-store
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((experiment (random-walk-experiment :samples 3)))
      (cram-xform.evaluation:with-run-store (store (merge-pathnames "runs.sqlite" directory))
        (let ((*step-scale* 0.75d0))
          (dolist (sample (cram-xform.evaluation:experiment-samples experiment))
            (cram-xform.evaluation:record-run
             store (apply #'cram-xform.evaluation:run-sample experiment sample))))
        (let* ((table (make-string-output-stream))
               (summary (cram-xform.evaluation:write-reports experiment store directory
                                                             :stream table)))
          (is (string= "random-walks" (cram-xform.evaluation:experiment-summary-name summary)))
          (is (search "nav_dist_mean" (get-output-stream-string table)))
          (dolist (file *report-files*)
            (is (probe-file (merge-pathnames file directory)) "~a is missing" file))
          (is (= 7 (length (read-lines (merge-pathnames "samples.csv" directory))))))))))

(test the-figures-of-an-experiment-appear-in-the-report
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((experiment (cram-xform.evaluation:make-experiment
                       :name "figures" :variants '("original") :seeds '(1)
                       :sample-function (lambda (variant seed) (random-walk-sample variant seed 10))
                       :figures-function
                       (lambda (out)
                         (let ((path (merge-pathnames "kitchen-original.png" out)))
                           (alexandria:write-string-into-file "drawn" path :if-exists :supersede)
                           (list (cons "The kitchen after a run" path)))))))
      (cram-xform.evaluation:run-experiment experiment :out directory :workers 0
                                                       :progress-stream nil :report-stream nil)
      (is (search "- The kitchen after a run: ![The kitchen after a run](kitchen-original.png)"
                  (alexandria:read-file-into-string (merge-pathnames "report.md" directory)))))))

(test a-figures-function-must-return-captions-and-paths
  (cram-xform.tests:with-temporary-directory (directory)
    (signals cram-xform.evaluation:experiment-error
      (cram-xform.evaluation:run-experiment
       (cram-xform.evaluation:make-experiment
        :name "figures" :variants '("original") :seeds '(1)
        :sample-function (lambda (variant seed) (random-walk-sample variant seed 10))
        :figures-function (lambda (out) (list (namestring out))))
       :out directory :workers 0 :progress-stream nil :report-stream nil))))
