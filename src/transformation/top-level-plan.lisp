;;;; The top-level plan the rules work on: its recorded task tree, and the predicates top-level-name and top-level-path.

(in-package #:cram-xform.transformation)

;;; The thesis' applicability queries do not name the plan they look at:
;;; they ask (top-level-name ?top-level-name) and (top-level-path ?path), and
;;; the framework answers for the plan it applies rules to.

(defvar *top-level-name* nil
  "The name of the top-level plan whose task tree the applicability queries
look at (the plan `apply-rules' works on), NIL outside one.")

(defmacro with-top-level-plan ((top-level-name) &body body)
  "Run BODY with the top-level plan TOP-LEVEL-NAME (evaluated) as the one the
predicates top-level-name and top-level-path answer for, so that a rule's
query can be asked at the REPL or in a test."
  `(let ((*top-level-name* ,top-level-name))
     ,@body))

(defun solutions-for-top-level-plan (top-level-name query)
  "The lazy list of the solutions of QUERY about the top-level plan
TOP-LEVEL-NAME: each solution is computed with TOP-LEVEL-NAME as the plan
the predicates top-level-name and top-level-path answer for, also when the
lazy list is walked after this returns."
  (labels ((follow (cell)
             (and cell
                  (cut:lazy-cons (car cell)
                                 (with-top-level-plan (top-level-name)
                                   (follow (cut:lazy-cdr cell)))))))
    (with-top-level-plan (top-level-name)
      (follow (prolog:prolog query)))))

(defun recorded-task-tree (top-level-name)
  "The task tree of the top-level plan TOP-LEVEL-NAME, when it has run;
`no-recorded-task-tree' otherwise."
  (let ((tree (cram-xform.reasoning:find-task-tree top-level-name)))
    (unless (and tree (cpl:task-tree-node-children tree))
      (error 'no-recorded-task-tree :top-level-name top-level-name))
    tree))

(defun top-level-plan-node (top-level-name)
  "The node of the top-level plan TOP-LEVEL-NAME in its task tree (the one
whose path is ((top-level TOP-LEVEL-NAME))), or NIL when it has not run."
  (let ((tree (cram-xform.reasoning:find-task-tree top-level-name)))
    (and tree (first (cpl:task-tree-node-children tree)))))

(prolog:def-prolog-primitive top-level-name (name)
  "NAME is the name of the top-level plan the rules are applied to."
  (and *top-level-name* (prolog:unify-terms name *top-level-name*)))

(prolog:def-prolog-primitive top-level-path (path)
  "PATH is the path of the node of the top-level plan the rules are applied to."
  (let ((node (and *top-level-name* (top-level-plan-node *top-level-name*))))
    (and node (prolog:unify-terms path (cram-xform.reasoning:indexed-task-path node)))))
