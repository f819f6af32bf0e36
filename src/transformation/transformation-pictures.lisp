;;;; Pictures of a plan's task tree before and after applying rules (DOT and SVG), for the report.

(in-package #:cram-xform.transformation)

;;; The whole tree of a scenario has some two hundred nodes, most of them
;;; the motions of each fetch and delivery; what a rule changes is near the
;;; top.  So the pictures are cut at a depth below the top-level plan (by
;;; default its actions and their steps, as the thesis' Figures 3.7 to 3.10
;;; draw them), each cut node saying how many nodes it holds; with no depth,
;;; the whole tree is drawn by the language layer's DOT export.

(defparameter *picture-depth* 2
  "How many levels below the top-level plan's node the pictures draw, or NIL for all.")

(defun dot-text (text)
  "TEXT quoted for a DOT string."
  (with-output-to-string (out)
    (loop for character across text
          do (case character
               (#\" (write-string "\\\"" out))
               (#\\ (write-string "\\\\" out))
               (#\Newline (write-string "\\n" out))
               (t (write-char character out))))))

(defun node-colour (node)
  "The fill colour of NODE's status, as the language layer's pictures fill it."
  (case (cpl:task-tree-node-status node)
    (:succeeded "palegreen")
    (:failed "salmon")
    (:running "gold")
    (:evaporated "khaki")
    (t "white")))

(defun write-cut-tree-dot (tree depth stream)
  "Write TREE as a DOT digraph to STREAM, down to DEPTH levels below its
top-level plan's node: each node labelled with `cpl:task-tree-node-label' and
its status, double-bordered with a code replacement, dashed when an edit
placed it, grey when the latest run did not reach it, and a cut node with the
number of nodes below it."
  (let ((next-id 0))
    (format stream "digraph task_tree {~%  node [shape=box, style=\"rounded,filled\", fontname=\"Helvetica\"];~%")
    (labels ((draw (node level parent-id)
               (let ((id (incf next-id))
                     (children (cpl:task-tree-node-children node))
                     (cut (and (>= level (1+ depth)) (cpl:task-tree-node-children node))))
                 (format stream "  n~d [label=\"~a\", fillcolor=\"~a\"~:[~;, peripheries=2~]~
                                 ~:[~;, style=\"rounded,filled,dashed\"~]~
                                 ~:[~;, fontcolor=\"grey50\", color=\"grey50\"~]];~%"
                         id
                         (dot-text (format nil "~a~%~(~a~)~:[~;~%replaced~]~:[~;~%(inserted)~]~@[~%~:d node~:p below~]"
                                           (cpl:task-tree-node-label node)
                                           (cpl:task-tree-node-status node)
                                           (cpl:task-tree-node-code-replacements node)
                                           (cpl:task-tree-node-inserted-p node)
                                           (and cut (1- (cpl:task-tree-size node)))))
                         (node-colour node)
                         (cpl:task-tree-node-code-replacements node)
                         (cpl:task-tree-node-inserted-p node)
                         (and (plusp level) (cpl:stale-task-tree-node-p node)))
                 (when parent-id
                   (format stream "  n~d -> n~d;~%" parent-id id))
                 (unless cut
                   (dolist (child children)
                     (draw child (1+ level) id))))))
      (draw tree 0 nil))
    (format stream "}~%")))

(defun save-tree-picture (tree directory name depth)
  "Write TREE, cut at DEPTH (NIL: whole), as NAME.dot and NAME.svg into
DIRECTORY; returns the two pathnames."
  (let ((dot (merge-pathnames (make-pathname :name name :type "dot") directory))
        (svg (merge-pathnames (make-pathname :name name :type "svg") directory)))
    (if depth
        (with-open-file (stream dot :direction :output :if-exists :supersede :if-does-not-exist :create)
          (write-cut-tree-dot tree depth stream))
        (cpl:save-task-tree-dot tree dot))
    (multiple-value-bind (output error-output status)
        (uiop:run-program (list "dot" "-Tsvg" "-o" (uiop:native-namestring svg) (uiop:native-namestring dot))
                          :output :string :error-output :string :ignore-error-status t)
      (declare (ignore output))
      (unless (zerop status)
        (error "dot could not draw ~a into ~a (exit status ~d): ~a" dot svg status error-output)))
    (list dot svg)))

(defun plan-file-name (top-level-name)
  "The name of the files of the plan TOP-LEVEL-NAME (or of a task tree), in lower case."
  (string-downcase (let ((name (if (cpl:task-tree-p top-level-name)
                                   (cpl:task-tree-name top-level-name)
                                   top-level-name)))
                     (if name (symbol-name name) "task-tree"))))

(defun save-transformation-pictures (top-level-name directory
                                     &key (prefix (plan-file-name top-level-name))
                                          (rules nil rules-p) run-transformed
                                          (depth *picture-depth*))
  "Draw the recorded task tree of the top-level plan TOP-LEVEL-NAME (or the
task tree TOP-LEVEL-NAME) into
DIRECTORY (made when missing) as PREFIX-before.dot and .svg; apply rules to
it until none applies (the enabled ones, or only RULES, a list of rule names
in order of priority) and draw it again as PREFIX-transformed, where moved
and inserted nodes are dashed and replaced ones double-bordered; then, when
RUN-TRANSFORMED is given (a function of no arguments that runs the
transformed plan in its world), call it and draw the tree of that run as
PREFIX-after-run.  The pictures show DEPTH levels below the plan's node
(all of the tree when NIL).  Returns the rule applications, oldest first,
and the pathnames written."
  (let* ((directory (uiop:ensure-directory-pathname directory))
         (tree (recorded-task-tree top-level-name))
         (pathnames '()))
    (ensure-directories-exist directory)
    (flet ((draw (suffix)
             (setf pathnames (append pathnames
                                     (save-tree-picture (cram-xform.reasoning:find-task-tree top-level-name)
                                                        directory
                                                        (format nil "~a-~a" prefix suffix)
                                                        depth)))))
      (draw "before")
      (let ((applications (if rules-p
                              (with-rule-registry (:only rules)
                                (apply-rules-until-none-applies top-level-name))
                              (apply-rules-until-none-applies top-level-name))))
        (draw "transformed")
        (when run-transformed
          (funcall run-transformed)
          (unless (eq tree (cram-xform.reasoning:find-task-tree top-level-name))
            (error "Running the transformed plan ~s made it a new task tree: the transformed ~
                    one was not run." top-level-name))
          (draw "after-run"))
        (values applications pathnames)))))
