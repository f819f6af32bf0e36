;;;; A compact text outline of a task tree, for the REPL.

(in-package #:cram-xform.language)

(defun print-task-tree (node &key (stream *standard-output*) max-depth)
  "Print the subtree of NODE (a task tree or one of its nodes) to STREAM, one
line per node indented by depth: its label (see `task-tree-node-label'),
status, and marks for a code replacement, a node placed by an edit and a
stale node.  Below MAX-DEPTH, only the number of nodes is printed.  Returns
NODE."
  (labels ((print-node (node depth)
             (format stream "~&~va~a  ~(~a~)~@[  [replaced by ~a]~]~:[~;  [inserted]~]~:[~;  [stale]~]~%"
                     (* 2 depth) ""
                     (task-tree-node-label node)
                     (task-tree-node-status node)
                     (replacement-label node)
                     (task-tree-node-inserted-p node)
                     (and (not (task-tree-p node)) (stale-task-tree-node-p node)))
             (let ((children (task-tree-node-children node)))
               (cond ((null children))
                     ((and max-depth (>= depth max-depth))
                      (format stream "~va... ~d node~:p below~%"
                              (* 2 (1+ depth)) ""
                              (1- (task-tree-size node))))
                     (t (dolist (child children)
                          (print-node child (1+ depth))))))))
    (print-node node 0)
    node))

(defun task-tree-outline (node &key max-depth)
  "The outline `print-task-tree' prints for NODE, as a string."
  (with-output-to-string (stream)
    (print-task-tree node :stream stream :max-depth max-depth)))
