;;;; Tests of action designators: a test action type grounded to a test plan by facts added here, and performed.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(defvar *tested-plan-calls* '()
  "The calls of the test plans, latest first, as (plan . arguments).")

(defun test-wiping-plan (object &optional (times 1))
  "The plan of (an action (type test-wiping) (object ?object)): remembers its call."
  (push (list 'test-wiping-plan object times) *tested-plan-calls*)
  (list :wiped object))

(defun test-polishing-plan (object)
  "A second way to ground test-wiping: remembers its call."
  (push (list 'test-polishing-plan object) *tested-plan-calls*)
  (list :polished object))

(prolog:def-fact-group test-action-groundings (desig:action-grounding)
  (prolog:<- (desig:action-grounding ?designator (test-wiping-plan ?object ?times))
    (desig:desig-prop ?designator (:type :test-wiping))
    (desig:desig-prop ?designator (:object ?object))
    (desig:desig-prop ?designator (:times ?times)))
  (prolog:<- (desig:action-grounding ?designator (test-wiping-plan ?object))
    (desig:desig-prop ?designator (:type :test-wiping))
    (desig:desig-prop ?designator (:object ?object))
    (not (desig:desig-prop ?designator (:times ?_))))
  (prolog:<- (desig:action-grounding ?designator (test-polishing-plan ?object))
    (desig:desig-prop ?designator (:type :test-wiping))
    (desig:desig-prop ?designator (:object ?object))))

(cpl:def-top-level-cram-function test-wiping-top-level (object)
  (let ((?object object))
    (exe:perform (desig:an action (type test-wiping) (object ?object)))))

(test facts-ground-an-action-type-to-its-plan
  (let ((designator (desig:an action (type test-wiping) (object :table) (times 3))))
    (is (equal '(test-wiping-plan :table 3) (desig:reference designator)))
    (is (desig:effective designator))
    (is (eq (desig:reference designator) (desig:reference designator)))))

(test next-solution-walks-the-other-groundings
  (let* ((designator (desig:an action (type test-wiping) (object :table)))
         (next (desig:next-solution designator)))
    (is (equal '(test-wiping-plan :table) (desig:reference designator)))
    (is (equal '(test-polishing-plan :table) (desig:reference next)))
    (is (desig:desig-equal designator next))
    (is (null (desig:next-solution next)))))

(test an-action-nothing-grounds-is-a-designator-error-naming-its-type
  (let ((designator (desig:an action (type test-juggling))))
    (handler-case (progn (desig:reference designator) (fail "An ungrounded action was referenced."))
      (desig:designator-error (error)
        (is (search ":test-juggling" (string-downcase (princ-to-string error))))
        (is (eq designator (desig:designator-error-designator error)))))))

(test performing-an-action-runs-its-plan-and-records-it-resolved
  (let ((*tested-plan-calls* '()))
    (cpl:with-fresh-task-trees ()
      (is (equal '(:wiped :sink) (test-wiping-top-level :sink)))
      (is (equal '((test-wiping-plan :sink 1)) *tested-plan-calls*))
      (let* ((tree (cpl:get-top-level-task-tree 'test-wiping-top-level))
             (goal (find-if #'exe:perform-node-p (cpl:flatten-task-tree tree)))
             (designator (exe:perform-node-designator goal)))
        (is (typep designator 'desig:action-designator))
        (is (desig:effective designator))
        (is (eq :test-wiping (desig:desig-prop-value designator :type)))
        (is (equal '(test-wiping-plan :sink) (desig:designator-data designator)))
        (is (eq :succeeded (cpl:task-tree-node-status goal)))))))

(test performing-outside-a-top-level-runs-the-plan-too
  (let ((*tested-plan-calls* '()))
    (is (equal '(:wiped :cup) (exe:perform (desig:an action (type test-wiping) (object :cup)))))
    (is (= 1 (length *tested-plan-calls*)))))
