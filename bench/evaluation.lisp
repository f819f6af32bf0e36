;;;; Benchmarks of the evaluation machinery: statistics, the run store, the runner's overhead, worker memory.
;;;;
;;;; The runner's figures use the random-walk experiment of the evaluation
;;;; tests (a worker process must be able to load the system that defines an
;;;; experiment), whose samples take well under a millisecond: what they
;;;; measure is the runner itself.  The figures of `make run' itself are in
;;;; bench/evaluation-scenarios.lisp.

(defpackage #:cram-xform.evaluation.bench
  (:use #:cl #:cram-xform.bench))

(in-package #:cram-xform.evaluation.bench)

(defun random-walk-experiment (&rest arguments)
  "The random-walk experiment of the evaluation tests, built from ARGUMENTS."
  (let ((*compile-verbose* nil) (*compile-print* nil))
    (asdf:load-system "cram-xform/tests/evaluation"))
  (apply (uiop:find-symbol* '#:random-walk-experiment '#:cram-xform.evaluation.tests)
         arguments))

(defun normal-sample (count mean deviation)
  "COUNT values drawn from a normal distribution (Box-Muller)."
  (loop repeat count
        collect (+ mean (* deviation (sqrt (* -2 (log (- 1 (random 1d0)))))
                           (cos (* 2 pi (random 1d0)))))))

(define-benchmark statistics (:layer :evaluation)
  (let ((original (normal-sample 200 37.96d0 2.4d0))
        (transformed (normal-sample 200 26.30d0 1.5d0)))
    (figure "student-t-cdf calls per second"
            (operations-per-second (lambda () (cram-xform.evaluation:student-t-cdf -2.1d0 70.05d0)))
            "1/s")
    (figure "Welch t-tests of 200 against 200 samples per second"
            (operations-per-second
             (lambda () (cram-xform.evaluation:welch-t-test original transformed)))
            "1/s")))

(define-benchmark run-store (:layer :evaluation)
  (call-with-temporary-directory
   (lambda (directory)
     (cram-xform.evaluation:with-run-store (store (merge-pathnames "runs.sqlite" directory))
       (let ((seed 0))
         (figure "runs recorded per second (one transaction each, 7 metrics)"
                 (operations-per-second
                  (lambda ()
                    (cram-xform.evaluation:record-run
                     store (cram-xform.evaluation:make-run
                            :experiment-name "bench" :variant "original" :seed (incf seed)
                            :wall-seconds 1d0
                            :metrics '(:navigation-distance 37.9d0 :gripper-distance 84.6d0
                                       :total-distance 122.5d0 :actions 191 :error 0
                                       :duration 400.2d0 :container-work 0)))))
                 "1/s")
         (figure "runs read back per second (stored-runs)"
                 (let ((count (cram-xform.evaluation:count-runs store "bench")))
                   (* count (operations-per-second
                             (lambda () (cram-xform.evaluation:stored-runs store "bench")))))
                 "1/s"))))))

(define-benchmark runner-overhead (:layer :evaluation)
  (call-with-temporary-directory
   (lambda (directory)
     (let* ((samples 200)
            (seconds (seconds-of
                      (lambda ()
                        (cram-xform.evaluation:run-experiment
                         (random-walk-experiment :samples samples :steps 20)
                         :out directory :workers 2 :progress-stream nil :report nil)))))
       (figure "2 workers: seconds for 400 trivial samples, starting included" seconds "s")
       (figure "2 workers: trivial samples per second, starting included"
               (/ (* 2 samples) seconds) "1/s"))
     (figure "reports (CSV, JSON, Markdown, 3 box plots) of 400 runs"
             (seconds-of (lambda ()
                           (cram-xform.evaluation:with-run-store
                               (store (merge-pathnames "runs.sqlite" directory))
                             (cram-xform.evaluation:write-reports
                              (random-walk-experiment :samples 200 :steps 20) store directory
                              :stream nil))))
             "s"))))

(define-benchmark worker-memory (:layer :evaluation)
  (let ((profile (cram-xform.evaluation:worker-memory-profile
                  (random-walk-experiment :samples 1000 :steps 200)
                  :checkpoints '(100 1000))))
    (dolist (checkpoint profile)
      (figure (format nil "worker after ~:d random-walk runs: resident" (getf checkpoint :runs))
              (getf checkpoint :resident-mb) "MB")
      (figure (format nil "worker after ~:d random-walk runs: heap in use"
                      (getf checkpoint :runs))
              (getf checkpoint :heap-mb) "MB" "within 10% of each other"))))
