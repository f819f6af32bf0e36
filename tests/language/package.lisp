;;;; The language layer's test package and suite, and the stand-in designators the test plans perform.

(defpackage #:cram-xform.language.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.language.tests)

(def-suite language :in cram-xform.tests:cram-xform
  :description "Tests of the language layer.")

;;; The designators layer sits above this one, so the test plans perform
;;; stand-ins: an action with a type and an object.  Performing one records
;;; (type object) in *performed*, calls the object when it is a function, and
;;; fails with the failure *failing* returns for it, if any.

(defstruct (test-action (:constructor action (type &optional object)))
  "A stand-in for an action designator."
  type
  object)

(defvar *performed* '()
  "The (type object) of each action performed, the latest first.")

(defvar *failing* (constantly nil)
  "A function of an action returning the failure (a condition type or
condition) its performing signals, or NIL.")

(defmethod exe:generic-perform ((action test-action))
  (push (list (test-action-type action) (test-action-object action)) *performed*)
  (let ((failure (funcall *failing* action)))
    (when failure
      (cpl:fail failure)))
  (let ((object (test-action-object action)))
    (if (functionp object)
        (funcall object)
        object)))

(defmethod cpl:parameter-label ((action test-action))
  (format nil "~(~a~)~@[ ~(~a~)~]" (test-action-type action)
          (let ((object (test-action-object action)))
            (and (not (functionp object)) object))))

(defmethod cpl:encode-trace-object ((action test-action))
  (list :test-action (test-action-type action) (test-action-object action)))

(defmethod cpl:decode-trace-object ((type (eql :test-action)) data)
  (action (first data) (second data)))

(defmacro with-performing ((&key (failing '(constantly nil))) &body body)
  "Run BODY with a fresh record of the actions performed and FAILING deciding
which fail."
  `(let ((*performed* '())
         (*failing* ,failing))
     ,@body))

(defun performed ()
  "The (type object) of each action performed so far, in order."
  (reverse *performed*))

(defun performed-objects ()
  "The object of each action performed so far, in order."
  (mapcar #'second (performed)))

(defun fresh-tree (name)
  "The task tree of the top-level plan NAME, emptied first."
  (cpl:remove-top-level-task-tree name)
  (cpl:get-top-level-task-tree name))

(defun top-level-node (name)
  "The node (top-level NAME) of NAME's task tree."
  (first (cpl:task-tree-node-children (cpl:get-top-level-task-tree name))))

(defun perform-nodes (node)
  "The perform goal nodes below NODE, in tree order, that the latest run reached."
  (remove-if-not (lambda (each) (and (exe:perform-node-p each)
                                     (not (cpl:stale-task-tree-node-p each))))
                 (cpl:flatten-task-tree node)))

(defun node-objects (nodes)
  "The object of the action each perform goal node of NODES performed."
  (mapcar (lambda (node) (test-action-object (exe:perform-node-designator node))) nodes))

(defun failing-on (&rest objects-and-failures)
  "A *failing* function that fails the actions on each object of
OBJECTS-AND-FAILURES, a plist, with its failure."
  (lambda (action)
    (getf objects-and-failures (test-action-object action))))
