;;;; The runner: runs every sample of an experiment that the store lacks, on worker processes.
;;;;
;;;; `run-experiment' asks the store (OUT/runs.sqlite) which (variant, seed)
;;;; pairs of the experiment's shard are done, and hands the others to WORKERS
;;;; worker processes (see worker.lisp), one thread of this process per
;;;; worker: the thread takes the next sample, sends it, and stores the result
;;;; the moment it comes back, each in its own transaction.  A worker that dies
;;;; mid-run is replaced and its sample run again (a sample that kills its
;;;; worker twice is stored as :crashed, so that it cannot stop the batch for
;;;; ever).  With 0 workers the samples run in this process, one after the
;;;; other -- the way to debug a sample function at the REPL.  Killing the
;;;; whole runner loses at most the samples in progress; running it again with
;;;; the same arguments resumes.  Every sample runs with the random state of its
;;;; seed, so the metrics do not depend on the number of workers.

(in-package #:cram-xform.evaluation)

(defparameter *worker-attempts* 2
  "How many worker processes may die running one sample before it is stored as :crashed.")

(define-condition runner-error (error)
  ((experiment :initarg :experiment :reader runner-error-experiment)
   (cause :initarg :cause :reader runner-error-cause))
  (:report (lambda (condition stream)
             (format stream "The runner of ~a stopped: ~a"
                     (experiment-name (runner-error-experiment condition))
                     (condition-message (runner-error-cause condition)))))
  (:documentation "Signalled by `run-experiment' when its workers cannot run
the experiment at all (they fail to start); the runs stored so far stay stored."))

(defstruct (batch (:constructor %make-batch (experiment store jobs progress on-event log-directory))
                  (:copier nil))
  "The samples being run: the JOBS still to hand out, (variant seed attempts),
and what the worker threads share."
  (experiment nil :read-only t)
  (store nil :read-only t)
  (jobs '())
  (progress nil :read-only t)
  (on-event nil :read-only t)
  (log-directory nil :read-only t)
  (lock (bt:make-lock "batch") :read-only t)
  (failure nil)
  (workers '()))

(defun notify (batch event &rest arguments)
  "Tell BATCH's observer, if it has one, of EVENT with the property list ARGUMENTS."
  (alexandria:when-let ((on-event (batch-on-event batch)))
    (apply on-event event arguments)))

(defun next-job (batch)
  "The next sample of BATCH to run, or NIL when none is left or the batch failed."
  (bt:with-lock-held ((batch-lock batch))
    (unless (batch-failure batch)
      (pop (batch-jobs batch)))))

(defun finish-job (batch run)
  "Store RUN, the result of one of BATCH's samples, and count it."
  (record-run (batch-store batch) run)
  (bt:with-lock-held ((batch-lock batch))
    (advance-progress (batch-progress batch)))
  (notify batch :run-finished :run run))

(defun lose-job (batch job worker reason)
  "The worker process WORKER died running JOB: run it again later, or store it
as :crashed when it has killed `*worker-attempts*' workers."
  (destructuring-bind (variant seed attempts) job
    (if (< (1+ attempts) *worker-attempts*)
        (bt:with-lock-held ((batch-lock batch))
          (push (list variant seed (1+ attempts)) (batch-jobs batch)))
        (finish-job batch (make-run :experiment-name (experiment-name (batch-experiment batch))
                                    :variant variant :seed seed :status :crashed
                                    :failure (format nil "~d worker processes died running it; ~
                                                          the last: ~a"
                                                     *worker-attempts* reason)
                                    :worker (or (worker-name worker) ""))))))

(defun fail-batch (batch condition)
  "Stop handing out BATCH's samples because of CONDITION."
  (bt:with-lock-held ((batch-lock batch))
    (unless (batch-failure batch)
      (setf (batch-failure batch) condition))))

(defun launch-worker (batch slot)
  "Start the worker process of the thread SLOT of BATCH."
  (let ((worker (start-worker (batch-experiment batch)
                              (merge-pathnames (format nil "worker-~d.log" slot)
                                               (batch-log-directory batch)))))
    (bt:with-lock-held ((batch-lock batch))
      (push worker (batch-workers batch)))
    (notify batch :worker-started :slot slot :pid (worker-pid worker))
    worker))

(defun retire-worker (batch worker)
  "Stop WORKER and forget it."
  (bt:with-lock-held ((batch-lock batch))
    (setf (batch-workers batch) (remove worker (batch-workers batch))))
  (stop-worker worker))

(defun worker-thread-loop (batch slot)
  "What the thread SLOT of BATCH does: run samples on its worker process until
none is left, replacing the process when it dies."
  (let ((worker nil))
    (unwind-protect
         (handler-case
             (loop for job = (next-job batch)
                   while job
                   do (destructuring-bind (variant seed attempts) job
                        (declare (ignore attempts))
                        (unless worker
                          (setf worker (launch-worker batch slot)))
                        (notify batch :run-started :slot slot :pid (worker-pid worker)
                                                   :variant variant :seed seed)
                        (handler-case (finish-job batch (worker-run worker variant seed))
                          (worker-died (condition)
                            (retire-worker batch worker)
                            (lose-job batch job worker (worker-died-reason condition))
                            (setf worker nil)))))
           (error (condition)
             (fail-batch batch condition)))
      (when worker
        (retire-worker batch worker)))))

(defun run-in-processes (batch worker-count)
  "Run BATCH's samples on WORKER-COUNT worker processes, one thread each."
  (let ((threads (loop for slot from 1 to worker-count
                       collect (let ((slot slot))
                                 (bt:make-thread (lambda () (worker-thread-loop batch slot))
                                                 :name (format nil "cram-xform worker ~d" slot))))))
    (let ((joined nil))
      (unwind-protect (progn (mapc #'bt:join-thread threads)
                             (setf joined t))
        (unless joined
          ;; This thread was interrupted: stop handing out samples and end the
          ;; worker processes, which ends their threads.
          (fail-batch batch (make-condition 'simple-error :format-control "interrupted"))
          (dolist (worker (bt:with-lock-held ((batch-lock batch)) (batch-workers batch)))
            (uiop:terminate-process (worker-process worker) :urgent t))
          (dolist (thread threads)
            (when (bt:thread-alive-p thread)
              (bt:join-thread thread))))))))

(defun run-in-this-process (batch)
  "Run BATCH's samples one after the other in this process."
  (let ((experiment (batch-experiment batch)))
    (when (batch-jobs batch)
      (run-setup experiment))
    (loop for job = (next-job batch)
          while job
          do (destructuring-bind (variant seed attempts) job
               (declare (ignore attempts))
               (notify batch :run-started :slot 0 :pid (sb-posix:getpid)
                                          :variant variant :seed seed)
               (finish-job batch (run-sample experiment variant seed))))))

(defun run-missing-samples (experiment store &key (workers 2) shard (out #p"results/")
                                                  (progress-stream *error-output*) on-event)
  "Run the samples of EXPERIMENT's shard SHARD that STORE lacks, storing each as
it finishes, on WORKERS worker processes (0: in this process), with their logs
in OUT/logs/ and a progress bar on PROGRESS-STREAM (NIL for none).  ON-EVENT,
when given, is called from the runner's threads as (ON-EVENT :worker-started
:slot s :pid p), (ON-EVENT :run-started :slot s :pid p :variant v :seed n) and
(ON-EVENT :run-finished :run run).  Returns how many samples it ran."
  (check-type workers (integer 0))
  (let* ((name (experiment-name experiment))
         (samples (experiment-samples experiment :shard shard))
         (done (let ((table (make-hash-table :test #'equal)))
                 (dolist (variant (experiment-variants experiment) table)
                   (dolist (seed (completed-seeds store name variant))
                     (setf (gethash (list variant seed) table) t)))))
         (missing (remove-if (lambda (sample) (gethash sample done)) samples))
         (batch (%make-batch experiment store
                             (mapcar (lambda (sample) (append sample (list 0))) missing)
                             (make-progress name (length samples)
                                            (- (length samples) (length missing))
                                            progress-stream)
                             on-event
                             (merge-pathnames "logs/" (output-directory out)))))
    (when missing
      ;; Compiled here first, so that the workers only load.
      (let ((*compile-verbose* nil) (*compile-print* nil))
        (asdf:load-systems* (experiment-systems experiment)))
      (if (zerop workers)
          (run-in-this-process batch)
          (run-in-processes batch (min workers (length missing)))))
    (finish-progress (batch-progress batch))
    (alexandria:when-let ((failure (batch-failure batch)))
      (error 'runner-error :experiment experiment :cause failure))
    (length missing)))

(defun run-store-file (out)
  "The run store's file in the directory OUT."
  (merge-pathnames "runs.sqlite" (output-directory out)))

(defun run-experiment (experiment &key (out #p"results/") (workers 2) shard
                                       (progress-stream *error-output*) on-event
                                       (report t) (report-stream *standard-output*))
  "Run EXPERIMENT: every sample of its shard SHARD (`k/n', or NIL for all) that
OUT/runs.sqlite does not hold yet, on WORKERS worker processes (0: in this
process), with a progress bar on PROGRESS-STREAM; then, when REPORT is true,
write its reports into OUT and print its table on REPORT-STREAM.  Runs stored
by an earlier, interrupted call are not run again.  ON-EVENT is as for
`run-missing-samples'.  Returns the experiment's summary (see
`summarize-experiment') and, as second value, how many samples it ran."
  (let ((out (output-directory out)))
    (ensure-directories-exist out)
    (with-run-store (store (run-store-file out))
      (let ((ran (run-missing-samples experiment store :workers workers :shard shard :out out
                                                       :progress-stream progress-stream
                                                       :on-event on-event)))
        (values (if report
                    (write-reports experiment store out :shard shard :stream report-stream)
                    (summarize-experiment experiment
                                          (stored-runs store (experiment-name experiment)
                                                       :variants (experiment-variants experiment)
                                                       :seeds (shard-seeds
                                                               (experiment-seeds experiment)
                                                               shard))))
                ran)))))

(defun experiment-directory (experiment out)
  "The directory OUT/<name>/ of EXPERIMENT's reports among several."
  (merge-pathnames (make-pathname :directory (list :relative (experiment-name experiment))) out))

(defun write-experiments-reports (experiments store out &key shard
                                                            (report-stream *standard-output*))
  "Write the reports of each of EXPERIMENTS, from their runs in STORE (those of
the seeds of SHARD), into OUT/<name>/, and the reports covering them all into
OUT: report.md, summary.json and samples.csv (with a first column naming the
experiment); print their tables on REPORT-STREAM (NIL: none).  Returns the
summaries."
  (let* ((out (output-directory out))
         (summaries (loop for experiment in experiments
                          collect (write-reports experiment store
                                                 (experiment-directory experiment out)
                                                 :shard shard :stream nil))))
    (write-summary-json summaries (merge-pathnames "summary.json" out))
    (write-markdown-report summaries (merge-pathnames "report.md" out))
    (write-experiments-samples-csv
     (loop for experiment in experiments
           collect (cons (experiment-name experiment)
                         (stored-runs store (experiment-name experiment)
                                      :variants (experiment-variants experiment)
                                      :seeds (shard-seeds (experiment-seeds experiment) shard))))
     (merge-pathnames "samples.csv" out))
    (when report-stream
      (dolist (summary summaries)
        (print-report-table summary report-stream)))
    summaries))

(defun run-experiments (experiments &key (out #p"results/") (workers 2) shard
                                         (progress-stream *error-output*) on-event
                                         (report-stream *standard-output*))
  "Run EXPERIMENTS (distinct names) one after the other as `run-experiment'
does, all into the one store OUT/runs.sqlite, and write each one's reports into
OUT/<name>/; then OUT/report.md, OUT/summary.json and OUT/samples.csv cover
them all, and their tables are printed on REPORT-STREAM.  Returns the
summaries."
  (let ((out (output-directory out))
        (names (mapcar #'experiment-name experiments)))
    (unless (= (length names) (length (remove-duplicates names :test #'string=)))
      (experiment-error "run-experiments: the experiment names ~s are not distinct." names))
    (ensure-directories-exist out)
    (with-run-store (store (run-store-file out))
      (dolist (experiment experiments)
        (run-missing-samples experiment store :workers workers :shard shard :out out
                                              :progress-stream progress-stream
                                              :on-event on-event))
      (write-experiments-reports experiments store out :shard shard
                                                       :report-stream report-stream))))
