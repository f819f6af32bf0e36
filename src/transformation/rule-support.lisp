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
;;; as it runs, so the tree shows what each run did.
;;;
;;; Object designators a rule puts into a plan (the tray, which one node
;;; searches, replacements fill, and another node fetches and delivers) are
;;; shared by those nodes: what one of them perceives, the others use.  Yet
;;; an object designator gathers what a run found out about its object (the
;;; designators perception equated to it, the object's name and pose), and a
;;; run must not start out knowing what an earlier run saw.  So each run
;;; works on a copy of its own: the first use in a run copies the designator
;;; as the rule made it, and every later use in the same run gets that copy.

(defvar *run-copies* (make-hash-table :test 'eq :weakness :key :synchronized t)
  "For each object designator a rule put into a plan, its copy for the latest
run that used it, as (tree run-number . copy).")

(defvar *copy-originals* (make-hash-table :test 'eq :weakness :key :synchronized t)
  "For each run's copy of an object designator, the designator the rule made.")

(defun renewed-description (designator)
  "DESIGNATOR's properties whose values are designators, each as (key
renewed-value) (see `renewed-value')."
  (loop for (key value) in (desig:properties designator)
        when (desig:designator-p value)
          collect (list key (renewed-value value))))

(defun run-copy (designator)
  "The copy of the object DESIGNATOR, or of the designator a rule made that
DESIGNATOR is a copy of, for the run of the task tree running in this thread:
made at its first use in the run, the same at every later use.  Outside a
run, a new copy each time."
  (let* ((original (gethash designator *copy-originals* designator))
         (tree cpl:*task-tree*)
         (run (and tree (cpl:task-tree-run-count tree)))
         (entry (gethash original *run-copies*)))
    (if (and tree entry (eq (first entry) tree) (eql (second entry) run))
        (cddr entry)
        (let ((copy (desig:copy-designator original :new-description (renewed-description original))))
          (setf (gethash copy *copy-originals*) original)
          (when tree
            (setf (gethash original *run-copies*) (list* tree run copy)))
          copy))))

(defun renewed-value (value)
  "VALUE, a property value, for this run: an object designator by its run's
copy (`run-copy'), a location designator by a new, unresolved copy of it
with its designator values renewed, anything else as it is."
  (typecase value
    (desig:object-designator (run-copy value))
    (desig:location-designator
     (desig:copy-designator value :new-description (renewed-description value)))
    (t value)))

(defun renewed-designator (designator)
  "A copy of the action DESIGNATOR, not resolved, whose designator
properties are renewed for this run (see `renewed-value')."
  (desig:copy-designator designator :new-description (renewed-description designator)))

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
