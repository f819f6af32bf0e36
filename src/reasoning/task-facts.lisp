;;;; What the reasoning layer found out about a task tree node, kept with the node: its designator, action type and path.

(in-package #:cram-xform.reasoning)

;;; A query enumerating pairs of tasks asks about the same few thousand
;;; nodes again and again (is this one a transport, what is its path), each
;;; time following the node to its designator, to that designator's
;;; properties and to its path parts.  The answers are kept with the node
;;; itself, in its derived-data slot, so that asking again reads one small
;;; structure, and reads it without a lock: two threads that find out the
;;; same facts at once both find the same, and the last one's stays.  The
;;; language layer forgets a node's facts when its parameters (its designator)
;;; change or an edit moves it, which is all they depend on.  Only nodes a
;;; query asked about get facts: indexing a tree does not make them, so a
;;; million-node tree costs no more than before.

(defstruct (task-facts (:constructor make-task-facts (designator action-type))
                       (:copier nil))
  "The facts about one task tree node: the DESIGNATOR it performed and that
designator's ACTION-TYPE (both NIL for a node that performed none), and its
PATH once asked for."
  (designator nil :read-only t)
  (action-type nil :read-only t)
  (path nil))

(defun task-facts (node)
  "The facts about the task tree node NODE, found out the first time."
  (let ((facts (cpl:task-tree-node-derived-data node)))
    (if (task-facts-p facts)
        facts
        (setf (cpl:task-tree-node-derived-data node)
              (let ((designator (task-designator node)))
                (make-task-facts designator (and designator (designator-action-type designator))))))))
