;;;; Benchmarks of the thesis' experiments: runs per second of scenario 1 on 2 workers, make run's wall time, a worker's memory over 1,000 runs.
;;;;
;;;; make run's wall time is extrapolated from short runs of each of its
;;;; experiments (SAMPLES=10): per experiment, what does not grow with the
;;;; samples (starting the workers, building the transformed plans, the
;;;; reports and figures) and the time per run once the workers run, scaled
;;;; to the thesis' 200 and 50 samples, plus starting the process.  With
;;;; BENCH_FULL_RUN=1 in the environment the whole make run is also
;;;; measured, into a temporary directory.

(defpackage #:cram-xform.evaluation.scenarios.bench
  (:use #:cl #:cram-xform.bench)
  (:local-nicknames (#:evaluation #:cram-xform.evaluation)))

(in-package #:cram-xform.evaluation.scenarios.bench)

(defun now ()
  "The wall-clock time in seconds."
  (cpl:wall-time))

(defun timed-experiment (experiment directory &key (workers 2) (report t))
  "Run EXPERIMENT into DIRECTORY on WORKERS workers, quietly, and return a
property list of times (seconds since the start): :first, when the first run
was stored, :last, when the last was, and :end, when the call returned; and
:runs, how many ran."
  (let ((start (now)) (first nil) (last nil) (runs 0) (lock (bt:make-lock)))
    (evaluation:run-experiment experiment :out directory :workers workers :report report
                                    :progress-stream nil :report-stream nil
                                    :on-event (lambda (event &rest arguments)
                                                (declare (ignore arguments))
                                                (when (eq event :run-finished)
                                                  (bt:with-lock-held (lock)
                                                    (incf runs)
                                                    (setf last (- (now) start))
                                                    (unless first (setf first last))))))
    (list :first first :last last :end (- (now) start) :runs runs)))

(defun steady-seconds-per-run (timing)
  "The wall seconds per run of TIMING (see `timed-experiment') once its
workers ran: from the first stored run to the last."
  (/ (- (getf timing :last) (getf timing :first)) (1- (getf timing :runs))))

(define-benchmark scenario-1-runs-per-second (:layer :evaluation)
  (call-with-temporary-directory
   (lambda (directory)
     (let ((timing (timed-experiment (evaluation:scenario-experiment
                                      :scenario 1 :items 4 :samples 40
                                      :variants '("original" "both-hands" "tray"))
                                     directory :report nil)))
       (figure "scenario 1, 4 items, 2 workers: runs/s, running"
               (/ 1 (steady-seconds-per-run timing)) "1/s")
       (figure "scenario 1, 4 items, 2 workers: runs/s, with starting"
               (/ (getf timing :runs) (getf timing :end)) "1/s")
       (figure "starting 2 workers and building the transformed plans" (getf timing :first) "s")))))

(defun process-start-seconds ()
  "The wall seconds a fresh SBCL takes to load the evaluation system, as make run's does."
  (seconds-of
   (lambda ()
     (uiop:run-program
      (list (uiop:native-namestring sb-ext:*runtime-pathname*)
            "--core" (uiop:native-namestring sb-ext:*core-pathname*)
            "--noinform" "--non-interactive" "--no-sysinit" "--no-userinit"
            "--load" (uiop:native-namestring
                      (asdf:system-relative-pathname "cram-xform/evaluation" "tools/setup.lisp"))
            "--eval" "(cl-user::load-strictly \"cram-xform/evaluation\")")
      :output nil :error-output nil))))

(define-benchmark make-run-wall-time (:layer :evaluation)
  (let ((samples 10)
        (total (process-start-seconds)))
    (figure "starting the process of make run (loading)" total "s")
    (dolist (full (evaluation:thesis-experiments))
      (call-with-temporary-directory
       (lambda (directory)
         (let* ((short (evaluation:scenario-experiment
                        :scenario (getf (rest (evaluation:experiment-recipe full)) :scenario)
                        :items (or (getf (rest (evaluation:experiment-recipe full)) :items) 4)
                        :variants (evaluation:experiment-variants full) :samples samples))
                (timing (timed-experiment short directory))
                (per-run (steady-seconds-per-run timing))
                (fixed (- (getf timing :end) (* per-run (1- (getf timing :runs)))))
                (full-runs (* (length (evaluation:experiment-variants full))
                              (length (evaluation:experiment-seeds full))))
                (seconds (+ fixed (* per-run (1- full-runs)))))
           (incf total seconds)
           (figure (format nil "~a: ~d runs of ~,3f s, ~,1f s fixed"
                           (evaluation:experiment-name full) full-runs per-run fixed)
                   seconds "s")))))
    (figure "make run (200/50 samples), extrapolated from SAMPLES=10" total "s" "< 600 s"))
  (when (equal (uiop:getenv "BENCH_FULL_RUN") "1")
    (call-with-temporary-directory
     (lambda (directory)
       (figure "make run (200/50 samples), measured"
               (+ (process-start-seconds)
                  (seconds-of (lambda ()
                                (evaluation:run-thesis-experiments :out directory :workers 2
                                                             :progress-stream nil
                                                             :report-stream nil))))
               "s" "< 600 s")))))

(define-benchmark scenario-worker-memory (:layer :evaluation)
  ;; One worker running scenario 1's three variants in turn, as make run's do.
  (let* ((experiment (evaluation:scenario-experiment :scenario 1 :items 4 :samples 334
                                               :variants '("original" "both-hands" "tray")))
         (profile (evaluation:worker-memory-profile experiment
                                              :samples (evaluation:experiment-samples experiment)
                                              :checkpoints '(100 1000))))
    (dolist (checkpoint profile)
      (figure (format nil "worker after ~:d scenario 1 runs: resident" (getf checkpoint :runs))
              (getf checkpoint :resident-mb) "MB" "within 10% of each other")
      (figure (format nil "worker after ~:d scenario 1 runs: heap in use" (getf checkpoint :runs))
              (getf checkpoint :heap-mb) "MB"))
    (destructuring-bind (hundred thousand) profile
      (figure "resident growth from 100 to 1,000 runs"
              (* 100 (/ (- (getf thousand :resident-mb) (getf hundred :resident-mb))
                        (getf hundred :resident-mb)))
              "%" "< 10%"))))
