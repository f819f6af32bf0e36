;;;; Fixtures of the scenario tests: readers of a run's task tree.

(in-package #:cram-xform.scenarios.tests)

(defun node-action-type (node)
  "The type of the action designator NODE performed, or NIL for other nodes."
  (and (exe:perform-node-p node)
       (typep (exe:perform-node-designator node) 'desig:action-designator)
       (desig:desig-prop-value (exe:perform-node-designator node) :type)))

(defun action-outline (node &optional (depth 2))
  "The action types below NODE to DEPTH levels of actions, as nested lists
(type . outlines of the actions below it), motions and other nodes left out."
  (when (plusp depth)
    (loop for child in (cpl:task-tree-node-children node)
          for type = (node-action-type child)
          if type
            collect (cons type (action-outline child (1- depth)))
          else
            append (action-outline child depth))))

(defun top-level-node (run)
  "The node of RUN's top-level plan: the only child of its tree's root."
  (first (cpl:task-tree-node-children (cram-xform.scenarios:scenario-run-task-tree run))))

(defun top-level-outline (run &optional (depth 2))
  "The action outline below RUN's top-level plan."
  (action-outline (top-level-node run) depth))
