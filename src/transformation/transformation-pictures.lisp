;;;; Pictures of a plan's task tree before and after applying rules (DOT and SVG), for the report.

(in-package #:cram-xform.transformation)

;;; The whole tree of a scenario has some two hundred nodes, most of them
;;; the motions of each fetch and delivery; what a rule changes is near the
;;; top.  So the pictures are cut at a depth below the top-level plan (by
;;; default its actions and their steps, as the thesis' Figures 3.7 to 3.10
;;; draw them), each cut node saying how many nodes it holds; with no depth,
;;; the whole tree.  The language layer's DOT export draws them.

(defparameter *picture-depth* 2
  "How many levels below the top-level plan's node the pictures draw, or NIL for all.")

(defun save-tree-picture (tree directory name depth)
  "Write TREE, cut DEPTH levels below its top-level plan's node (NIL:
whole), as NAME.dot and NAME.svg into DIRECTORY; returns the two pathnames."
  (let ((dot (merge-pathnames (make-pathname :name name :type "dot") directory))
        (svg (merge-pathnames (make-pathname :name name :type "svg") directory))
        ;; The plan's node is one level below the tree's root.
        (max-depth (and depth (1+ depth))))
    (list (cpl:save-task-tree-dot tree dot :max-depth max-depth)
          (cpl:save-task-tree-svg tree svg :max-depth max-depth))))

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
