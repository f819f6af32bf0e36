;;;; Transformation rules written for the tests (none of the three), registered through the public API in the tests that use them.

(in-package #:cram-xform.transformation.tests)

;;; swap-notes-rule: the first two consecutive notes that no rule touched
;;; swap places, by moving the first after the second.
;;; shout-notes-rule: the first note no rule touched is noted loudly, by a
;;; code replacement that performs its designator with (:loud note).
;;; quiet-notes-rule: the first note no rule touched is given a designator
;;; of its own, noting :quiet.
;;; idle-rule: applies to any plan and changes nothing.

(prolog:def-fact-group transformation-test-rules ()
  (prolog:<- (consecutive-notes ?first-path ?second-path)
    (top-level-name ?top-level-name)
    (top-level-path ?path)
    (task-specific-action ?top-level-name ?path :noting ?first ?_)
    (without-transformation ?first)
    (task-next-sibling ?first ?second)
    (task-type ?second :noting)
    (without-transformation ?second)
    (task-full-path ?first ?first-path)
    (task-full-path ?second ?second-path))

  (prolog:<- (untransformed-note ?path)
    (top-level-name ?top-level-name)
    (top-level-path ?top-level-path)
    (task-specific-action ?top-level-name ?top-level-path :noting ?note ?_)
    (without-transformation ?note)
    (task-full-path ?note ?path)))

(defun swap-notes-rule (input-schema top-level-name)
  "Move the note at ?first after the one at ?second (first solution of INPUT-SCHEMA)."
  (let* ((bindings (cut:lazy-car input-schema))
         (first (path-node top-level-name (cut:var-value '?first bindings)))
         (second (path-node top-level-name (cut:var-value '?second bindings))))
    (cpl:move-task-node first (cpl:task-tree-node-parent second) :after second)))

(defun loud-note (designator)
  "Perform the noting DESIGNATOR with its note made loud."
  (exe:generic-perform
   (desig:copy-designator designator
                          :new-description `((:note (:loud ,(desig:desig-prop-value designator :note)))))))

(defun shout-notes-rule (input-schema top-level-name)
  "Give the note at ?note (first solution of INPUT-SCHEMA) the code replacement `loud-note'."
  (cpl:replace-task-code '(loud-note ?designator) #'loud-note
                         (path-node top-level-name (cut:var-value '?note (cut:lazy-car input-schema)))))

(defun quiet-notes-rule (input-schema top-level-name)
  "Give the note at ?note (first solution of INPUT-SCHEMA) a quiet designator of its own."
  (let ((node (path-node top-level-name (cut:var-value '?note (cut:lazy-car input-schema)))))
    (setf (cpl:task-tree-node-parameters node) (list (fixture-action :type :noting :note :quiet)))))

(defun idle-rule (input-schema top-level-name)
  "Change nothing."
  (declare (ignore input-schema top-level-name))
  nil)

(defun running-rule (input-schema top-level-name)
  "Run the plan TOP-LEVEL-NAME, which a rule must not do."
  (declare (ignore input-schema))
  (funcall top-level-name '(:again)))

(defun node-running-rule (input-schema top-level-name)
  "Run the first node of the plan TOP-LEVEL-NAME on its own, which a rule must not do either."
  (declare (ignore input-schema))
  (cpl:execute-task-tree-node (first (cpl:task-tree-node-children (plan-node top-level-name)))))

(defun register-swap-notes-rule ()
  "Register swap-notes-rule through the public macro."
  (plt:register-transformation-rule swap-notes-rule '(consecutive-notes ?first ?second)))

(defun register-shout-notes-rule ()
  "Register shout-notes-rule through the public macro."
  (plt:register-transformation-rule shout-notes-rule '(untransformed-note ?note)))
