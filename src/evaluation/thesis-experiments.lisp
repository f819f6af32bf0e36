;;;; The thesis' experiments (chapter 4): `evaluate' (make eval), `run-thesis-experiments' (make run), `merge-evaluations' (make merge).

(in-package #:cram-xform.evaluation)

(defparameter *thesis-experiments*
  '((:scenario 1 :items 4 :variants ("original" "both-hands" "tray"))
    (:scenario 1 :items 3 :variants ("original" "both-hands" "tray"))
    (:scenario 1 :items 2 :variants ("original" "both-hands" "tray"))
    (:scenario 2 :variants ("original" "environment"))
    (:scenario 3 :variants ("original" "both-hands+environment")))
  "The experiments of the thesis' chapter 4, as arguments of
`scenario-experiment': scenario 1 with 4, 3 and 2 items, the original plan
against the both-hands-rule (applied as often as it applies) and against the
tray-rule; scenario 2 against the environment-rule; scenario 3 against the
both-hands-rule and then the environment-rule.")

(defparameter *thesis-tables-by-variant*
  '(("scenario-1-4" "both-hands" "4.1") ("scenario-1-4" "tray" "4.2")
    ("scenario-1-3" "both-hands" "4.3") ("scenario-1-3" "tray" "4.4")
    ("scenario-1-2" "both-hands" "4.5") ("scenario-1-2" "tray" "4.6")
    ("scenario-2" "environment" "scenario 2"))
  "Which of the thesis' published comparisons (see `*thesis-results*') each
(experiment variant) of ours repeats.")

(defun thesis-experiments (&key samples (seed 1) (recording-seed 0))
  "The experiments of `*thesis-experiments*', SAMPLES seeds each from SEED on
(by default the thesis' numbers: 200 for scenario 1 with 4 items, 50 for the
others), their transformed plans built from the runs recorded from
RECORDING-SEED on."
  (mapcar (lambda (arguments)
            (apply #'scenario-experiment :samples samples :seed seed
                                         :recording-seed recording-seed arguments))
          *thesis-experiments*))

;;; The comparison with the thesis.

(defun thesis-comparisons (summaries)
  "The (table summary variant) triples of those variants of SUMMARIES
(experiment-summaries) that repeat one of the thesis' published comparisons,
in the thesis' order."
  (loop for (name variant table) in *thesis-tables-by-variant*
        for summary = (find name summaries :key #'experiment-summary-name :test #'string=)
        when (and summary (find variant (experiment-summary-variants summary)
                                :key #'variant-summary-variant :test #'string=))
          collect (list table summary variant)))

(defun print-thesis-comparison (comparisons stream)
  "Print COMPARISONS, (table summary variant) triples, on STREAM as one text
table: per table and metric the thesis' change and ours, whether they go the
same way, and the significance of the navigation distance's."
  (format stream "~&~%Against the thesis (change of the transformed plan; p one-tailed)~%")
  (print-text-table '("table" "experiment" "metric" "thesis" "ours" "same direction"
                      "thesis significance" "our p")
                    (loop for (table summary variant) in comparisons
                          nconc (loop for row in (thesis-comparison-rows table summary variant)
                                      for first = t then nil
                                      collect (list* (if first table "")
                                                     (if first
                                                         (format nil "~a ~a"
                                                                 (experiment-summary-name summary)
                                                                 variant)
                                                         "")
                                                     row)))
                    stream)
  (finish-output stream))

(defun write-thesis-comparison-reports (summaries out &key (stream *standard-output*))
  "When some of SUMMARIES repeat the thesis' comparisons, write them beside the
thesis into OUT/thesis-comparison.md, append that to OUT/report.md and print
them on STREAM (NIL: not printed).  Returns the file written, or NIL."
  (let ((comparisons (thesis-comparisons summaries)))
    (when comparisons
      (let ((path (write-thesis-comparison comparisons (merge-pathnames "thesis-comparison.md" out)))
            (report (merge-pathnames "report.md" out)))
        (when (probe-file report)
          (with-open-file (output report :direction :output :if-exists :append
                                         :external-format :utf-8)
            (format output "~%~a" (alexandria:read-file-into-string path :external-format :utf-8))))
        (when stream
          (print-thesis-comparison comparisons stream))
        path))))

;;; make eval, make run, make merge.

(defun evaluate (&key (scenario 1) (items 4) rules samples (seed 1) (workers 2)
                      (out #p"results/") shard (recording-seed 0) on-event
                      (progress-stream *error-output*) (report-stream *standard-output*))
  "Evaluate the thesis' scenario SCENARIO (1, 2 or 3; scenario 1 with ITEMS
items): record one run of its original plan, apply RULES to it (rule names,
as a list or a string \"both-hands,environment\", applied in that order as
often as they apply; none compares nothing), and project the original and
the transformed plan SAMPLES times each (by default the thesis' number) with
the seeds SEED, SEED + 1, ... on WORKERS worker processes (0: in this
process), only every n-th seed for the SHARD k/n.  Every run is stored at
once in OUT/runs.sqlite, so that a call killed and made again resumes; the
reports go into OUT (see `write-reports') with, when the comparison is one of
the thesis', OUT/thesis-comparison.md.  ON-EVENT is as for
`run-missing-samples'.  This is what `make eval' calls.  Returns the
experiment's summary."
  (let* ((rules (parse-rules rules))
         (experiment (scenario-experiment :scenario scenario :items items
                                          :variants (remove-duplicates
                                                     (list *original-variant* (variant-name rules))
                                                     :test #'string=)
                                          :samples samples :seed seed
                                          :recording-seed recording-seed))
         (out (output-directory out))
         (summary (run-experiment experiment :out out :workers workers :shard shard
                                             :on-event on-event
                                             :progress-stream progress-stream
                                             :report-stream report-stream)))
    (write-thesis-comparison-reports (list summary) out :stream report-stream)
    summary))

(defun run-thesis-experiments (&key samples (seed 1) (workers 2) (out #p"results/") shard
                                    (recording-seed 0) (progress-stream *error-output*)
                                    (report-stream *standard-output*))
  "Run all the thesis' experiments (see `*thesis-experiments*'), SAMPLES seeds
each from SEED on (by default 200 for scenario 1 with 4 items and 50 for the
others, as in the thesis), on WORKERS worker processes, only every n-th seed
for the SHARD k/n, into the one store OUT/runs.sqlite (a call killed and made
again resumes); write each experiment's reports into OUT/<experiment>/ and
OUT/report.md, OUT/summary.json, OUT/samples.csv and the comparison with the
thesis, OUT/thesis-comparison.md, printing the tables on REPORT-STREAM.  This
is what `make run' calls.  Returns the summaries."
  (let* ((out (output-directory out))
         (summaries (run-experiments (thesis-experiments :samples samples :seed seed
                                                         :recording-seed recording-seed)
                                     :out out :workers workers :shard shard
                                     :progress-stream progress-stream
                                     :report-stream report-stream)))
    (write-thesis-comparison-reports summaries out :stream report-stream)
    summaries))

(defun parse-experiment-name (name)
  "The scenario and items of the scenario experiment named NAME (see
`scenario-experiment-name') as two values, or NIL when NAME is none."
  (cl-ppcre:register-groups-bind ((#'parse-integer scenario) (#'parse-integer items))
      ("^scenario-([123])(?:-([234]))?$" name)
    (when (eq (null items) (/= scenario 1))
      (values scenario items))))

(defun variant-order (variant)
  "Where VARIANT goes among an experiment's variants: the original first, then
in the order of `*thesis-experiments*', then the others."
  (or (if (string= variant *original-variant*)
          0
          (position variant (remove-duplicates
                             (loop for arguments in *thesis-experiments*
                                   append (getf arguments :variants))
                             :test #'string= :from-end t)
                    :test #'string=))
      most-positive-fixnum))

(defun experiment-order (name)
  "Where the experiment named NAME goes among several: in the order of the
thesis (scenario 1 with 4, 3 and 2 items, scenarios 2 and 3)."
  (multiple-value-bind (scenario items) (parse-experiment-name name)
    (+ (* 10 scenario) (- 4 (or items 4)))))

(defun stored-scenario-experiments (store &key (recording-seed 0))
  "The scenario experiments whose runs STORE holds, rebuilt from the store:
per experiment name its stored variants and seeds, in the thesis' order."
  (loop for name in (sort (remove-if-not #'parse-experiment-name
                                         (stored-experiment-names store))
                          #'< :key #'experiment-order)
        for (scenario items) = (multiple-value-list (parse-experiment-name name))
        when scenario
          collect (let ((variants (stable-sort (stored-variants store name) #'<
                                               :key #'variant-order)))
                    (scenario-experiment
                     :scenario scenario :items (or items 4) :variants variants
                     :recording-seed recording-seed
                     :seeds (sort (remove-duplicates
                                   (loop for variant in variants
                                         append (completed-seeds store name variant)))
                                  #'<)))))

(defun merge-evaluations (sources out &key (recording-seed 0) (report-stream *standard-output*))
  "Combine the runs of SOURCES (the OUT directories, or their runs.sqlite
files, of evaluations run apart, such as the shards of one) into the store
OUT/runs.sqlite, which keeps what it had, and write the reports of every
scenario experiment it then holds into OUT (one experiment) or OUT/<name>/
(several, with the combined report.md, summary.json and samples.csv), and the
comparison with the thesis.  This is what `make merge' calls.  Returns the
number of runs added and, as a second value, the summaries."
  (let ((out (output-directory out))
        (files (mapcar (lambda (source)
                         (let ((path (uiop:parse-native-namestring source)))
                           (if (uiop:directory-pathname-p path)
                               (run-store-file path)
                               (or (and (uiop:file-exists-p path) path)
                                   (run-store-file (output-directory path))))))
                       sources)))
    (unless sources
      (experiment-error "merge-evaluations: there is nothing to merge (no sources given)."))
    (ensure-directories-exist out)
    (with-run-store (store (run-store-file out))
      (let* ((added (merge-run-stores store files))
             (experiments (stored-scenario-experiments store :recording-seed recording-seed))
             (summaries (if (= 1 (length experiments))
                            (list (write-reports (first experiments) store out
                                                 :stream report-stream))
                            (write-experiments-reports experiments store out
                                                       :report-stream report-stream))))
        (write-thesis-comparison-reports summaries out :stream report-stream)
        (values added summaries)))))
