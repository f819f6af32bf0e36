;;;; Scenarios (thesis section 3.1.1): a top-level plan with its arguments, the initial world it runs in, and the goal it must reach.

(in-package #:cram-xform.scenarios)

;;; A scenario is data: the top-level plan (a symbol naming a function made
;;; with cpl:def-top-level-cram-function) and the arguments it is called
;;; with, the objects of its initial world beside the kitchen and the robot
;;; (each a name, a type and a pose), where the robot starts, and the goal:
;;; for each object that must end up somewhere, the pose it must stand at,
;;; within a tolerance.

(defstruct (scenario-object (:constructor make-scenario-object (name type pose)))
  "An object of a scenario's initial world: its NAME in the world, its TYPE
(one of cram-xform.robot:*object-types*) and its POSE in the map."
  (name nil :type symbol)
  (type nil :type keyword)
  (pose nil :type cl-tf:pose))

(defstruct (goal (:constructor make-goal (object target &key tolerance)))
  "Where the scenario object named OBJECT must end up: standing at the cl-tf
pose TARGET (its position; any turn about the vertical), within TOLERANCE
metres in the plane (NIL: `*goal-position-tolerance*')."
  (object nil :type symbol)
  (target nil :type cl-tf:pose)
  (tolerance nil :type (or null real)))

(defstruct (scenario (:constructor %make-scenario))
  "A scenario: its NAME (a keyword), DESCRIPTION, the top-level PLAN (a
symbol) and the ARGUMENTS it is called with, the OBJECTS of its initial
world, the ROBOT-POSE the robot starts at, and its GOALS."
  (name nil :type keyword)
  (description "" :type string)
  (plan nil :type symbol)
  (arguments '() :type list)
  (objects '() :type list)
  (robot-pose nil :type cl-tf:pose)
  (goals '() :type list))

(setf (documentation 'scenario-object-p 'function) "True for a `scenario-object'."
      (documentation 'scenario-object-name 'function) "The world name of the scenario object."
      (documentation 'scenario-object-type 'function) "The object type of the scenario object."
      (documentation 'scenario-object-pose 'function) "The initial pose of the scenario object."
      (documentation 'goal-p 'function) "True for a `goal'."
      (documentation 'goal-object 'function) "The name of the object the goal is about."
      (documentation 'goal-target 'function) "The pose the goal's object must stand at."
      (documentation 'goal-tolerance 'function)
      "The planar tolerance (m) of the goal, or NIL for `*goal-position-tolerance*'."
      (documentation 'scenario-p 'function) "True for a `scenario'."
      (documentation 'scenario-name 'function) "The scenario's name, a keyword."
      (documentation 'scenario-description 'function) "What the scenario is, in words."
      (documentation 'scenario-plan 'function) "The symbol naming the scenario's top-level plan."
      (documentation 'scenario-arguments 'function) "The arguments the scenario's plan is called with."
      (documentation 'scenario-objects 'function) "The `scenario-object's of the initial world."
      (documentation 'scenario-robot-pose 'function) "The robot's base pose at the start."
      (documentation 'scenario-goals 'function) "The scenario's `goal's.")

(defun make-scenario (&key name (description "") plan arguments objects robot-pose goals)
  "A scenario named NAME (a keyword) running the top-level PLAN (a symbol)
on ARGUMENTS in a world of the kitchen, the robot at ROBOT-POSE and OBJECTS
(`scenario-object's), with GOALS (`goal's, each about one of OBJECTS).
Signals an error naming what is wrong."
  (check-type name keyword)
  (check-type plan symbol)
  (unless (typep robot-pose 'cl-tf:pose)
    (error "The scenario ~s needs a :robot-pose (a cl-tf pose), not ~s." name robot-pose))
  (dolist (object objects)
    (unless (scenario-object-p object)
      (error "The scenario ~s: ~s is not a scenario-object." name object)))
  (dolist (goal goals)
    (unless (and (goal-p goal) (find (goal-object goal) objects :key #'scenario-object-name))
      (error "The scenario ~s: the goal ~s is not about one of its objects (~{~s~^, ~})."
             name goal (mapcar #'scenario-object-name objects))))
  (%make-scenario :name name :description description :plan plan :arguments arguments
                  :objects objects :robot-pose robot-pose :goals goals))

(defvar *scenarios* (make-hash-table :test 'eq :synchronized t)
  "The registered scenarios, by name.")

(defun register-scenario (scenario)
  "Register SCENARIO under its name, replacing one of that name; returns it."
  (setf (gethash (scenario-name scenario) *scenarios*) scenario))

(defun scenario-names ()
  "The names of the registered scenarios, sorted."
  (sort (loop for name being the hash-keys of *scenarios* collect name) #'string<))

(defgeneric find-scenario (designator &key &allow-other-keys)
  (:documentation "The scenario DESIGNATOR names: a scenario itself, or the
name of a registered one; the thesis' scenarios also by number, as
(find-scenario 1 :items 4).  An error names the known ones otherwise.")
  (:method ((scenario scenario) &key)
    scenario)
  (:method ((name symbol) &key)
    (or (gethash name *scenarios*)
        (error "There is no scenario named ~s; the scenarios are ~{~s~^, ~}."
               name (scenario-names)))))
