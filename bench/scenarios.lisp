;;;; Benchmarks of the thesis' scenarios: the wall time of one projected run, how it divides among IK, collisions, perception and physics, and a worker's heap over many runs.

(defpackage #:cram-xform.scenarios.bench
  (:use #:cl #:cram-xform.bench))

(in-package #:cram-xform.scenarios.bench)

;;; Each run starts from its scenario's saved world (built before the
;;; measurements) with its own seed, as the evaluation's workers run them.
;;; Wall times depend on what else the machine runs; processor times less.

(defparameter *timed-runs* 40
  "How many runs (seeds 1, 2, ...) each scenario's times are taken over.")

(defun quantile (sorted fraction)
  "The FRACTION quantile of the sorted list SORTED (nearest rank)."
  (nth (min (1- (length sorted)) (max 0 (1- (ceiling (* fraction (length sorted)))))) sorted))

(defun run-times (scenario runs)
  "The wall and processor seconds of RUNS runs of SCENARIO, as two lists, and
how many of them succeeded."
  (let ((walls '()) (processors '()) (succeeded 0))
    (dotimes (seed runs)
      (let ((processor-start (get-internal-run-time))
            (run (cram-xform.scenarios:run-scenario scenario :seed (1+ seed))))
        (push (cram-xform.scenarios:scenario-run-wall-seconds run) walls)
        (push (/ (- (get-internal-run-time) processor-start) internal-time-units-per-second 1d0)
              processors)
        (when (cram-xform.scenarios:scenario-run-succeeded-p run)
          (incf succeeded))))
    (values (sort walls #'<) (sort processors #'<) succeeded)))

(defun report-times (label scenario)
  "Print the run time figures of SCENARIO under LABEL."
  ;; The first run builds the world; it is not measured.
  (cram-xform.scenarios:run-scenario scenario :seed 1000)
  (multiple-value-bind (walls processors succeeded) (run-times scenario *timed-runs*)
    (figure (format nil "~a: runs (seeds 1..~d), succeeded" label *timed-runs*) succeeded)
    (figure (format nil "~a: wall time of a run, median" label) (quantile walls 0.5) "s" "under 0.5 s")
    (figure (format nil "~a: wall time, 10% .. 90%" label)
            (format nil "~,3f .. ~,3f" (quantile walls 0.1) (quantile walls 0.9)) "s")
    (figure (format nil "~a: wall time, min .. max" label)
            (format nil "~,3f .. ~,3f" (first walls) (first (last walls))) "s")
    (figure (format nil "~a: processor time of a run, median" label) (quantile processors 0.5) "s")))

(defun report-accounts (label scenario)
  "Print how the wall time of runs of SCENARIO divides among the categories of
accounted time, per run, under LABEL."
  (let ((accounts (pp-plans:make-time-accounts))
        (total 0d0))
    (pp-plans:with-time-accounting (accounts)
      (dotimes (seed *timed-runs*)
        (incf total (cram-xform.scenarios:scenario-run-wall-seconds
                     (cram-xform.scenarios:run-scenario scenario :seed (1+ seed))))))
    (let ((accounted 0d0))
      (dolist (category '(:ik :collisions :perception :physics))
        (let ((seconds (pp-plans:time-account-seconds accounts category)))
          (incf accounted seconds)
          (figure (format nil "~a: ~(~a~) per run (~d calls)" label category
                          (round (pp-plans:time-account-calls accounts category) *timed-runs*))
                  (/ seconds *timed-runs*)
                  (format nil "s  ~5,1f %" (* 100 (/ seconds total))))))
      (figure (format nil "~a: the rest (plans, designators, Prolog, tree)" label)
              (/ (- total accounted) *timed-runs*)
              (format nil "s  ~5,1f %" (* 100 (/ (- total accounted) total)))))))

(define-benchmark scenario-run-times (:layer :scenarios)
  (report-times "scenario 1, 4 items" (cram-xform.scenarios:find-scenario 1 :items 4))
  (report-times "scenario 2" (cram-xform.scenarios:find-scenario 2))
  (report-times "scenario 3" (cram-xform.scenarios:find-scenario 3)))

(define-benchmark scenario-time-division (:layer :scenarios)
  (report-accounts "scenario 1, 4 items" (cram-xform.scenarios:find-scenario 1 :items 4))
  (report-accounts "scenario 2" (cram-xform.scenarios:find-scenario 2)))

(defun heap-after-full-gc ()
  "The heap in use after a full garbage collection, in MB."
  (sb-ext:gc :full t)
  (heap-used-mb))

(define-benchmark scenario-run-memory (:layer :scenarios)
  ;; What a worker does: run after run, keeping nothing of the runs.
  (let ((scenario (cram-xform.scenarios:find-scenario 1 :items 4))
        (seed 0))
    (flet ((run-until (count)
             (loop while (< seed count)
                   do (cram-xform.scenarios:run-scenario scenario :seed (incf seed)))
             (heap-after-full-gc)))
      (let* ((after-100 (run-until 100))
             (after-500 (run-until 500)))
        (figure "scenario 1: heap after 100 runs" after-100 "MB")
        (figure "scenario 1: heap after 500 runs" after-500 "MB")
        (figure "scenario 1: growth from run 100 to run 500" (* 100 (/ (- after-500 after-100) after-100))
                "%" "within 10 %")
        (figure "scenario 1: resident memory after 500 runs" (resident-memory-mb) "MB")))))
