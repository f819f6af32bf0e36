;;;; Tests of the thesis' experiments: make eval's, make run's and make merge's functions on real scenarios.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(defun quiet-evaluation (directory &rest arguments)
  "Evaluate (see cram-xform.evaluation:evaluate) with ARGUMENTS into DIRECTORY,
printing nothing; returns the summary."
  (apply #'cram-xform.evaluation:evaluate :out directory :progress-stream nil
                                          :report-stream nil arguments))

(test the-thesis-experiments-are-chapter-4s
  (let ((experiments (cram-xform.evaluation:thesis-experiments)))
    (is (equal '("scenario-1-4" "scenario-1-3" "scenario-1-2" "scenario-2" "scenario-3")
               (mapcar #'cram-xform.evaluation:experiment-name experiments)))
    (is (equal '(200 50 50 50 50)
               (mapcar (lambda (experiment)
                         (length (cram-xform.evaluation:experiment-seeds experiment)))
                       experiments)))
    (is (equal '(("original" "both-hands" "tray") ("original" "both-hands" "tray")
                 ("original" "both-hands" "tray") ("original" "environment")
                 ("original" "both-hands+environment"))
               (mapcar #'cram-xform.evaluation:experiment-variants experiments))))
  (is (equal '(3 3 3 3 3)
             (mapcar (lambda (experiment) (length (cram-xform.evaluation:experiment-seeds experiment)))
                     (cram-xform.evaluation:thesis-experiments :samples 3)))))

(test an-eval-of-three-samples-produces-every-report-file
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((table (make-string-output-stream))
           (summary (cram-xform.evaluation:evaluate :scenario 1 :items 2 :rules "both-hands"
                                                    :samples 3 :workers 0 :out directory
                                                    :progress-stream nil :report-stream table))
           (text (get-output-stream-string table)))
      (is (string= "scenario-1-2" (cram-xform.evaluation:experiment-summary-name summary)))
      (is (search "change both-hands" text))
      (is (search "4.5" text))
      (dolist (file (list* "runs.sqlite" "thesis-comparison.md"
                           "figures/original/scenario-1-2-seed-1-end.png"
                           "figures/both-hands/tree-0-recorded.svg"
                           "figures/both-hands/tree-1-both-hands.svg"
                           "figures/both-hands/scenario-1-2-seed-1-end.png"
                           *report-files*))
        (is (probe-file (merge-pathnames file directory)) "~a is missing" file))
      (is (equal '("variant,seed,nav_dist,grip_dist,total_dist,actions,error,duration,container_work,wall_s"
                   "original,1" "original,2" "original,3" "both-hands,1" "both-hands,2" "both-hands,3")
                 (mapcar (lambda (line)
                           (if (char= #\v (char line 0))
                               line
                               (subseq line 0 (position #\, line :start (1+ (position #\, line))))))
                         (read-lines (merge-pathnames "samples.csv" directory)))))
      (let ((report (alexandria:read-file-into-string (merge-pathnames "report.md" directory))))
        (is (search "## scenario-1-2" report))
        (is (search "## Table 4.5: Scenario 1, 2 items, both-hands-rule" report))
        (is (search "(figures/both-hands/tree-1-both-hands.svg)" report))))))

(test two-evals-with-the-same-seed-give-the-same-csv-in-one-process-or-on-two-workers
  (cram-xform.tests:with-temporary-directory (directory)
    (flet ((evaluation (name workers)
             (let ((out (merge-pathnames (format nil "~a/" name) directory)))
               (quiet-evaluation out :scenario 1 :items 2 :rules "both-hands" :samples 3
                                     :seed 7 :workers workers)
               (csv-without-wall-time (merge-pathnames "samples.csv" out)))))
      (let ((first (evaluation "first" 0))
            (again (evaluation "again" 0))
            (workers (evaluation "workers" 2)))
        (is (= 7 (length first)))
        (is (search "original,7," (second first)))
        (is (equal first again))
        (is (equal first workers))))))

(test an-eval-whose-worker-is-killed-ends-with-every-sample-once
  (cram-xform.tests:with-temporary-directory (directory)
    (flet ((subdirectory (name) (merge-pathnames (format nil "~a/" name) directory)))
      (let ((started 0) (killed nil) (lock (bt:make-lock)))
        (quiet-evaluation (subdirectory "killed") :scenario 1 :items 2 :rules "both-hands"
                                                  :samples 3 :workers 2
                          :on-event (lambda (event &key pid &allow-other-keys)
                                      (when (eq event :run-started)
                                        (bt:with-lock-held (lock)
                                          (when (= (incf started) 3)
                                            (setf killed pid)
                                            (kill-process pid))))))
        (is (integerp killed))
        (is (equal '(("both-hands" 3) ("original" 3))
                   (runs-per-variant (subdirectory "killed") "scenario-1-2")))
        (quiet-evaluation (subdirectory "reference") :scenario 1 :items 2 :rules "both-hands"
                                                     :samples 3 :workers 0)
        (is (equal (csv-without-wall-time (merge-pathnames "samples.csv" (subdirectory "reference")))
                   (csv-without-wall-time (merge-pathnames "samples.csv"
                                                           (subdirectory "killed")))))))))

(test an-eval-with-no-rule-runs-the-original-plan-only
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((summary (quiet-evaluation directory :scenario 2 :rules "none" :samples 1 :workers 0)))
      (is (equal '("original")
                 (mapcar #'cram-xform.evaluation:variant-summary-variant
                         (cram-xform.evaluation:experiment-summary-variants summary))))
      (is (not (probe-file (merge-pathnames "thesis-comparison.md" directory))))
      (is (= 2 (length (read-lines (merge-pathnames "samples.csv" directory))))))))

(test shards-of-an-eval-merged-give-the-whole-eval
  (cram-xform.tests:with-temporary-directory (directory)
    (flet ((subdirectory (name) (merge-pathnames (format nil "~a/" name) directory)))
      (dolist (shard '("1/2" "2/2"))
        (quiet-evaluation (subdirectory (substitute #\- #\/ shard))
                          :scenario 2 :rules "environment" :samples 3 :workers 0 :shard shard))
      (quiet-evaluation (subdirectory "whole") :scenario 2 :rules "environment" :samples 3
                                               :workers 0)
      (multiple-value-bind (added summaries)
          (cram-xform.evaluation:merge-evaluations
           (list (uiop:native-namestring (subdirectory "1-2"))
                 (uiop:native-namestring (merge-pathnames "runs.sqlite" (subdirectory "2-2"))))
           (subdirectory "merged") :report-stream nil)
        (is (= 6 added))
        (is (equal '("scenario-2") (mapcar #'cram-xform.evaluation:experiment-summary-name summaries))))
      (is (equal (csv-without-wall-time (merge-pathnames "samples.csv" (subdirectory "whole")))
                 (csv-without-wall-time (merge-pathnames "samples.csv" (subdirectory "merged")))))
      (is (probe-file (merge-pathnames "thesis-comparison.md" (subdirectory "merged"))))
      (is (zerop (cram-xform.evaluation:merge-evaluations (list (namestring (subdirectory "1-2")))
                                                          (subdirectory "merged")
                                                          :report-stream nil))))))

(test experiment-names-say-their-scenario
  (is (equal '(1 4) (multiple-value-list
                     (cram-xform.evaluation::parse-experiment-name "scenario-1-4"))))
  (is (equal '(3 nil) (multiple-value-list
                       (cram-xform.evaluation::parse-experiment-name "scenario-3"))))
  (is (null (cram-xform.evaluation::parse-experiment-name "scenario-1")))
  (is (null (cram-xform.evaluation::parse-experiment-name "scenario-2-4")))
  (is (null (cram-xform.evaluation::parse-experiment-name "random-walks"))))

(test make-run-runs-every-thesis-experiment-into-one-report
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((table (make-string-output-stream))
           (summaries (cram-xform.evaluation:run-thesis-experiments
                       :samples 1 :workers 0 :out directory :progress-stream nil
                       :report-stream table))
           (text (get-output-stream-string table)))
      (is (= 5 (length summaries)))
      (dolist (file '("report.md" "summary.json" "samples.csv" "thesis-comparison.md" "runs.sqlite"
                      "scenario-1-4/samples.csv" "scenario-1-4/nav_dist.png"
                      "scenario-3/figures/both-hands+environment/tree-0-recorded.svg"
                      "scenario-2/figures/environment/scenario-2-seed-1-end.png"))
        (is (probe-file (merge-pathnames file directory)) "~a is missing" file))
      ;; The header and a run of each of the 3 + 3 + 3 + 2 + 2 variants.
      (is (= 14 (length (read-lines (merge-pathnames "samples.csv" directory)))))
      (is (search "experiment,variant,seed," (first (read-lines (merge-pathnames "samples.csv"
                                                                                 directory)))))
      (dolist (table-name '("4.1" "4.2" "4.3" "4.4" "4.5" "4.6" "scenario 2"))
        (is (search (format nil "## Table ~a:" table-name)
                    (alexandria:read-file-into-string (merge-pathnames "report.md" directory)))))
      (is (search "scenario-3" text))
      (is (search "Against the thesis" text))
      ;; Merged elsewhere, the store gives back all five experiments.
      (let ((merged (merge-pathnames "merged/" directory)))
        (is (= 13 (cram-xform.evaluation:merge-evaluations (list (namestring directory)) merged
                                                           :report-stream nil)))
        (is (equal (read-lines (merge-pathnames "samples.csv" directory))
                   (read-lines (merge-pathnames "samples.csv" merged))))))))
