;;;; Tests of src/transformation/both-hands-rule.lisp: two transports from one place become fetch A, fetch B, deliver B, deliver A.

(in-package #:cram-xform.transformation.tests)

(def-suite both-hands-rule :in transformation
  :description "The both-hands-rule.")

(in-suite both-hands-rule)

(defun both-hands-schema-nodes (plan)
  "The first solution of the both-hands-rule's query for PLAN, as
((first-transport first-delivery) (second-transport second-delivery)) nodes;
NIL when it does not apply."
  (let ((schema (plt:rule-input-schema 'plt:both-hands-rule plan)))
    (and schema
         (list (schema-nodes plan (cut:var-value 'plt::?first-transport (cut:lazy-car schema)))
               (schema-nodes plan (cut:var-value 'plt::?second-transport (cut:lazy-car schema)))))))

(defun transport-and-delivery (transport)
  "TRANSPORT, a transport node, and its delivery."
  (list transport (find :delivering (cpl:task-tree-node-children transport)
                        :key #'cram-xform.reasoning:task-action-type)))

(test the-schema-pairs-the-first-two-transports-from-one-place
  (with-fixture-plan (fixture-transports *four-transports*)
    (let ((transports (cpl:task-tree-node-children (plan-node 'fixture-transports))))
      (is (equal (list (transport-and-delivery (first transports))
                       (transport-and-delivery (second transports)))
                 (both-hands-schema-nodes 'fixture-transports))))))

(test transports-from-different-places-or-a-single-transport-are-not-paired
  (with-fixture-plan (fixture-transports '((:cup :sink 0 0)))
    (is (null (both-hands-schema-nodes 'fixture-transports))))
  (with-fixture-plan (fixture-transports '((:cup :sink 0 0) (:bowl :stove 0 0)))
    (is (null (both-hands-schema-nodes 'fixture-transports))))
  (with-fixture-plan (fixture-transports '((:cup :sink 0 0) (:bowl :stove 0 0) (:milk :sink 0 0)))
    (is (null (both-hands-schema-nodes 'fixture-transports))
        "a fetch between the two would need the gripper the first object is in")))

(test two-applications-pair-all-four-transports-and-nothing-applies-after
  (with-fixture-plan (fixture-transports *four-transports*)
    (plt:with-rule-registry (:only '(plt:both-hands-rule))
      (is (eq 'plt:both-hands-rule (plt:apply-rules 'fixture-transports)))
      (is (eq 'plt:both-hands-rule (plt:apply-rules 'fixture-transports)))
      (is (null (plt:rule-input-schema 'plt:both-hands-rule 'fixture-transports)))
      (is (null (plt:apply-rules 'fixture-transports))))
    (is (equal '((:fetch :spoon) (:fetch :breakfast-cereal) (:deliver :breakfast-cereal) (:deliver :spoon)
                 (:fetch :milk) (:fetch :cup) (:deliver :cup) (:deliver :milk))
               (performed 'fixture-transports *four-transports*)))))

(test the-rule-registered-again-as-design-md-writes-it-reads-its-schema-by-position
  (with-fixture-plan (fixture-transports (subseq *four-transports* 0 2))
    (plt:with-rule-registry (:only '(plt:both-hands-rule))
      (plt:register-transformation-rule plt:both-hands-rule '(task-transporting-siblings ?first ?second))
      (is (eq 'plt:both-hands-rule (plt:apply-rules 'fixture-transports))))
    (is (equal '((:fetch :spoon) (:fetch :breakfast-cereal) (:deliver :breakfast-cereal) (:deliver :spoon))
               (performed 'fixture-transports (subseq *four-transports* 0 2))))))

;;; Scenarios.

(test on-recorded-scenario-1-the-schema-pairs-its-first-two-transports
  (let ((run (recorded-run 1)))
    (with-recorded-plan (plan run)
      (let ((transports (cpl:task-tree-node-children (run-top-node run))))
        (is (equal (list (transport-and-delivery (first transports))
                         (transport-and-delivery (second transports)))
                   (both-hands-schema-nodes plan)))))))

(test on-recorded-scenario-2-both-hands-finds-nothing
  (with-recorded-plan (plan (recorded-run 2))
    (is (null (plt:rule-input-schema 'plt:both-hands-rule plan)))))

(defun picking-up-arm (fetch)
  "The arm the picking-up action below the fetching node FETCH took its object with."
  (let ((picking-up (first (last (action-nodes fetch '(:picking-up))))))
    (desig:desig-prop-value (cram-xform.reasoning:task-designator picking-up) :arm)))

(test scenario-1-transformed-twice-carries-two-objects-at-a-time-and-reaches-its-goal
  (let ((run (record-run 1)))
    (with-recorded-plan (plan run)
      (plt:with-rule-registry (:only '(plt:both-hands-rule))
        (is (= 2 (length (plt:apply-rules-until-none-applies plan))))))
    (let ((transformed (run-transformed run)))
      (is-true (run-passed-p transformed) "~a" (cram-xform.scenarios:scenario-run-goal-check transformed))
      (is (equal '((:fetching :spoon) (:fetching :breakfast-cereal)
                   (:delivering :breakfast-cereal) (:delivering :spoon)
                   (:fetching :milk) (:fetching :cup) (:delivering :cup) (:delivering :milk))
                 (action-sequence (run-top-node transformed))))
      (let ((fetches (action-nodes (run-top-node transformed) '(:fetching))))
        (is (not (eq (picking-up-arm (first fetches)) (picking-up-arm (second fetches))))
            "one object in each gripper")
        (is (not (eq (picking-up-arm (third fetches)) (picking-up-arm (fourth fetches)))))))))

(test scenario-3-transformed-pairs-its-counter-transports-and-reaches-its-goal
  (let ((run (record-run 3)))
    (with-recorded-plan (plan run)
      (plt:with-rule-registry (:only '(plt:both-hands-rule))
        (is (= 1 (length (plt:apply-rules-until-none-applies plan))))))
    (let ((transformed (run-transformed run)))
      (is-true (run-passed-p transformed) "~a" (cram-xform.scenarios:scenario-run-goal-check transformed))
      (is (equal '((:fetching :breakfast-cereal) (:fetching :spoon) (:delivering :spoon)
                   (:delivering :breakfast-cereal))
                 (subseq (action-sequence (run-top-node transformed)) 0 4))))))
