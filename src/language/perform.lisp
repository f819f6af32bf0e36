;;;; exe:perform: every performed designator is a goal node (goal (perform ?designator)).

(in-package #:cram-xform.executive)

(defvar *perform-form* '(cpl-impl::goal (perform ?designator))
  "The path form of the goal nodes `perform' makes, as in CRAM: the goal's
pattern, the same for every designator, so that siblings differ by `:call n'.")

(defvar *perform-sexp* '(perform ?designator)
  "The code sexp of the goal nodes `perform' makes.")

(defgeneric generic-perform (designator)
  (:documentation "Do what DESIGNATOR describes.  The designators and plans
layers specialise it (action designators run their plan, motion designators
their process module); `perform' calls it inside the designator's goal node.")
  (:method (designator)
    (cpl:fail 'common-fail:designator-error
              :designator designator
              :description (format nil "exe:generic-perform has no method for ~s" designator))))

(defun perform-goal (designator)
  "The code of a perform goal node: perform DESIGNATOR."
  (generic-perform designator))

(defun perform (designator)
  "Perform DESIGNATOR as the goal node (goal (perform ?designator)) of the
running task, whose parameter is DESIGNATOR, by calling `generic-perform'.
Returns what it returns."
  (cpl-impl::call-as-task *perform-form* *perform-sexp* #'perform-goal (list designator)))

(defun perform-code (designator)
  "The code of a perform goal node for DESIGNATOR, for `cpl:insert-task-node'."
  (cpl:make-code :sexp *perform-sexp* :function #'perform-goal :parameters (list designator)))

(defun insert-perform-node (designator parent &key position before after)
  "Insert into PARENT a new goal node (goal (perform ?designator)) that
performs DESIGNATOR, at POSITION (or just BEFORE or AFTER a child, by default
last); see `cpl:insert-task-node'.  Returns the new node."
  (cpl:insert-task-node parent *perform-form* (perform-code designator)
                        :position position :before before :after after))

(defun perform-node-p (node)
  "True when the task tree node NODE is a perform goal node."
  (equal (cpl:task-tree-node-form node) *perform-form*))

(defun perform-node-designator (node)
  "The designator the perform goal node NODE performed."
  (first (cpl:task-tree-node-parameters node)))
