;;;; Tests of the runner: worker processes, determinism, killed workers and runners, shards.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(defparameter *slow-steps* 1000000
  "Steps of a random walk long enough that a sample is still running when a
test kills its process.")

(defun run-walks (directory &rest keys &key (samples 3) (steps 200) shard (workers 0) on-event)
  "Run the random-walk experiment of SAMPLES seeds and STEPS steps into
DIRECTORY on WORKERS workers, quietly, and return the path of its samples.csv."
  (declare (ignore keys))
  (let ((*step-scale* nil))
    (cram-xform.evaluation:run-experiment
     (random-walk-experiment :samples samples :steps steps)
     :out directory :workers workers :shard shard :on-event on-event
     :progress-stream nil :report-stream nil))
  (merge-pathnames "samples.csv" directory))

(defun runs-per-variant (directory experiment-name)
  "The number of stored runs of each variant of EXPERIMENT-NAME in DIRECTORY, with their statuses."
  (cram-xform.evaluation:with-run-store (store (merge-pathnames "runs.sqlite" directory))
    (let ((counts '()))
      (dolist (run (cram-xform.evaluation:stored-runs store experiment-name) (nreverse counts))
        (let ((entry (assoc (cram-xform.evaluation:run-variant run) counts :test #'string=)))
          (if entry
              (incf (second entry))
              (push (list (cram-xform.evaluation:run-variant run) 1) counts)))))))

(defun kill-process (pid)
  "Kill the process PID at once, as a crash or `kill -9' would."
  (sb-posix:kill pid sb-posix:sigkill))

(test same-seeds-give-the-same-csv-in-one-process-or-on-two-workers
  (cram-xform.tests:with-temporary-directory (directory)
    (flet ((subdirectory (name) (merge-pathnames (format nil "~a/" name) directory)))
      (let ((first (csv-without-wall-time (run-walks (subdirectory "first") :samples 4)))
            (again (csv-without-wall-time (run-walks (subdirectory "again") :samples 4)))
            (workers (csv-without-wall-time (run-walks (subdirectory "workers") :samples 4
                                                                                :workers 2))))
        (is (= 9 (length first)))
        (is (equal first again))
        (is (equal first workers))
        (is (equal '(("original" 4) ("transformed" 4))
                   (runs-per-variant (subdirectory "workers") "random-walks")))
        (is (probe-file (merge-pathnames "logs/worker-1.log" (subdirectory "workers"))))))))

(test a-killed-worker-is-replaced-and-its-sample-run-again
  (cram-xform.tests:with-temporary-directory (directory)
    (flet ((subdirectory (name) (merge-pathnames (format nil "~a/" name) directory)))
      (let* ((started 0)
             (killed nil)
             (workers-started 0)
             (lock (bt:make-lock))
             (csv (run-walks (subdirectory "killed") :samples 2 :steps *slow-steps* :workers 2
                             :on-event
                             (lambda (event &key pid &allow-other-keys)
                               (bt:with-lock-held (lock)
                                 (case event
                                   (:worker-started (incf workers-started))
                                   (:run-started
                                    (when (= (incf started) 2)
                                      (setf killed pid)
                                      ;; Mid-run: the sample has been sent and is walking.
                                      (bt:make-thread (lambda ()
                                                        (sleep 0.1)
                                                        (kill-process pid)))))))))))
        (is (integerp killed))
        (is (= 3 workers-started))
        (is (equal '(("original" 2) ("transformed" 2))
                   (runs-per-variant (subdirectory "killed") "random-walks")))
        (is (equal (csv-without-wall-time (run-walks (subdirectory "reference") :samples 2
                                                                                 :steps *slow-steps*))
                   (csv-without-wall-time csv)))))))

(defun runner-command (directory samples steps)
  "The command line of a separate SBCL that runs the random-walk experiment
into DIRECTORY on one worker, as `make eval' would."
  (list (uiop:native-namestring sb-ext:*runtime-pathname*)
        "--core" (uiop:native-namestring sb-ext:*core-pathname*)
        "--noinform" "--non-interactive" "--no-sysinit" "--no-userinit"
        "--load" (uiop:native-namestring (cram-xform.tests:project-file "tools/setup.lisp"))
        "--eval" "(cl-user::load-dependencies)"
        "--eval" "(asdf:load-system \"cram-xform/tests/evaluation\")"
        "--eval" (format nil "(cram-xform.evaluation:run-experiment ~
                                (cram-xform.evaluation.tests::random-walk-experiment ~
                                 :samples ~d :steps ~d) ~
                              :out ~s :workers 1 :report nil :progress-stream nil)"
                         samples steps (uiop:native-namestring directory))))

(defun wait-for-stored-runs (directory count process)
  "Wait until the store in DIRECTORY holds COUNT runs, while PROCESS lives."
  (let ((path (merge-pathnames "runs.sqlite" directory)))
    (loop until (or (not (uiop:process-alive-p process))
                    (and (probe-file path)
                         (>= (cram-xform.evaluation:with-run-store (store path)
                               (cram-xform.evaluation:count-runs store "random-walks"))
                             count)))
          do (sleep 0.05))))

(test a-killed-runner-resumes-with-no-run-lost-or-counted-twice
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((out (merge-pathnames "interrupted/" directory))
           (runner (uiop:launch-program (runner-command out 3 *slow-steps*)
                                        :output nil :error-output nil)))
      (wait-for-stored-runs out 2 runner)
      (is (uiop:process-alive-p runner))
      (kill-process (uiop:process-info-pid runner))
      (uiop:wait-process runner)
      (let ((stored (reduce #'+ (runs-per-variant out "random-walks") :key #'second)))
        (is (<= 2 stored 5)))
      (let ((resumed (csv-without-wall-time (run-walks out :samples 3 :steps *slow-steps*))))
        (is (equal '(("original" 3) ("transformed" 3)) (runs-per-variant out "random-walks")))
        (is (equal (csv-without-wall-time
                    (run-walks (merge-pathnames "reference/" directory) :samples 3
                                                                        :steps *slow-steps*))
                   resumed))))))

(test a-sample-that-kills-every-worker-is-stored-as-crashed
  (cram-xform.tests:with-temporary-directory (directory)
    (cram-xform.evaluation:run-experiment
     (worker-killing-experiment :runner-pid (sb-posix:getpid))
     :out directory :workers 1 :progress-stream nil :report-stream nil)
    (cram-xform.evaluation:with-run-store (store (merge-pathnames "runs.sqlite" directory))
      (destructuring-bind (first second) (cram-xform.evaluation:stored-runs store "worker-killing")
        (is (eq :succeeded (cram-xform.evaluation:run-status first)))
        (is (eq :crashed (cram-xform.evaluation:run-status second)))
        (is (search "2 worker processes died" (cram-xform.evaluation:run-failure second)))))))

(test a-worker-that-cannot-start-stops-the-runner
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((condition (handler-case
                         (cram-xform.evaluation:run-experiment
                          (failing-setup-experiment) :out directory :workers 1
                                                     :progress-stream nil :report-stream nil)
                       (cram-xform.evaluation:runner-error (condition) condition))))
      (is (typep condition 'cram-xform.evaluation:runner-error))
      (is (search "The kitchen could not be loaded." (princ-to-string condition)))
      (is (search "worker-1.log" (princ-to-string condition))))))

(test an-experiment-without-recipe-runs-only-in-this-process
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((experiment (cram-xform.evaluation:make-experiment
                       :name "no-recipe" :variants '("original") :seeds '(1)
                       :sample-function (lambda (variant seed) (random-walk-sample variant seed 10)))))
      (signals cram-xform.evaluation:runner-error
        (cram-xform.evaluation:run-experiment experiment :out directory :workers 1
                                                         :progress-stream nil :report-stream nil))
      (cram-xform.evaluation:run-experiment experiment :out directory :workers 0
                                                       :progress-stream nil :report-stream nil)
      (is (equal '(("original" 1)) (runs-per-variant directory "no-recipe"))))))

(test shards-run-apart-and-merged-give-the-whole-experiment
  (cram-xform.tests:with-temporary-directory (directory)
    (flet ((subdirectory (name) (merge-pathnames (format nil "~a/" name) directory)))
      (let ((first-shard (run-walks (subdirectory "shard-1") :samples 5 :shard "1/2"))
            (whole (csv-without-wall-time (run-walks (subdirectory "whole") :samples 5))))
        (run-walks (subdirectory "shard-2") :samples 5 :shard "2/2")
        (is (equal '("1" "3" "5" "1" "3" "5")
                   (mapcar (lambda (line) (second (cl-ppcre:split "," line)))
                           (rest (read-lines first-shard)))))
        (cram-xform.evaluation:with-run-store
            (store (merge-pathnames "runs.sqlite" (subdirectory "merged")))
          (is (= 10 (cram-xform.evaluation:merge-run-stores
                     store (list (merge-pathnames "runs.sqlite" (subdirectory "shard-1"))
                                 (merge-pathnames "runs.sqlite" (subdirectory "shard-2"))))))
          (cram-xform.evaluation:write-reports (random-walk-experiment :samples 5) store
                                               (subdirectory "merged") :stream nil))
        (is (equal whole (csv-without-wall-time
                          (merge-pathnames "samples.csv" (subdirectory "merged")))))))))

(test three-samples-produce-every-report-file
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((table (with-output-to-string (stream)
                   (let ((*step-scale* nil))
                     (cram-xform.evaluation:run-experiment
                      (random-walk-experiment :samples 3) :out directory :workers 0
                                                          :progress-stream nil
                                                          :report-stream stream)))))
      (is (search "change transformed" table))
      (dolist (file (list* "runs.sqlite" *report-files*))
        (is (probe-file (merge-pathnames file directory)) "~a is missing" file))
      (is (= 7 (length (read-lines (merge-pathnames "samples.csv" directory))))))))

(test several-experiments-share-a-store-and-a-report
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((summaries (let ((*step-scale* nil))
                       (cram-xform.evaluation:run-experiments
                        (list (random-walk-experiment :samples 2 :name "short-walks" :steps 50)
                              (random-walk-experiment :samples 3 :name "long-walks" :steps 400))
                        :out directory :workers 0 :progress-stream nil :report-stream nil))))
      (is (equal '("short-walks" "long-walks")
                 (mapcar #'cram-xform.evaluation:experiment-summary-name summaries)))
      (is (equal '(("original" 3) ("transformed" 3)) (runs-per-variant directory "long-walks")))
      (is (= 5 (length (read-lines (merge-pathnames "short-walks/samples.csv" directory)))))
      (is (probe-file (merge-pathnames "long-walks/nav_dist.png" directory)))
      (let ((report (alexandria:read-file-into-string (merge-pathnames "report.md" directory))))
        (is (search "## short-walks" report))
        (is (search "## long-walks" report))
        (is (search "(long-walks/nav_dist.png)" report)))
      (signals cram-xform.evaluation:experiment-error
        (cram-xform.evaluation:run-experiments
         (list (random-walk-experiment :samples 1) (random-walk-experiment :samples 1))
         :out directory :workers 0 :progress-stream nil :report-stream nil)))))
