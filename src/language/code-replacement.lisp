;;;; Code replacements: replace-task-code and removing replacements again.

(in-package #:cram-xform.language)

(defun ensure-task-tree-node (path &optional (task-tree *task-tree*))
  "The node of TASK-TREE at PATH, made (with the nodes above it) when it does
not exist yet, as in CRAM: the call that path names finds it when it runs."
  (check-type task-tree task-tree)
  (or (task-tree-node path task-tree)
      (with-task-tree-lock (task-tree (format nil "add the node ~s to" path))
        (let ((node task-tree))
          (dolist (path-part (reverse path) node)
            (multiple-value-bind (form call-number) (parse-path-part path-part)
              (setf node
                    (or (find-child-by-path-part node form call-number)
                        (let ((child (%make-task-tree-node :form form :call-number call-number
                                                           :ordinal call-number :parent node
                                                           :run (task-tree-run-count task-tree))))
                          (stamp-created child)
                          (setf (task-tree-node-children node)
                                (append (task-tree-node-children node) (list child)))
                          (notify task-tree :node-added child)
                          child)))))))))

(defun resolve-node (path-or-node task-tree)
  "The node PATH-OR-NODE names: itself when it is a node, else the node of
TASK-TREE at that path; signals an error naming the path when there is none."
  (if (task-tree-node-p path-or-node)
      path-or-node
      (progn
        (check-type task-tree task-tree)
        (or (task-tree-node path-or-node task-tree)
            (error "The task tree ~s has no node at the path ~s."
                   (task-tree-name task-tree) path-or-node)))))

(defun replace-task-code (sexp function path &optional (task-tree *task-tree*))
  "Give the node of TASK-TREE at PATH the code replacement FUNCTION, described
by SEXP: from now on the node runs FUNCTION on the arguments of the call it
stands for, instead of its code, which stays recorded.  The node is made when
it does not exist yet.  Returns the node."
  (let* ((node (if (task-tree-node-p path) path (ensure-task-tree-node path task-tree)))
         (tree (task-tree-node-root node)))
    (push (make-code :sexp sexp :function function) (task-tree-node-code-replacements node))
    (notify tree :code-replaced node)
    node))

(defun remove-task-code-replacement (path &optional (task-tree *task-tree*))
  "Remove the newest code replacement of the node at PATH (or the node PATH),
undoing the last `replace-task-code' there.  Returns the replacement removed."
  (let* ((node (resolve-node path task-tree))
         (replacement (pop (task-tree-node-code-replacements node))))
    (when replacement
      (notify (task-tree-node-root node) :replacement-removed node))
    replacement))

(defun remove-task-code-replacements (path &optional (task-tree *task-tree*))
  "Remove every code replacement of the node at PATH (or the node PATH), so
that it runs its original code again.  Returns the node."
  (let ((node (resolve-node path task-tree)))
    (loop while (remove-task-code-replacement node))
    node))

(defun remove-all-code-replacements (task-tree)
  "Remove every code replacement in TASK-TREE, which then runs its original
plan again.  Returns the number of replacements removed."
  (let ((count 0))
    (map-task-tree (lambda (node)
                     (loop while (remove-task-code-replacement node)
                           do (incf count)))
                   task-tree)
    count))

(defun without-replacement-p (node)
  "True when NODE has no code replacement."
  (null (task-tree-node-code-replacements node)))
