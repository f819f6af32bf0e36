;;;; Prolog predicates over the shape of task trees: top-level tasks, paths, subtasks, siblings, status and times.

(in-package #:cram-xform.reasoning)

;;; The predicates of thesis Table 2.1 and the structural ones its rules use,
;;; with CRAM's arguments, as primitives over the task tree itself (no copy of
;;; the tree, no list of all its nodes).  A top-level name is the symbol of a
;;; named top-level plan, or a task tree itself (an anonymous or loaded one).
;;; Paths are CRAM's, read from right to left; the path NIL is the tree's root.
;;; A path handed in holds the ?designator of its (goal (perform ?designator))
;;; parts as a variable; term-pattern gives it back as the symbol, as in CRAM.
;;; Arguments that must be bound and are not make the goal fail, as in CRAM.

(defun bound-p (term)
  "True when TERM is not an unbound variable."
  (not (prolog:unbound-variable-p term)))

(defun find-task-tree (top-level)
  "The task tree TOP-LEVEL names: TOP-LEVEL itself when it is a task tree,
the tree of the top-level plan of that name when there is one, else NIL."
  (cond ((cpl:task-tree-p top-level) top-level)
        ((and top-level (symbolp top-level)
              (member top-level (cpl:top-level-task-tree-names)))
         (cpl:get-top-level-task-tree top-level))
        (t nil)))

(defun path-task-tree (path)
  "The task tree of the top-level plan the path PATH ends in, or NIL."
  (let ((last-part (car (last path))))
    (and (consp last-part)
         (symbolp (first last-part))
         (string= (symbol-name (first last-part)) "TOP-LEVEL")
         (find-task-tree (second last-part)))))

(defun node-p (term)
  "True when TERM is a task tree node."
  (cpl:task-tree-node-p term))

(defun subtree-walker (root &key (include-root t))
  "A function of no arguments returning the nodes of ROOT's subtree one at a
time in tree order (ROOT first when INCLUDE-ROOT) as the node and true, then
NIL and NIL."
  (let ((stack (list (if include-root (list root) (cpl:task-tree-node-children root)))))
    (lambda ()
      (loop
        (when (null stack)
          (return (values nil nil)))
        (let ((siblings (first stack)))
          (if (null siblings)
              (pop stack)
              (let* ((node (first siblings))
                     (children (cpl:task-tree-node-children node)))
                (setf (first stack) (rest siblings))
                (when children
                  (push children stack))
                (return (values node t)))))))))

(defun ancestors (node)
  "The ancestors of NODE, its parent first, the root last."
  (loop for ancestor = (cpl:task-tree-node-parent node) then (cpl:task-tree-node-parent ancestor)
        while ancestor
        collect ancestor))

(defun unify-with-each (variable list)
  "The solutions binding VARIABLE to each element of LIST."
  (prolog:list-solutions list (lambda (element) (prolog:unify-terms variable element))))

(prolog:def-prolog-primitive top-level-task (top-level root)
  "ROOT is the root of the task tree of the top-level plan TOP-LEVEL."
  (cond ((bound-p top-level)
         (let ((tree (find-task-tree top-level)))
           (and tree (prolog:unify-terms root tree))))
        ((cpl:task-tree-p root)
         (prolog:unify-terms top-level (cpl:task-tree-name root)))
        ((prolog:unbound-variable-p root)
         (prolog:list-solutions (cpl:top-level-task-tree-names)
                                (lambda (name)
                                  (and (prolog:unify-terms top-level name)
                                       (prolog:unify-terms root (cpl:get-top-level-task-tree name))))))))

(prolog:def-prolog-primitive task-full-path (task path)
  "PATH is the path of the task tree node TASK."
  (cond ((node-p task) (prolog:unify-value path (indexed-task-path task)))
        ((and (prolog:unbound-variable-p task) (bound-p path))
         (let* ((path (prolog:term-pattern path))
                (tree (path-task-tree path))
                (node (and tree (task-at-path tree path))))
           (and node (prolog:unify-terms task node))))))

(prolog:def-prolog-primitive task-of-path (first second &optional (third nil third-p))
  "(task-of-path ?path ?task) or (task-of-path ?top-level ?path ?task): TASK
is the node at PATH, in the tree of TOP-LEVEL (by default the one PATH ends in)."
  (let* ((path-term (if third-p second first))
         (path (prolog:term-pattern path-term))
         (task (if third-p third second))
         (tree (if third-p (find-task-tree first) (path-task-tree path))))
    (cond ((and tree (bound-p path-term))
           (let ((node (task-at-path tree path)))
             (and node (prolog:unify-terms task node))))
          ((and (node-p task) (or (null tree) (eq tree (cpl:task-tree-node-root task))))
           (prolog:unify-value path (indexed-task-path task))))))

(prolog:def-prolog-primitive task (top-level path task)
  "TASK is a node of the tree of TOP-LEVEL under (or at) PATH, in tree order."
  (let* ((tree (and (bound-p top-level) (find-task-tree top-level)))
         (root (and tree (bound-p path) (task-at-path tree (prolog:term-pattern path)))))
    (cond ((null root) nil)
          ((node-p task) (cpl:task-tree-node-ancestor-p root task))
          ((bound-p task) nil)
          (t (prolog:candidate-solutions (subtree-walker root)
                                         (lambda (node) (prolog:unify-terms task node)))))))

(prolog:def-prolog-primitive subtask (task subtask)
  "SUBTASK is a child of TASK."
  (cond ((node-p task)
         (if (node-p subtask)
             (eq (cpl:task-tree-node-parent subtask) task)
             (unify-with-each subtask (cpl:task-tree-node-children task))))
        ((node-p subtask)
         (let ((parent (cpl:task-tree-node-parent subtask)))
           (and parent (prolog:unify-terms task parent))))))

(prolog:def-prolog-primitive subtask+ (task subtask)
  "SUBTASK is a descendant of TASK: a child, a child's child, and so on."
  (cond ((node-p task)
         (if (node-p subtask)
             (and (not (eq task subtask)) (cpl:task-tree-node-ancestor-p task subtask))
             (prolog:candidate-solutions (subtree-walker task :include-root nil)
                                         (lambda (node) (prolog:unify-terms subtask node)))))
        ((node-p subtask) (unify-with-each task (ancestors subtask)))))

(prolog:def-prolog-primitive parent+ (task ancestor)
  "ANCESTOR is an ancestor of TASK: its parent, its parent's parent, and so
on up to the root, nearest first."
  (cond ((node-p task)
         (if (node-p ancestor)
             (and (not (eq task ancestor)) (cpl:task-tree-node-ancestor-p ancestor task))
             (unify-with-each ancestor (ancestors task))))
        ((node-p ancestor)
         (prolog:candidate-solutions (subtree-walker ancestor :include-root nil)
                                     (lambda (node) (prolog:unify-terms task node))))))

(defun siblings (task)
  "The other children of TASK's parent, in order."
  (let ((parent (cpl:task-tree-node-parent task)))
    (and parent (remove task (cpl:task-tree-node-children parent)))))

(prolog:def-prolog-primitive task-sibling (task sibling)
  "SIBLING is another child of TASK's parent."
  (and (node-p task) (unify-with-each sibling (siblings task))))

(defun sibling-after (task)
  "The child of TASK's parent right after TASK, or NIL."
  (let ((parent (cpl:task-tree-node-parent task)))
    (and parent (second (member task (cpl:task-tree-node-children parent))))))

(defun sibling-before (task)
  "The child of TASK's parent right before TASK, or NIL."
  (let ((parent (cpl:task-tree-node-parent task)))
    (and parent
         (loop for (child next) on (cpl:task-tree-node-children parent)
               when (eq next task)
                 return child))))

(defun task-and-other (first second third third-p)
  "The task and the other argument of a predicate called as (name task
other) with FIRST and SECOND, or, as in CRAM, (name top-level task other)
with FIRST, SECOND and THIRD (THIRD-P true)."
  (if third-p (values second third) (values first second)))

(prolog:def-prolog-primitive task-next-sibling (first second &optional (third nil third-p))
  "(task-next-sibling ?task ?next), or with a top-level name first: NEXT is
the child of TASK's parent right after TASK."
  (multiple-value-bind (task next) (task-and-other first second third third-p)
    (cond ((node-p task)
           (let ((after (sibling-after task)))
             (and after (prolog:unify-terms next after))))
          ((node-p next)
           (let ((before (sibling-before next)))
             (and before (prolog:unify-terms task before)))))))

(prolog:def-prolog-primitive task-previous-sibling (first second &optional (third nil third-p))
  "(task-previous-sibling ?task ?previous), or with a top-level name first:
PREVIOUS is the child of TASK's parent right before TASK."
  (multiple-value-bind (task previous) (task-and-other first second third third-p)
    (cond ((node-p task)
           (let ((before (sibling-before task)))
             (and before (prolog:unify-terms previous before))))
          ((node-p previous)
           (let ((after (sibling-after previous)))
             (and after (prolog:unify-terms task after)))))))

(prolog:def-prolog-primitive task-parameter (task parameter)
  "PARAMETER is one of the arguments TASK was called with (for a goal node,
its designator)."
  (and (node-p task) (unify-with-each parameter (cpl:task-tree-node-parameters task))))

(prolog:def-prolog-primitive task-status (task status)
  "STATUS is TASK's status: :created, :running, :succeeded, :failed or :evaporated."
  (and (node-p task) (prolog:unify-terms status (cpl:task-tree-node-status task))))

(prolog:def-prolog-primitive task-outcome (task outcome)
  "OUTCOME is how TASK ended: :succeeded, :failed or :evaporated."
  (and (node-p task)
       (member (cpl:task-tree-node-status task) '(:succeeded :failed :evaporated))
       (prolog:unify-terms outcome (cpl:task-tree-node-status task))))

(prolog:def-prolog-primitive task-error (task error)
  "ERROR is the condition TASK failed with."
  (and (node-p task)
       (eq (cpl:task-tree-node-status task) :failed)
       (prolog:unify-terms error (cpl:task-tree-node-failure task))))

(prolog:def-prolog-primitive task-result (task result)
  "RESULT is what TASK returned when it last succeeded."
  (and (node-p task) (prolog:unify-value result (cpl:task-tree-node-result task))))

(defmacro define-time-predicate (name reader what)
  "Define the predicate NAME, (NAME ?task ?time) or (NAME ?top-level ?task
?time): TIME is the projection time at which TASK WHAT, as READER gives it."
  `(prolog:def-prolog-primitive ,name (first second &optional (third nil third-p))
     ,(format nil "(~(~a~) ?task ?time), or with a top-level name first: TIME is the projection time at which TASK ~a." name what)
     (multiple-value-bind (task time) (task-and-other first second third third-p)
       (and (node-p task)
            (let ((value (,reader task)))
              (and value (prolog:unify-terms time value)))))))

(define-time-predicate task-created-at cpl:task-tree-node-created-time "was created")
(define-time-predicate task-started-at cpl:task-tree-node-started-time "started")
(define-time-predicate task-ended-at cpl:task-tree-node-ended-time "ended")

(prolog:def-prolog-primitive without-replacement (task)
  "TASK has no code replacement: no transformation changed it yet."
  (and (node-p task) (cpl:without-replacement-p task)))
