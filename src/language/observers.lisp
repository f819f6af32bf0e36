;;;; Task tree observers: functions told of every change of a tree, so that indexes stay current.

(in-package #:cram-xform.language)

;;; An observer is a function of two arguments, an event and a node, called in
;;; the thread that changed the tree, right when the change happens:
;;;
;;;   :node-added          NODE joined the tree: a call reached it for the first time
;;;                        (its code and parameters are recorded), or a path named it
;;;   :status-changed      NODE's status changed (read it with task-tree-node-status)
;;;   :code-replaced       NODE got a new code replacement
;;;   :replacement-removed NODE lost one of its code replacements
;;;   :node-inserted       NODE was inserted by a structural edit (it is in place)
;;;   :node-removed        NODE and its subtree are about to leave the tree (still in place)
;;;   :node-moving         NODE and its subtree are about to move (still at the old place)
;;;   :node-moved          NODE and its subtree have moved (now at the new place)
;;;   :parameters-changing NODE's parameters are about to change (still the old ones)
;;;   :parameters-changed  NODE's parameters changed: a later run called it with other
;;;                        arguments, or they were set (the resolved designator of a goal)
;;;   :run-started         the root NODE's top-level plan starts a run
;;;   :run-finished        the root NODE's top-level plan ended a run
;;;   :tree-removed        the root NODE's tree was removed from the named trees
;;;
;;; The lists are replaced, never modified, so that notifying reads them
;;; without a lock while another thread adds an observer.

(defvar *task-tree-observers* '()
  "The observers called on every change of every task tree.")

(defvar *observer-lock* (sb-thread:make-mutex :name "task tree observers")
  "Serialises changes of the observer lists.")

(defun add-task-tree-observer (observer &optional task-tree)
  "Register OBSERVER, a function of an event and a node, on TASK-TREE, or on
every task tree when TASK-TREE is NIL.  Returns OBSERVER."
  (sb-thread:with-mutex (*observer-lock*)
    (if task-tree
        (setf (task-tree-observers task-tree)
              (append (remove observer (task-tree-observers task-tree)) (list observer)))
        (setf *task-tree-observers*
              (append (remove observer *task-tree-observers*) (list observer)))))
  observer)

(defun remove-task-tree-observer (observer &optional task-tree)
  "Unregister OBSERVER from TASK-TREE, or from the global observers when
TASK-TREE is NIL."
  (sb-thread:with-mutex (*observer-lock*)
    (if task-tree
        (setf (task-tree-observers task-tree) (remove observer (task-tree-observers task-tree)))
        (setf *task-tree-observers* (remove observer *task-tree-observers*))))
  observer)

(defmacro with-task-tree-observer ((observer &optional task-tree) &body body)
  "Run BODY with OBSERVER registered on TASK-TREE (or globally), and
unregistered afterwards."
  (alexandria:once-only (observer task-tree)
    `(progn
       (add-task-tree-observer ,observer ,task-tree)
       (unwind-protect (progn ,@body)
         (remove-task-tree-observer ,observer ,task-tree)))))

(defun call-observers (task-tree event node)
  "Tell TASK-TREE's observers, then the global ones, of EVENT on NODE."
  (when task-tree
    (dolist (observer (task-tree-observers task-tree))
      (funcall observer event node)))
  (dolist (observer *task-tree-observers*)
    (funcall observer event node)))

(defmacro notify (task-tree event node)
  "Tell the observers of TASK-TREE of EVENT on NODE, at the cost of two reads
when nobody observes."
  (alexandria:once-only (task-tree)
    `(when (or *task-tree-observers* (and ,task-tree (task-tree-observers ,task-tree)))
       (call-observers ,task-tree ,event ,node))))

;;; Parameters.  A node keeps the arguments of the call that reached it last;
;;; when they change, observers that file the node by them (the reasoning
;;; layer's index, by designator) hear of it before and after.

(defun same-elements-p (list other)
  "True when the lists LIST and OTHER hold the same objects (EQ), in order."
  (loop for tail = list then (cdr tail)
        for other-tail = other then (cdr other-tail)
        while (and tail other-tail)
        always (eq (car tail) (car other-tail))
        finally (return (and (null tail) (null other-tail)))))

(defun change-task-tree-node-parameters (node parameters &optional (task-tree (task-tree-node-root node)))
  "Record PARAMETERS as NODE's, telling TASK-TREE's observers when they are
not the same objects as before."
  (let ((code (or (task-tree-node-code node)
                  (setf (task-tree-node-code node) (make-code)))))
    (if (same-elements-p (code-parameters code) parameters)
        (setf (code-parameters code) parameters)
        (progn
          (notify task-tree :parameters-changing node)
          (setf (code-parameters code) parameters
                (task-tree-node-derived-data node) nil)
          (notify task-tree :parameters-changed node)))
    parameters))

(defun (setf task-tree-node-parameters) (parameters node)
  "Make PARAMETERS the arguments NODE is recorded with, for instance the
resolved designator of a goal node; a node an edit placed runs on them.  The
observers of NODE's tree hear :parameters-changing and :parameters-changed
when PARAMETERS are other objects than before."
  (change-task-tree-node-parameters node parameters))
