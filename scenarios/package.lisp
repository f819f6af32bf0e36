;;;; The scenarios' package: the thesis' scenarios 1 to 3 and their experiments.

(defpackage #:cram-xform.scenarios
  (:use #:cl)
  (:export
   ;; scenario.lisp
   #:scenario #:scenario-p #:make-scenario #:scenario-name #:scenario-description
   #:scenario-plan #:scenario-arguments #:scenario-objects #:scenario-robot-pose #:scenario-goals
   #:scenario-object #:scenario-object-p #:make-scenario-object #:scenario-object-name
   #:scenario-object-type #:scenario-object-pose
   #:goal #:goal-p #:make-goal #:goal-object #:goal-target #:goal-tolerance
   #:register-scenario #:find-scenario #:scenario-names
   ;; scenario-world.lisp
   #:*scenario-worlds* #:scenario-world-cache #:with-scenario-world #:forget-scenario-worlds
   ;; goal-check.lisp
   #:*goal-position-tolerance* #:*goal-height-tolerance* #:*goal-stability-seconds*
   #:goal-check #:goal-check-p #:goal-check-passed-p #:goal-check-results
   #:object-goal-result #:object-goal-result-p #:object-goal-result-object
   #:object-goal-result-target #:object-goal-result-pose #:object-goal-result-distance
   #:object-goal-result-height-error #:object-goal-result-stable-p #:object-goal-result-held-p
   #:object-goal-result-reached-p #:check-goals #:goal-check-failed-objects
   ;; pictures.lisp
   #:*picture-camera-pose* #:*picture-width* #:*picture-height* #:save-kitchen-picture
   ;; scenario-run.lisp
   #:scenario-run #:scenario-run-p #:scenario-run-scenario #:scenario-run-seed
   #:scenario-run-task-tree #:scenario-run-goal-check #:scenario-run-failure
   #:scenario-run-duration #:scenario-run-wall-seconds #:scenario-run-pictures
   #:scenario-run-succeeded-p #:scenario-run-failed-actions #:scenario-run-navigation-distance
   #:run-scenario
   ;; thesis-scenarios.lisp
   #:*sink-counter-location* #:*island-targets* #:scenario-1 #:scenario-2 #:scenario-3
   #:scenario-1-objects #:thesis-scenario))
