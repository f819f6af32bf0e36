;;;; Benchmarks of the transformation layer: the rules' queries and applications on scenario trees and on synthetic plans of 10 to 1000 transports.

(defpackage #:cram-xform.transformation.bench
  (:use #:cl #:cram-xform.bench))

(in-package #:cram-xform.transformation.bench)

;;; Synthetic plans: a top-level plan of COUNT transports, each fetching and
;;; delivering as two leaf actions, two from one place, the next two from
;;; another, and so on, to targets in a row 0.3 m apart, so that both-hands
;;; pairs them two by two and each has a few neighbours for the tray-rule.  Nothing runs a robot: the actions
;;; are recorded as exe:perform records them and do nothing else.  A run of
;;; a scenario shows what the rules cost beside what the robot does.

(defun perform-synthetic (designator function)
  "Record DESIGNATOR as a perform goal node of the running task and run
FUNCTION, of the designator, as its code."
  (cpl:call-as-task exe:*perform-form* '(exe:perform ?designator) function (list designator)))

(defun synthetic-transport (designator)
  "The code of a synthetic transport: a fetching and a delivering leaf action."
  (let ((?object (desig:desig-prop-value designator :object))
        (?location (desig:desig-prop-value designator :location))
        (?target (desig:desig-prop-value designator :target)))
    (perform-synthetic (desig:an action (type fetching) (object ?object) (location ?location)) #'identity)
    (perform-synthetic (desig:an action (type delivering) (object ?object) (target ?target)) #'identity)))

(defparameter *places*
  (list (desig:a location (on "CounterTop") (name "iai_kitchen_sink_area_counter_top"))
        (desig:a location (on "CounterTop") (name "kitchen_island_surface")))
  "The places the synthetic transports take their objects from, two transports each in turn.")

(cpl:def-top-level-cram-function synthetic-transports (count)
  (dotimes (index count)
    (let ((?object (desig:an object (type cup) (name index)))
          (?location (nth (mod (floor index 2) 2) *places*))
          (?target (let ((?pose (cl-tf:make-pose-stamped "map" 0d0
                                                         (cl-tf:make-3d-vector 0d0 (* 0.3d0 index) 0.9d0)
                                                         (cl-tf:make-identity-rotation))))
                     (desig:a location (pose ?pose)))))
      (perform-synthetic (desig:an action (type transporting) (object ?object) (location ?location)
                                   (target ?target))
                         #'synthetic-transport))))

(defun milliseconds-per-call (thunk)
  "The milliseconds one call of THUNK takes, averaged over calls for a
quarter of a second."
  (/ 1000d0 (operations-per-second thunk :minimum-seconds 0.25d0)))

(defmacro with-synthetic-plan ((count) &body body)
  "Record the synthetic plan of COUNT transports in trees of its own, then run BODY."
  `(cpl:with-fresh-task-trees ()
     (synthetic-transports ,count)
     ,@body))

(define-benchmark rule-queries-on-synthetic-plans (:layer :transformation)
  (dolist (count '(10 100 1000))
    (with-synthetic-plan (count)
      (figure (format nil "~d transports (~:d nodes): both-hands first solution" count
                      (cpl:task-tree-size (cpl:get-top-level-task-tree 'synthetic-transports)))
              (milliseconds-per-call (lambda () (plt:rule-input-schema 'plt:both-hands-rule
                                                                       'synthetic-transports)))
              "ms")
      (figure (format nil "~d transports: tray-rule first solution" count)
              (milliseconds-per-call (lambda () (plt:rule-input-schema 'plt:tray-rule 'synthetic-transports)))
              "ms")
      (figure (format nil "~d transports: tray-rule, all solutions" count)
              (milliseconds-per-call (lambda () (cut:force-ll (plt:rule-input-schema 'plt:tray-rule
                                                                                     'synthetic-transports))))
              "ms"))))

(define-benchmark rule-applications-on-synthetic-plans (:layer :transformation)
  (dolist (count '(10 100 400))
    (with-synthetic-plan (count)
      (let* ((applications nil)
             (seconds (seconds-of (lambda ()
                                    (plt:with-rule-registry (:only '(plt:both-hands-rule))
                                      (setf applications (plt:apply-rules-until-none-applies
                                                          'synthetic-transports :limit count)))))))
        (figure (format nil "~d transports: both-hands until none applies (~d)" count (length applications))
                (* 1000 seconds) "ms")
        (figure (format nil "~d transports: per application" count)
                (* 1000 (/ seconds (max 1 (length applications)))) "ms")))
    (with-synthetic-plan (count)
      (figure (format nil "~d transports: one tray-rule application" count)
              (* 1000 (seconds-of (lambda ()
                                    (plt:with-rule-registry (:only '(plt:tray-rule))
                                      (plt:apply-rules 'synthetic-transports)))))
              "ms"))))

(define-benchmark rules-on-the-scenarios (:layer :transformation)
  (dolist (number '(1 2 3))
    (let* ((scenario (cram-xform.scenarios:thesis-scenario number))
           (run-seconds nil)
           (run (let (run)
                  (setf run-seconds (seconds-of (lambda ()
                                                  (setf run (cram-xform.scenarios:run-scenario scenario)))))
                  run))
           (plan (cram-xform.scenarios:scenario-plan scenario)))
      (figure (format nil "scenario ~d: one projected run" number) (* 1000 run-seconds) "ms")
      (cpl:with-fresh-task-trees ()
        (cpl:register-top-level-task-tree plan (cram-xform.scenarios:scenario-run-task-tree run))
        (dolist (rule '(plt:both-hands-rule plt:tray-rule plt:environment-rule))
          (figure (format nil "scenario ~d: ~(~a~) query, all solutions" number rule)
                  (milliseconds-per-call (lambda () (cut:force-ll (plt:rule-input-schema rule plan))))
                  "ms"))
        (let* ((applications nil)
               (seconds (seconds-of (lambda ()
                                      (plt:with-rule-registry ()
                                        (setf applications (plt:apply-rules-until-none-applies plan)))))))
          (figure (format nil "scenario ~d: every rule until none applies (~{~(~a~)~^, ~})" number
                          (mapcar #'plt:rule-application-rule applications))
                  (* 1000 seconds) "ms"))))))
