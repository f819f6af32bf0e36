;;;; The reasoning layer's test package and suite.

(defpackage #:cram-xform.reasoning.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.reasoning.tests)

(def-suite reasoning :in cram-xform.tests:cram-xform
  :description "Tests of the reasoning layer.")

;;; The thesis' three-transport example (section 2.2.6, Figure 2.5), recorded
;;; by running it.  Its actions are recorded as exe:perform records them, a
;;; goal node (goal (perform ?designator)) whose parameter is the designator,
;;; but run the small plans below instead of being grounded to the robot's
;;; plans: these tests are about reasoning over the tree, which needs no robot.

(defun perform-recorded (designator)
  "Perform DESIGNATOR as a goal node of the running task, running the
fixture plan of its action type."
  (cpl:call-as-task exe:*perform-form* '(exe:perform ?designator)
                    #'run-fixture-action (list designator)))

(defun run-fixture-action (designator)
  "The fixture plan of DESIGNATOR's action type: a transport fetches and
delivers; fetching navigates and picks up; delivering navigates and places."
  (let ((?object (desig:desig-prop-value designator :object))
        (?location (desig:desig-prop-value designator :location))
        (?target (desig:desig-prop-value designator :target)))
    (case (desig:desig-prop-value designator :type)
      (:transporting
       (perform-recorded (desig:an action (type fetching) (object ?object) (location ?location)))
       (perform-recorded (desig:an action (type delivering) (object ?object) (target ?target))))
      (:fetching
       (perform-recorded (desig:an action (type navigating) (location ?location)))
       (perform-recorded (desig:an action (type picking-up) (object ?object))))
      (:delivering
       (perform-recorded (desig:an action (type navigating) (location ?target)))
       (perform-recorded (desig:an action (type placing) (object ?object) (target ?target)))))
    designator))

(defparameter *fixture-targets*
  '((:breakfast-cereal 1 1 1) (:milk 1.3 1 1) (:cup 3 1 1))
  "Where the fixture takes each object: cereal and milk within the 0.5 m
threshold of each other, the cup farther away.")

(cpl:def-top-level-cram-function three-transports ()
  (dolist (?object-type '(:breakfast-cereal :milk :cup))
    (let ((?target (cl-tf:make-pose-stamped
                    "map" 0.0
                    (apply #'cl-tf:make-3d-vector (rest (assoc ?object-type *fixture-targets*)))
                    (cl-tf:make-quaternion 0 0 0 1))))
      (perform-recorded (desig:an action
                                  (type transporting)
                                  (object (desig:an object (type ?object-type)))
                                  (location (desig:a location
                                                     (on "CounterTop")
                                                     (name "iai_kitchen_sink_area_counter_top")))
                                  (target (desig:a location (pose ?target))))))))

(defmacro with-three-transports ((tree) &body body)
  "Run BODY with TREE bound to the task tree of a fresh run of the
three-transport plan, in a registry of task trees of its own."
  `(cpl:with-fresh-task-trees ()
     (three-transports)
     (let ((,tree (cpl:get-top-level-task-tree 'three-transports)))
       ,@body)))

(defun solutions (query &optional bindings)
  "Every solution of QUERY under BINDINGS."
  (cut:force-ll (prolog:prolog query bindings)))

(defun values-of (variable query &optional bindings)
  "The value of VARIABLE in each solution of QUERY, in order."
  (mapcar (lambda (solution) (cut:var-value variable solution)) (solutions query bindings)))

(defun top-level-node (tree)
  "The node of TREE's top-level plan."
  (first (cpl:task-tree-node-children tree)))

(defun transport-nodes (tree)
  "The three transport nodes of the fixture TREE, in order."
  (cpl:task-tree-node-children (top-level-node tree)))

(defun node-type (node)
  "The action type of NODE's designator."
  (desig:desig-prop-value (exe:perform-node-designator node) :type))
