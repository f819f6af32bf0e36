;;;; A scenario's initial world: built once (kitchen, robot, objects), saved as a world state, and restored at the start of every run.

(in-package #:cram-xform.scenarios)

;;; Loading the kitchen and the robot into a world takes far longer than a
;;; run, so each scenario's world is built once per process and its initial
;;; state saved; a run restores that state (btr:restore-world-state puts
;;; back moved, removed and added objects and joints bit for bit) instead of
;;; reloading anything.  A world belongs to one run at a time: a thread
;;; that finds the cached world in use by another builds a world of its own
;;; for its run and destroys it afterwards.

(defparameter *settling-seconds* 0.2d0
  "The seconds of physics a new scenario world is simulated for before its
initial state is saved, so that its objects rest where they stand.")

(defstruct (scenario-world-cache (:constructor make-scenario-world-cache (scenario world state)))
  "The world built for SCENARIO, its initial STATE, and the thread running in
it (OWNER), NIL while it is free."
  scenario world state (owner nil))

(setf (documentation 'scenario-world-cache 'type)
      "A scenario's world, built once, with its saved initial state.")

(defvar *scenario-worlds* (make-hash-table :test 'eq :synchronized t)
  "The `scenario-world-cache' of each scenario run in this process, by scenario name.")

(defun build-scenario-world (scenario)
  "A new world holding the kitchen, the robot at SCENARIO's start pose and
SCENARIO's objects, settled, and its initial state, as two values."
  (let ((world (btr:make-world)))
    (btr:with-current-bullet-world world
      (cram-xform.robot:spawn-kitchen)
      (cram-xform.robot:spawn-pr2 :pose (scenario-robot-pose scenario))
      (dolist (object (scenario-objects scenario))
        (cram-xform.robot:spawn-object (scenario-object-name object) (scenario-object-type object)
                                       (scenario-object-pose object)))
      (btr:simulate world *settling-seconds*))
    (values world (btr:world-state world))))

(defun claim-scenario-world (scenario)
  "The cached world of SCENARIO claimed for this thread (built when there is
none, or when SCENARIO was registered anew since), or NIL when another thread
runs in it."
  (sb-ext:with-locked-hash-table (*scenario-worlds*)
    (let ((entry (gethash (scenario-name scenario) *scenario-worlds*)))
      (when (and entry (not (eq (scenario-world-cache-scenario entry) scenario))
                 (null (scenario-world-cache-owner entry)))
        (btr:destroy-world (scenario-world-cache-world entry))
        (remhash (scenario-name scenario) *scenario-worlds*)
        (setf entry nil))
      (cond ((null entry)
             (multiple-value-bind (world state) (build-scenario-world scenario)
               (setf (gethash (scenario-name scenario) *scenario-worlds*)
                     (let ((entry (make-scenario-world-cache scenario world state)))
                       (setf (scenario-world-cache-owner entry) sb-thread:*current-thread*)
                       entry))))
            ((null (scenario-world-cache-owner entry))
             (setf (scenario-world-cache-owner entry) sb-thread:*current-thread*)
             entry)
            (t nil)))))

(defun call-with-scenario-world (scenario function)
  "Call FUNCTION with btr:*current-bullet-world* bound to SCENARIO's world in
its initial state."
  (let ((entry (claim-scenario-world scenario)))
    (if entry
        (unwind-protect
             (progn
               (btr:restore-world-state (scenario-world-cache-state entry))
               (btr:with-current-bullet-world (scenario-world-cache-world entry)
                 (funcall function)))
          (setf (scenario-world-cache-owner entry) nil))
        (multiple-value-bind (world state) (build-scenario-world scenario)
          (declare (ignore state))
          (unwind-protect
               (btr:with-current-bullet-world world
                 (funcall function))
            (btr:destroy-world world))))))

(defmacro with-scenario-world ((scenario) &body body)
  "Run BODY with btr:*current-bullet-world* bound to the world of SCENARIO (a
scenario), restored to its initial state: the kitchen, the robot at its start
pose and the scenario's objects."
  `(call-with-scenario-world ,scenario (lambda () ,@body)))

(defun forget-scenario-worlds ()
  "Destroy the cached scenario worlds that no run uses; returns how many."
  (sb-ext:with-locked-hash-table (*scenario-worlds*)
    (let ((count 0))
      (maphash (lambda (name entry)
                 (unless (scenario-world-cache-owner entry)
                   (btr:destroy-world (scenario-world-cache-world entry))
                   (remhash name *scenario-worlds*)
                   (incf count)))
               *scenario-worlds*)
      count)))
