;;;; The task tree: code, nodes, the tree's root, CRAM's right-to-left paths, lookups and walks.

(in-package #:cram-xform.language)

;;; Paths are read from right to left as in CRAM: the first element of a path
;;; is the node's own path part, the last one the top-level plan's
;;; `(top-level name)'.  A path part is the node's form, such as
;;; `(goal (perform ?designator))' or `(fetch)', followed by `:call n' when the
;;; node is the n-th sibling of that form.  Nodes do not store their paths:
;;; a path is computed from the parent chain when asked for, so that moving a
;;; subtree needs no bookkeeping and a node costs no path conses.

(defstruct (code (:constructor make-code (&key sexp function parameters)))
  "A piece of code a task tree node runs: SEXP describes it, FUNCTION runs it
and PARAMETERS are the arguments of the call that ran it last."
  (sexp nil)
  (function nil)
  (parameters '()))

(setf (documentation 'make-code 'function)
      "A new piece of code of SEXP, FUNCTION and PARAMETERS (see `code').")

(defconstant +inserted-flag+ 1
  "The node's flag bit telling that the node was inserted or moved by a
structural edit, so that its parent runs it from the tree instead of its
parent's code calling it.")

(defstruct (task-tree-node (:constructor %make-task-tree-node)
                           (:copier nil))
  "A node of a task tree: one call of a plan, goal or tagged form."
  (form nil)
  (call-number 1 :type fixnum)
  (ordinal 0 :type fixnum)
  (flags 0 :type fixnum)
  (code nil)
  (code-replacements '())
  (parent nil)
  (children '())
  (tombstones '())
  (status :created :type symbol)
  (result nil)
  (failure nil)
  (run 0 :type fixnum)
  (%created-time 0d0 :type double-float)
  (%started-time 0d0 :type double-float)
  (%ended-time 0d0 :type double-float)
  (%created-wall-time 0d0 :type double-float)
  (%started-wall-time 0d0 :type double-float)
  (%ended-wall-time 0d0 :type double-float)
  (motions '())
  (derived-data nil))

(defstruct (task-tree (:include task-tree-node)
                      (:constructor %make-task-tree)
                      (:copier nil))
  "The root of a task tree: a node without code whose child is the top-level
plan's node, holding what belongs to the whole tree."
  (name nil :type symbol)
  (observers '())
  (run-count 0 :type fixnum)
  (lock (sb-thread:make-mutex :name "task tree"))
  (running-thread nil))

(defvar *task-tree* nil
  "The task tree of the top-level plan running in this thread, NIL outside
one; the default tree of the functions that take a path.")

(defun make-task-tree (&key name)
  "A new, empty task tree, named NAME (a symbol, NIL for anonymous trees)."
  (%make-task-tree :name name :status :created))

(macrolet ((document (&rest names-and-strings)
             `(progn
                ,@(loop for (name string) on names-and-strings by #'cddr
                        collect `(setf (documentation ',name 'function) ,string)))))
  (document
   code-sexp "The s-expression describing the code CODE."
   code-function "The function of the code CODE, called with its parameters."
   code-parameters "The arguments the code CODE was last called with."
   code-p "True when OBJECT is a piece of code."
   task-tree-node-p "True when OBJECT is a task tree node."
   task-tree-node-form "The form of NODE's path part, without `:call n'."
   task-tree-node-call-number "The n of NODE's path part `:call n' (1 when it has none)."
   task-tree-node-code "The original code of NODE: sexp, function and parameters."
   task-tree-node-code-replacements "The code replacements of NODE, the newest
first; the newest one runs instead of the original code."
   task-tree-node-parent "The parent of NODE, NIL for a tree's root."
   task-tree-node-children "The children of NODE, in the order they run."
   task-tree-node-tombstones "The calls of NODE's code that structural edits
removed from NODE or moved away from it, the newest first, each as (form
. ordinal): when NODE runs, the ORDINAL-th call (from 1) its code makes of
FORM is skipped.  A node an edit placed leaves none where it goes."
   task-tree-node-status "The status of NODE: :created, :running, :succeeded,
:failed or :evaporated."
   task-tree-node-result "The first value NODE's code returned when it last succeeded."
   task-tree-node-failure "The condition NODE failed with, when it failed."
   task-tree-node-run "The number of the tree's run that last reached NODE."
   task-tree-node-motions "The motions the robot layer attached to NODE, in
the order they happened; opaque to this layer."
   task-tree-node-derived-data "What another layer worked out from NODE and
keeps with it (the reasoning layer's facts about the node), NIL when
nothing; opaque to this layer.  It may depend on NODE's parameters and its
path: the tree forgets it (sets it to NIL) when NODE's parameters become
other objects and when an edit moves or removes NODE's subtree, and a trace
does not save it."
   task-tree-p "True when OBJECT is the root of a task tree."
   task-tree-name "The name of the top-level plan TASK-TREE belongs to."
   task-tree-run-count "How many times TASK-TREE's top-level plan has run."))

;;; Times: a node that has not started or ended yet has no such time.

(defun task-tree-node-created-time (node)
  "The projection time in seconds at which NODE was created in its last run."
  (task-tree-node-%created-time node))

(defun task-tree-node-created-wall-time (node)
  "The wall-clock time in seconds at which NODE was created in its last run."
  (task-tree-node-%created-wall-time node))

(defun task-tree-node-started-time (node)
  "The projection time in seconds at which NODE started running, NIL when it
has not started in its last run."
  (unless (eq (task-tree-node-status node) :created)
    (task-tree-node-%started-time node)))

(defun task-tree-node-started-wall-time (node)
  "The wall-clock time in seconds at which NODE started running, NIL when it
has not started in its last run."
  (unless (eq (task-tree-node-status node) :created)
    (task-tree-node-%started-wall-time node)))

(defun task-tree-node-ended-time (node)
  "The projection time in seconds at which NODE ended, NIL while it has not."
  (unless (member (task-tree-node-status node) '(:created :running))
    (task-tree-node-%ended-time node)))

(defun task-tree-node-ended-wall-time (node)
  "The wall-clock time in seconds at which NODE ended, NIL while it has not."
  (unless (member (task-tree-node-status node) '(:created :running))
    (task-tree-node-%ended-wall-time node)))

;;; What a node is.

(declaim (inline task-tree-node-inserted-p))
(defun task-tree-node-inserted-p (node)
  "True when NODE was put where it is by a structural edit (inserted or
moved), so that its parent runs it from the tree rather than its parent's code
calling it."
  (logtest +inserted-flag+ (task-tree-node-flags node)))

(defun task-tree-node-effective-code (node)
  "The code NODE runs: its newest code replacement, or its original code."
  (or (first (task-tree-node-code-replacements node))
      (task-tree-node-code node)))

(defun task-tree-node-parameters (node)
  "The arguments NODE was last called with (the designator, for a goal node)."
  (let ((code (task-tree-node-code node)))
    (and code (code-parameters code))))

(defun task-tree-node-root (node)
  "The root of the task tree NODE belongs to, NIL when NODE has been removed."
  (loop for current = node then (task-tree-node-parent current)
        while current
        when (task-tree-p current)
          do (return current)))

(defun stale-task-tree-node-p (node)
  "True when NODE was not reached in the latest run of its tree: it stays in
the tree, with its code replacements, as in CRAM."
  (let ((root (task-tree-node-root node)))
    (or (null root)
        (and (not (eq node root))
             (< (task-tree-node-run node) (task-tree-run-count root))))))

;;; Paths.

(defun make-path-part (form call-number)
  "The path part of the CALL-NUMBER-th sibling of FORM."
  (if (= call-number 1)
      form
      (append form (list :call call-number))))

(defun parse-path-part (path-part)
  "The form and the call number of PATH-PART."
  (let ((call (member :call path-part)))
    (if (and call (integerp (second call)) (null (cddr call)))
        (values (ldiff path-part call) (second call))
        (values path-part 1))))

(defun task-tree-node-path-part (node)
  "NODE's own part of its path: its form, followed by `:call n' when it is the
n-th sibling of that form."
  (if (task-tree-p node)
      nil
      (make-path-part (task-tree-node-form node) (task-tree-node-call-number node))))

(defun task-tree-node-path (node)
  "The path of NODE, read from right to left: its own path part first, the
top-level plan's `(top-level name)' last.  The root's path is NIL."
  (loop for current = node then (task-tree-node-parent current)
        while (and current (not (task-tree-p current)))
        collect (task-tree-node-path-part current)))

(defun form-equal (form other-form)
  "True when FORM and OTHER-FORM are the same path form."
  (or (eq form other-form) (equal form other-form)))

(defun find-child-by-path-part (node form call-number)
  "The child of NODE whose path part is FORM with CALL-NUMBER."
  (find-if (lambda (child)
             (and (= (task-tree-node-call-number child) call-number)
                  (form-equal (task-tree-node-form child) form)))
           (task-tree-node-children node)))

(defun canonical-task-path (path)
  "PATH with its last part, the top-level plan's, written `(top-level name)':
the thesis and CRAM write that part as `(name)', as in
(task-specific-action my-top-level ((my-top-level)) ...)."
  (let ((top-level-part (first (last path))))
    (if (and (consp top-level-part)
             (null (rest top-level-part))
             (symbolp (first top-level-part)))
        (append (butlast path) (list (list 'top-level (first top-level-part))))
        path)))

(defun task-tree-node (path &optional (task-tree *task-tree*))
  "The node of TASK-TREE at PATH (read from right to left), or NIL.  The
top-level plan's part may be written `(name)' for `(top-level name)'."
  (let ((node task-tree))
    (dolist (path-part (reverse (canonical-task-path path)) node)
      (multiple-value-bind (form call-number) (parse-path-part path-part)
        (setf node (find-child-by-path-part node form call-number))
        (unless node
          (return nil))))))

;;; Walks.

(defun map-task-tree (function node)
  "Call FUNCTION on NODE and every node below it, parents before children,
children in order."
  (funcall function node)
  (dolist (child (task-tree-node-children node))
    (map-task-tree function child))
  node)

(defun flatten-task-tree (node)
  "A list of NODE and every node below it, parents before children."
  (let ((nodes '()))
    (map-task-tree (lambda (each) (push each nodes)) node)
    (nreverse nodes)))

(defun task-tree-size (node)
  "The number of nodes in the subtree of NODE, NODE included."
  (let ((count 0))
    (map-task-tree (lambda (each) (declare (ignore each)) (incf count)) node)
    count))

(defun task-tree-node-ancestor-p (ancestor node)
  "True when ANCESTOR is NODE or one of NODE's ancestors."
  (loop for current = node then (task-tree-node-parent current)
        while current
        thereis (eq current ancestor)))

;;; Printing: never the parent, so that a node prints without recursion.

(defmethod print-object ((node task-tree-node) stream)
  (print-unreadable-object (node stream :type t :identity t)
    (if (task-tree-p node)
        (format stream "~s run ~d" (task-tree-name node) (task-tree-run-count node))
        (format stream "~s ~(~a~)" (task-tree-node-path-part node) (task-tree-node-status node)))
    (let ((count (length (task-tree-node-children node))))
      (when (plusp count)
        (format stream ", ~d ~:[children~;child~]" count (= count 1))))
    (when (task-tree-node-code-replacements node)
      (format stream ", replaced"))))
