;;;; Fixtures of the transformation tests: plans of action designators the tests perform themselves, and recorded scenario runs.

(in-package #:cram-xform.transformation.tests)

;;; Robot-free plans.  A fixture action is an action designator whose
;;; exe:generic-perform is the test's own: transporting performs fetching and
;;; delivering, which only write down what they did, and noting writes its
;;; note.  The task tree records them as exe:perform records every action, so
;;; the reasoning predicates and the rules see what they see in a scenario.

(defclass fixture-action (desig:action-designator) ()
  (:documentation "An action designator performed by the tests' own exe:generic-perform."))

(defun fixture-action (&rest properties)
  "A fixture action with PROPERTIES, a plist of keys and values."
  (desig:make-designator (find-class 'fixture-action)
                         (loop for (key value) on properties by #'cddr
                               collect (list key value))))

(defvar *performed* '()
  "What the fixture actions did, newest first: (:fetch type), (:deliver type), (:note note).")

(defun object-type (designator)
  "The type of the object of the action DESIGNATOR."
  (desig:desig-prop-value (desig:desig-prop-value designator :object) :type))

(defmethod exe:generic-perform ((designator fixture-action))
  (ecase (desig:desig-prop-value designator :type)
    (:transporting
     (exe:perform (fixture-action :type :fetching
                                  :object (desig:desig-prop-value designator :object)
                                  :location (desig:desig-prop-value designator :location)))
     (exe:perform (fixture-action :type :delivering
                                  :object (desig:desig-prop-value designator :object)
                                  :target (desig:desig-prop-value designator :target))))
    (:fetching (push (list :fetch (object-type designator)) *performed*))
    (:delivering (push (list :deliver (object-type designator)) *performed*))
    (:noting (push (list :note (desig:desig-prop-value designator :note)) *performed*)))
  designator)

(defun place-location (place)
  "The location designator of the fixture's PLACE, :sink or :stove."
  (ecase place
    (:sink (desig:a location (on "CounterTop") (name "iai_kitchen_sink_area_counter_top")))
    (:stove (desig:a location (on "CounterTop") (name "iai_kitchen_kitchen_island_stove")))))

(defun target-location (x y)
  "A location designator of the pose X Y 0.9 in the map."
  (let ((?pose (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:make-3d-vector x y 0.9d0)
                                        (cl-tf:make-identity-rotation))))
    (desig:a location (pose ?pose))))

(cpl:def-top-level-cram-function fixture-transports (transports)
  "Transport each of TRANSPORTS, (object-type place x y), from PLACE to the pose X Y."
  (dolist (transport transports)
    (destructuring-bind (?type place x y) transport
      (exe:perform (fixture-action :type :transporting
                                   :object (desig:an object (type ?type))
                                   :location (place-location place)
                                   :target (target-location x y))))))

(cpl:def-top-level-cram-function fixture-notes (notes)
  "Note each of NOTES."
  (dolist (note notes)
    (exe:perform (fixture-action :type :noting :note note))))

(defun performed (function &rest arguments)
  "What the fixture actions did while FUNCTION ran on ARGUMENTS, in order."
  (let ((*performed* '()))
    (apply function arguments)
    (reverse *performed*)))

(defmacro with-fixture-plan ((plan &rest arguments) &body body)
  "Run the fixture top-level PLAN on ARGUMENTS once, in a registry of task
trees and rules of its own, then BODY."
  `(cpl:with-fresh-task-trees ()
     (plt:with-rule-registry ()
       (performed ',plan ,@arguments)
       ,@body)))

(defparameter *four-transports*
  '((:spoon :sink -0.9d0 1.3d0) (:breakfast-cereal :sink -0.9d0 1.55d0)
    (:milk :sink -0.9d0 1.8d0) (:cup :sink -0.9d0 2.05d0))
  "Four transports from the sink to targets in a row 0.25 m apart, as scenario 1's.")

;;; Trees.

(defun tree-of (plan)
  "The task tree of the top-level plan PLAN."
  (cpl:get-top-level-task-tree plan))

(defun plan-node (plan)
  "The node of the top-level plan PLAN."
  (first (cpl:task-tree-node-children (tree-of plan))))

(defun action-nodes (node &optional types)
  "The perform nodes of NODE's subtree whose action types are among TYPES
(all when NIL), in the order they run (the tree's order)."
  (remove-if-not (lambda (each)
                   (let ((type (cram-xform.reasoning:task-action-type each)))
                     (and type (or (null types) (member type types)))))
                 (cpl:flatten-task-tree node)))

(defun action-sequence (node &optional (types '(:fetching :delivering)))
  "The actions of TYPES in NODE's subtree, in order, as (type object-type)."
  (mapcar (lambda (each)
            (let ((designator (cram-xform.reasoning:task-designator each)))
              (list (desig:desig-prop-value designator :type) (object-type designator))))
          (action-nodes node types)))

(defun step-sequence (node types)
  "The actions of TYPES two levels below NODE (the steps of the actions NODE
performed), in order, as (type object-type)."
  (loop for child in (cpl:task-tree-node-children node)
        append (loop for step in (cpl:task-tree-node-children child)
                     for designator = (cram-xform.reasoning:task-designator step)
                     when (and designator (member (desig:desig-prop-value designator :type) types))
                       collect (list (desig:desig-prop-value designator :type) (object-type designator)))))

(defun path-node (plan path)
  "The node at PATH of the tree of PLAN (a top-level plan's name or a task tree)."
  (cram-xform.reasoning:task-at-path (cram-xform.reasoning:find-task-tree plan) path))

(defun schema-nodes (plan value)
  "VALUE, a path or a list (of lists) of paths from an input schema, with each
path replaced by the node of PLAN's tree it names."
  (cond ((null value) nil)
        ((and (consp (first value)) (consp (first (first value))))
         (mapcar (lambda (each) (schema-nodes plan each)) value))
        (t (path-node plan value))))

(defun query-solutions (plan query)
  "Every solution of QUERY, asked about the top-level plan PLAN."
  (plt:with-top-level-plan (plan)
    (cut:force-ll (prolog:prolog query))))

;;; Scenario runs.  Recorded runs that tests only ask about are made once and
;;; shared; a test that transforms a plan records its own.

(defvar *recorded-runs* '()
  "The shared recorded runs, as ((scenario . items) . run).")

(defun scenario-of (number items)
  "The thesis' scenario NUMBER (with ITEMS items for scenario 1)."
  (cram-xform.scenarios:thesis-scenario number :items items))

(defun record-run (number &key (items 4) (seed 1))
  "A new run of the thesis' scenario NUMBER with SEED."
  (cram-xform.scenarios:run-scenario (scenario-of number items) :seed seed))

(defun recorded-run (number &key (items 4))
  "The shared recorded run of the thesis' scenario NUMBER; it must not be transformed."
  (let ((key (cons number items)))
    (or (cdr (assoc key *recorded-runs* :test #'equal))
        (let ((run (record-run number :items items)))
          (push (cons key run) *recorded-runs*)
          run))))

(defmacro with-recorded-plan ((plan run) &body body)
  "Run BODY with the task tree of the scenario RUN registered as the tree of
its top-level plan, whose name PLAN is bound to, in a registry of task trees
and rules of its own."
  (alexandria:once-only (run)
    `(let ((,plan (cram-xform.scenarios:scenario-plan (cram-xform.scenarios:scenario-run-scenario ,run))))
       (cpl:with-fresh-task-trees ()
         (cpl:register-top-level-task-tree ,plan (cram-xform.scenarios:scenario-run-task-tree ,run))
         (plt:with-rule-registry ()
           ,@body)))))

(defun run-transformed (run &key (seed 2))
  "Run the scenario of RUN again with SEED, in RUN's task tree, which rules changed."
  (cram-xform.scenarios:run-scenario (cram-xform.scenarios:scenario-run-scenario run)
                                     :seed seed
                                     :task-tree (cram-xform.scenarios:scenario-run-task-tree run)))

(defun run-passed-p (run)
  "True when RUN's plan ended without failure and its goal check passed."
  (cram-xform.scenarios:scenario-run-succeeded-p run))

(defun run-top-node (run)
  "The node of RUN's top-level plan."
  (first (cpl:task-tree-node-children (cram-xform.scenarios:scenario-run-task-tree run))))
