;;;; What the three rules share: nodes from their input schemas, execution order, and action nodes that resolve their designators anew at every run.

(in-package #:cram-xform.transformation)

(defun schema-node (top-level-name path)
  "The node at PATH, a path from an input schema, in the task tree of the
top-level plan TOP-LEVEL-NAME; an error naming the path when there is none."
  (let ((tree (recorded-task-tree top-level-name)))
    (or (cram-xform.reasoning:task-at-path tree path)
        (error "The task tree of ~s has no node at the path ~s of the input schema."
               top-level-name path))))

(defun query-arguments (rule-name bindings)
  "The arguments of the registered query of the rule RULE-NAME, a goal, with
the values BINDINGS (a solution of it) gives their variables.  The three
rules read their input schemas this way, by position, so that their queries
may be registered again with variables of any name, in any package (as
DESIGN.md writes (task-transporting-siblings ?first ?second))."
  (let ((query (transformation-rule-query rule-name)))
    (cut:substitute-vars (rest query) bindings)))

(defun in-execution-order (nodes)
  "NODES, a list of nodes of one tree none of which holds another, sorted in
the order they run."
  (sort (copy-list nodes) (lambda (node other) (eq (branch-order node other) :before))))

(defun child-of-type (node type)
  "The first child of NODE that performed an action of TYPE, or NIL."
  (find type (cpl:task-tree-node-children node) :key #'cram-xform.reasoning:task-action-type))

(defun task-action-designator (node)
  "The designator the perform goal NODE performed; an error when it is none."
  (or (cram-xform.reasoning:task-designator node)
      (error "The task tree node at ~s performed no designator." (cpl:task-tree-node-path node))))

;;; A node a rule inserts runs, as every inserted node, on the parameters it
;;; records.  Performing its designator as recorded would reuse, run after
;;; run, the locations its first run sampled; so it performs a copy whose
;;; location designators are new and unresolved, and each run resolves them
;;; in its own world with its own random state.  The node records the copy
;;; as it runs, so the tree shows what each run did.  Object designators are
;;; kept: they name the objects, which perception finds anew at every run.

(defun renewed-designator (designator)
  "A copy of the action DESIGNATOR, not resolved, whose location designator
properties are copies too."
  (desig:copy-designator
   designator
   :new-description (loop for (key value) in (desig:properties designator)
                          when (typep value 'desig:location-designator)
                            collect (list key (desig:copy-designator value)))))

(defun perform-anew (designator)
  "Perform a renewed copy of the action DESIGNATOR (see `renewed-designator'),
recorded as the designator of the running perform goal node."
  (let ((renewed (renewed-designator designator))
        (node (cpl:current-task-tree-node)))
    (when node
      (setf (cpl:task-tree-node-parameters node) (list renewed)))
    (exe:generic-perform renewed)))

(defun insert-action-node (designator parent &key before after)
  "Insert into PARENT, just BEFORE or AFTER one of its children, a perform goal
node for the action DESIGNATOR that resolves it anew at every run.  Returns
the new node."
  (cpl:insert-task-node parent exe:*perform-form*
                        (cpl:make-code :sexp '(perform-anew ?designator)
                                       :function #'perform-anew
                                       :parameters (list designator))
                        :before before :after after))
