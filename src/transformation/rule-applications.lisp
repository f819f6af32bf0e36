;;;; What the rules did: a record of each rule application (rule, plan, input schema, changed nodes), per task tree, in Lisp and as the predicate rule-applied.

(in-package #:cram-xform.transformation)

;;; While a rule's transformation runs, an observer of the plan's task tree
;;; collects the nodes it changes: those it gives code replacements, inserts,
;;; removes or moves, and the parents that gain or lose children by its
;;; edits.  Those nodes are the rule's marks on the tree: a later query can
;;; tell that a task was transformed even when the transformation left it no
;;; code replacement (a transport whose delivery was moved elsewhere).  The
;;; records belong to the task tree, so that a new tree of the same plan
;;; starts without any.

(defstruct (rule-application (:constructor make-rule-application
                                 (rule top-level-name input-schema changed-nodes))
                             (:copier nil))
  "One application of a transformation rule: the RULE's name, the
TOP-LEVEL-NAME of the plan, the INPUT-SCHEMA the transformation used (the
solutions of the rule's query it asked for, a list of binding sets) and the
CHANGED-NODES of the plan's task tree, in the order they were changed."
  (rule nil :type symbol :read-only t)
  (top-level-name nil :read-only t)
  (input-schema '() :read-only t)
  (changed-nodes '() :read-only t))

(setf (documentation 'rule-application-p 'function) "True when OBJECT is a `rule-application'."
      (documentation 'rule-application-rule 'function)
      "The name of the rule the rule application APPLICATION applied."
      (documentation 'rule-application-top-level-name 'function)
      "The name of the top-level plan the rule application APPLICATION transformed."
      (documentation 'rule-application-input-schema 'function)
      "The input schema of the rule application APPLICATION: the solutions
(binding sets) of the rule's query that its transformation asked for."
      (documentation 'rule-application-changed-nodes 'function)
      "The task tree nodes the rule application APPLICATION changed: nodes it
replaced the code of, inserted, removed or moved, and the parents that gained
or lost children by its edits.")

(defstruct (tree-transformations (:constructor make-tree-transformations ()) (:copier nil))
  "What the rules did to one task tree: its APPLICATIONS, newest first, and
the set of nodes they CHANGED."
  (applications '())
  (changed (make-hash-table :test 'eq)))

(defvar *tree-transformations* (make-hash-table :test 'eq :weakness :key :synchronized t)
  "The tree-transformations of each task tree rules were applied to.")

(defun tree-transformations (tree &key (create nil))
  "The tree-transformations of TREE; made when CREATE and there are none."
  (or (gethash tree *tree-transformations*)
      (and create
           (sb-ext:with-locked-hash-table (*tree-transformations*)
             (or (gethash tree *tree-transformations*)
                 (setf (gethash tree *tree-transformations*) (make-tree-transformations)))))))

(defun rule-applications (top-level-name)
  "The rule applications to the current task tree of the top-level plan
TOP-LEVEL-NAME, oldest first."
  (let* ((tree (cram-xform.reasoning:find-task-tree top-level-name))
         (transformations (and tree (tree-transformations tree))))
    (and transformations (reverse (tree-transformations-applications transformations)))))

(defun transformed-task-p (node)
  "True when an applied rule changed the task tree node NODE: gave it a code
replacement, placed, moved or removed it, or gave it or took from it a child."
  (let* ((tree (cpl:task-tree-node-root node))
         (transformations (and tree (tree-transformations tree))))
    (and transformations
         (nth-value 1 (gethash node (tree-transformations-changed transformations))))))

(defun forced-solutions (lazy-list)
  "The elements of LAZY-LIST computed so far, as a fresh list."
  (loop for cell = lazy-list then (cdr cell)
        while (consp cell)
        collect (car cell)
        until (cut:lazy-tail-p (cdr cell))))

(defun call-recording-changes (tree rule-name top-level-name function)
  "Call FUNCTION, the transformation of RULE-NAME applied to TREE, the task
tree of TOP-LEVEL-NAME; return the nodes it changed, in order.  Running the
plan or one of its nodes meanwhile signals `rule-ran-plan'."
  (let ((changed '()))
    (flet ((note (node)
             (when node
               (pushnew node changed))))
      (cpl:with-task-tree-observer
          ((lambda (event node)
             (case event
               ((:code-replaced :replacement-removed :node-added :parameters-changed) (note node))
               ((:node-inserted :node-removed :node-moving)
                (note node)
                (note (cpl:task-tree-node-parent node)))
               (:node-moved (note (cpl:task-tree-node-parent node)))
               (:run-started (error 'rule-ran-plan :rule rule-name :top-level-name top-level-name))
               (:status-changed
                ;; Running a node on its own (cpl:execute-task-tree-node)
                ;; starts no run of the tree, but its nodes start running.
                (when (eq (cpl:task-tree-node-status node) :running)
                  (error 'rule-ran-plan :rule rule-name :top-level-name top-level-name)))))
           tree)
        (funcall function)))
    (nreverse changed)))

(defun record-rule-application (tree rule-name top-level-name input-schema changed)
  "Record that RULE-NAME, applied to TREE (of TOP-LEVEL-NAME) with the lazy
INPUT-SCHEMA, changed the nodes CHANGED.  Returns the record."
  (let ((application (make-rule-application rule-name top-level-name
                                             (forced-solutions input-schema) changed))
        (transformations (tree-transformations tree :create t)))
    (sb-ext:with-locked-hash-table (*tree-transformations*)
      (push application (tree-transformations-applications transformations))
      (dolist (node changed)
        (setf (gethash node (tree-transformations-changed transformations)) t)))
    application))

(prolog:def-prolog-primitive rule-applied (top-level rule task)
  "The rule RULE, applied to the current task tree of the top-level plan
TOP-LEVEL (which must be bound), changed the node TASK; one solution per
application and changed node, oldest first."
  (and (cram-xform.reasoning:find-task-tree top-level)
       (prolog:list-solutions
        (loop for application in (rule-applications top-level)
              append (loop for node in (rule-application-changed-nodes application)
                           collect (cons (rule-application-rule application) node)))
        (lambda (entry)
          (and (prolog:unify-terms rule (car entry))
               (prolog:unify-terms task (cdr entry)))))))
