;;;; Structural edits of a task tree (insert, remove, move) and running a tree or subtree on its own.

(in-package #:cram-xform.language)

;;; Beyond CRAM (thesis 5.2 and 5.3).  An edit changes what the next run
;;; executes, and the tree stays a tree with unique paths:
;;; - an inserted node runs at its place among its siblings, on the
;;;   parameters of its code, each time its parent runs;
;;; - a removed node's call is skipped by its parent's code (it returns NIL);
;;; - a moved node is skipped at its old place and runs at its new one, on
;;;   the parameters it last ran with; its subtree moves with it and keeps
;;;   matching the calls its code makes.
;;; A node that an edit placed gets the first free `:call n' of its form
;;; among its new siblings (keeping its own when it is free), so paths stay
;;; unique; the other nodes keep their paths.  Edits wait for a run of the
;;; tree in another thread to end, and are refused inside a run of the tree.

(defun edit-tree (node operation)
  "The tree of NODE, which an edit is about to change; signals an error when
NODE is in no tree."
  (or (task-tree-node-root node)
      (error "Cannot ~a ~s: it is not part of a task tree (was it removed?)." operation node)))

(defun check-editable-parent (parent operation)
  "Signal an error unless PARENT can get children by an edit."
  (when (task-tree-p parent)
    (error "Cannot ~a the root of the task tree ~s: it runs nothing but its top-level plan."
           operation (task-tree-name parent))))

(defun insertion-index (parent position before after)
  "The index in PARENT's children where a node goes: POSITION, or just
BEFORE or AFTER a child of PARENT, or at the end."
  (let ((children (task-tree-node-children parent)))
    (when (< 1 (count-if-not #'null (list position before after)))
      (error "Give at most one of :position, :before and :after."))
    (flet ((index-of (sibling keyword)
             (or (position sibling children)
                 (error "~s ~s is not a child of ~s." keyword sibling parent))))
      (cond (before (index-of before :before))
            (after (1+ (index-of after :after)))
            (position
             (unless (and (integerp position) (<= 0 position (length children)))
               (error "The position ~s is not between 0 and ~d, the number of children of ~s."
                      position (length children) parent))
             position)
            (t (length children))))))

(defun placed-call-number (parent node)
  "The call number NODE gets as a child of PARENT: its own when no child of
PARENT of the same form has it, else the next after the highest."
  (let ((form (task-tree-node-form node))
        (own (task-tree-node-call-number node))
        (highest 0)
        (taken nil))
    (dolist (child (task-tree-node-children parent))
      (when (and (not (eq child node)) (form-equal (task-tree-node-form child) form))
        (let ((number (task-tree-node-call-number child)))
          (when (= number own) (setf taken t))
          (setf highest (max highest number)))))
    (if taken (1+ highest) own)))

(defun link-child-at (parent node index)
  "Make NODE the INDEX-th child of PARENT."
  (let ((children (task-tree-node-children parent)))
    (setf (task-tree-node-children parent)
          (append (subseq children 0 index) (list node) (nthcdr index children))
          (task-tree-node-parent node) parent)))

(defun unlink-child (node)
  "Take NODE out of its parent's children; a node its parent's code calls
leaves a tombstone there, so that the call is skipped."
  (let ((parent (task-tree-node-parent node)))
    (unless (task-tree-node-inserted-p node)
      (push (cons (task-tree-node-form node) (task-tree-node-ordinal node))
            (task-tree-node-tombstones parent)))
    (setf (task-tree-node-children parent) (remove node (task-tree-node-children parent))
          (task-tree-node-parent node) nil)))

(defun insert-task-node (parent form code &key position before after)
  "Insert into PARENT a new child of path form FORM (such as (goal (perform
?designator)) or (fetch)) that runs CODE, a `code' with its function and
parameters, at POSITION among the children (or just BEFORE or AFTER a child,
by default last).  From the next run on, the node runs there each time PARENT
runs.  Returns the new node."
  (check-type parent task-tree-node)
  (check-type code code)
  (unless (and (consp form) (alexandria:proper-list-p form))
    (error "The form of a task tree node must be a non-empty list, not ~s." form))
  (check-editable-parent parent "insert a node into")
  (let ((tree (edit-tree parent "insert a node into")))
    (with-task-tree-lock (tree "insert a node into")
      (let ((node (%make-task-tree-node :form form :flags +inserted-flag+ :code code
                                        :run (task-tree-run-count tree))))
        (stamp-created node)
        (let ((index (insertion-index parent position before after)))
          (setf (task-tree-node-call-number node) (placed-call-number parent node))
          (link-child-at parent node index))
        (notify tree :node-inserted node)
        node))))

(defun insert-cram-function-node (parent name arguments &key position before after)
  "Insert into PARENT a call of the cram function NAME on ARGUMENTS (see
`insert-task-node').  Returns the new node."
  (insert-task-node parent (list name) (apply #'cram-function-code name arguments)
                    :position position :before before :after after))

(defun forget-derived-data (node)
  "Forget what other layers derived from the nodes of NODE's subtree, whose
paths an edit changed."
  (map-task-tree (lambda (each) (setf (task-tree-node-derived-data each) nil)) node))

(defun remove-task-node (node)
  "Remove NODE and its subtree from its task tree: from the next run on, the
call it stood for is skipped (it returns NIL).  Returns NODE."
  (check-type node task-tree-node)
  (when (task-tree-p node)
    (error "Cannot remove the root of a task tree; see remove-top-level-task-tree."))
  (let ((tree (edit-tree node "remove")))
    (with-task-tree-lock (tree "remove a node from")
      (notify tree :node-removed node)
      (unlink-child node)
      (forget-derived-data node)
      node)))

(defun move-task-node (node new-parent &key position before after)
  "Move NODE with its subtree to NEW-PARENT, at POSITION among its children
(or just BEFORE or AFTER a child, by default last).  From the next run on,
NODE runs there, on the parameters it last ran with, and its old place
skips the call it stood for.  Moving a node within its parent reorders it.
Returns NODE."
  (check-type node task-tree-node)
  (check-type new-parent task-tree-node)
  (when (task-tree-p node)
    (error "Cannot move the root of a task tree."))
  (check-editable-parent new-parent "move a node into")
  (let ((tree (edit-tree node "move")))
    (unless (eq tree (task-tree-node-root new-parent))
      (error "Cannot move ~s into ~s: they belong to different task trees." node new-parent))
    (when (task-tree-node-ancestor-p node new-parent)
      (error "Cannot move ~s into its own subtree (~s)." node new-parent))
    (when (or (eq before node) (eq after node))
      (error "Cannot move ~s before or after itself." node))
    (with-task-tree-lock (tree "move a node in")
      (notify tree :node-moving node)
      (unlink-child node)
      (setf (task-tree-node-flags node) (logior +inserted-flag+ (task-tree-node-flags node)))
      (let ((index (insertion-index new-parent position before after)))
        (setf (task-tree-node-call-number node) (placed-call-number new-parent node))
        (link-child-at new-parent node index))
      (forget-derived-data node)
      (notify tree :node-moved node)
      node)))

(defun execute-task-tree-node (node)
  "Run NODE on its own, as part of the latest run of its tree: its newest code
replacement or its code, on the parameters it last ran with, with its subtree
matched and edited as in a run of the whole tree.  Returns what it returns."
  (check-type node task-tree-node)
  (when (task-tree-p node)
    (error "~s is a task tree's root; run it with execute-task-tree." node))
  (let ((tree (edit-tree node "execute")))
    (call-with-task-tree-run
     tree
     (lambda ()
       (execute-node (make-frame (task-tree-node-parent node) tree nil nil)
                     node (task-tree-node-parameters node)))
     :new-run nil)))

(defun execute-task-tree (task-tree)
  "Run TASK-TREE on its own as its next run: each child of its root (its
top-level plan) on the parameters it last ran with, following every code
replacement and edit, as calling the top-level plan again would.  Returns
what the last child returns."
  (check-type task-tree task-tree)
  (call-with-task-tree-run
   task-tree
   (lambda ()
     (let ((values '())
           (frame *current-frame*))
       (loop for cell on (task-tree-node-children task-tree)
             do (setf (frame-cursor frame) cell
                      values (multiple-value-list
                              (execute-node frame (car cell)
                                            (task-tree-node-parameters (car cell))))))
       (values-list values)))))
