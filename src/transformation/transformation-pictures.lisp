;;;; Pictures of a plan's task tree before and after applying rules (DOT and SVG), for the report.

(in-package #:cram-xform.transformation)

(defun save-tree-picture (tree directory name)
  "Write TREE as NAME.dot and NAME.svg into DIRECTORY; returns the two pathnames."
  (let ((dot (merge-pathnames (make-pathname :name name :type "dot") directory))
        (svg (merge-pathnames (make-pathname :name name :type "svg") directory)))
    (cpl:save-task-tree-dot tree dot)
    (cpl:save-task-tree-svg tree svg)
    (list dot svg)))

(defun save-transformation-pictures (top-level-name directory
                                     &key (prefix (string-downcase (symbol-name top-level-name)))
                                          (rules nil rules-p) run-transformed)
  "Draw the recorded task tree of the top-level plan TOP-LEVEL-NAME into
DIRECTORY (made when missing) as PREFIX-before.dot and .svg; apply rules to
it until none applies (the enabled ones, or only RULES, a list of rule names
in order of priority) and draw it again as PREFIX-transformed, where moved
and inserted nodes are dashed and replaced ones double-bordered; then, when
RUN-TRANSFORMED is given (a function of no arguments that runs the
transformed plan in its world), call it and draw the tree of that run as
PREFIX-after-run.  Returns the rule applications, oldest first, and the
pathnames written."
  (let* ((directory (uiop:ensure-directory-pathname directory))
         (tree (recorded-task-tree top-level-name))
         (pathnames '()))
    (ensure-directories-exist directory)
    (flet ((draw (suffix)
             (setf pathnames (append pathnames
                                     (save-tree-picture (cram-xform.reasoning:find-task-tree top-level-name)
                                                        directory
                                                        (format nil "~a-~a" prefix suffix))))))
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
