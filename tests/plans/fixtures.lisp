;;;; Fixtures of the plan tests: kitchen worlds built once and restored per test, a top-level plan to run actions in, and readers of the task tree.

(in-package #:cram-xform.plans.tests)

(defparameter *counter-objects*
  '((:spoon-1 :spoon 1.4d0 0.15d0) (:breakfast-cereal-1 :breakfast-cereal 1.5d0 0.4d0)
    (:milk-1 :milk 1.45d0 0.65d0) (:cup-1 :cup 1.4d0 0.9d0))
  "The objects on the sink counter of the :counter world, as (name type x y).")

(defparameter *fridge-objects*
  '((:milk-1 :milk 1.42d0 -0.92d0) (:cup-1 :cup 1.42d0 -1.15d0))
  "The objects on the fridge's middle shelf of the :fridge world, as (name type x y).")

(defparameter *robot-start*
  (cl-tf:make-pose (cl-tf:make-3d-vector 0.2d0 0.5d0 0d0) (cl-tf:make-identity-rotation))
  "Where the robot stands at the start of each test.")

(defvar *test-worlds* '()
  "The worlds of the tests, built once, as (kind world state).")

(defun sink-height ()
  "The height of the sink counter's top."
  (cram-xform.robot:surface-top-height cram-xform.robot:*sink-counter-top*))

(defun island-height ()
  "The height of the kitchen island's top."
  (cram-xform.robot:surface-top-height cram-xform.robot:*kitchen-island-surface*))

(defun build-test-world (kind)
  "A new world of KIND (:counter, :fridge or :tray) and its initial state."
  (let ((world (btr:make-world)))
    (btr:with-current-bullet-world world
      (cram-xform.robot:spawn-kitchen)
      (cram-xform.robot:spawn-pr2 :pose *robot-start*)
      (ecase kind
        (:counter
         (loop for (name type x y) in *counter-objects*
               do (cram-xform.robot:spawn-object name type
                                                 (cram-xform.robot:standing-pose type (sink-height) x y))))
        (:fridge
         (let ((shelf (cram-xform.robot:surface-top-height "iai_fridge_middle_shelf")))
           (loop for (name type x y) in *fridge-objects*
                 do (cram-xform.robot:spawn-object name type
                                                   (cram-xform.robot:standing-pose type shelf x y)))))
        (:tray
         (loop for (name type x y) in (remove :spoon-1 *counter-objects* :key #'first)
               do (cram-xform.robot:spawn-object name type
                                                 (cram-xform.robot:standing-pose type (sink-height) x
                                                                                 (+ y 0.2d0))))
         (let ((base-height (cl-tf:z (cram-xform.robot:object-type-dimensions :tray-base))))
           (cram-xform.robot:spawn-object :tray-base-1 :tray-base
                                          (cram-xform.robot:standing-pose :tray-base (sink-height)
                                                                          1.45d0 0.2d0 :yaw (/ pi 2)))
           (cram-xform.robot:spawn-object :tray-1 :tray
                                          (cram-xform.robot:standing-pose :tray (+ (sink-height) base-height)
                                                                          1.45d0 0.2d0 :yaw (/ pi 2))))))
      (btr:simulate world 0.2d0))
    (list kind world (btr:world-state world))))

(defun test-world (kind)
  "The world of KIND in its initial state (built the first time)."
  (let ((entry (or (assoc kind *test-worlds*)
                   (let ((entry (build-test-world kind)))
                     (push entry *test-worlds*)
                     entry))))
    (btr:restore-world-state (third entry))
    (second entry)))

(defmacro with-plan-world ((kind &key (seed 1)) &body body)
  "Run BODY in the test world of KIND (:counter, :fridge or :tray) in its
initial state, as the current world, with the projected robot running, a
random state made from SEED and task trees of its own."
  `(btr:with-current-bullet-world (test-world ,kind)
     (let ((*random-state* (sb-ext:seed-random-state ,seed)))
       (cpl:with-fresh-task-trees ()
         (cram-xform.robot:with-projected-robot
           ,@body)))))

(cpl:def-top-level-cram-function plan-test (function)
  "The top-level plan the tests run their actions in: call FUNCTION."
  (funcall function))

(defun run-plan (function)
  "Run FUNCTION in the top-level plan `plan-test'.  Returns its value (NIL
when it failed), the task tree and the plan failure or NIL."
  (let ((failure nil)
        (value nil))
    (handler-case (setf value (plan-test function))
      (cpl:plan-failure (condition) (setf failure condition)))
    (values value (cpl:get-top-level-task-tree 'plan-test) failure)))

(defmacro with-plan-run ((value tree failure) form &body body)
  "Run FORM in the top-level plan `plan-test' and BODY with VALUE, TREE and
FAILURE bound to what `run-plan' returns."
  `(multiple-value-bind (,value ,tree ,failure) (run-plan (lambda () ,form))
     (declare (ignorable ,value ,tree ,failure))
     ,@body))

(defun node-action-type (node)
  "The type of the designator NODE performed (an action's or a motion's), or NIL."
  (and (exe:perform-node-p node)
       (desig:desig-prop-value (exe:perform-node-designator node) :type)))

(defun action-outline (node)
  "The action and motion types below NODE as nested lists: each perform goal
node is (type . outlines of its children)."
  (loop for child in (cpl:task-tree-node-children node)
        for type = (node-action-type child)
        if type
          collect (cons type (action-outline child))
        else
          append (action-outline child)))

(defun find-nodes (tree type &key status (kind :any))
  "The perform nodes of TREE whose designator's type is TYPE, in tree order;
only those whose status is STATUS when given, and only actions or only
motions for KIND :action or :motion."
  (let ((nodes '()))
    (cpl:map-task-tree (lambda (node)
                         (when (and (eq type (node-action-type node))
                                    (or (null status) (eq status (cpl:task-tree-node-status node)))
                                    (ecase kind
                                      (:any t)
                                      (:action (typep (exe:perform-node-designator node)
                                                      'desig:action-designator))
                                      (:motion (typep (exe:perform-node-designator node)
                                                      'desig:motion-designator))))
                           (push node nodes)))
                       tree)
    (nreverse nodes)))

(defun world-object (name)
  "The object NAME of the current world."
  (btr:find-object name btr:*current-bullet-world*))

(defun the-robot ()
  "The robot of the current world."
  (world-object :pr2))

(defun island-pose (type x y &optional (yaw pi))
  "The pose-stamped of an object of TYPE standing at X Y on the island, turned by YAW."
  (let ((pose (cram-xform.robot:standing-pose type (island-height) x y :yaw yaw)))
    (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:origin pose) (cl-tf:orientation pose))))

(defun planar-distance-to (object pose)
  "The planar distance between the world OBJECT (a name) and POSE."
  (let ((a (cl-tf:origin (btr:pose (world-object object))))
        (b (cl-tf:origin pose)))
    (sqrt (+ (expt (- (cl-tf:x a) (cl-tf:x b)) 2) (expt (- (cl-tf:y a) (cl-tf:y b)) 2)))))

(defun counter-location ()
  "A new location designator of the sink counter."
  (desig:a location (on "CounterTop") (name "iai_kitchen_sink_area_counter_top")))

(defun fetch-object (?type)
  "Perform fetching of an object of ?TYPE from the sink counter; returns its designator."
  (let ((?object (desig:an object (type ?type)))
        (?counter (counter-location)))
    (exe:perform (desig:an action (type fetching) (object ?object) (location ?counter)))))
