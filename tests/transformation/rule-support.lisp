;;;; Tests of src/transformation/rule-support.lisp: execution order, and inserted actions resolving their designators anew at every run.

(in-package #:cram-xform.transformation.tests)

(def-suite rule-support :in transformation
  :description "What the three rules share.")

(in-suite rule-support)

(test in-execution-order-sorts-nodes-as-they-run
  (with-fixture-plan (fixture-transports *four-transports*)
    (let ((transports (cpl:task-tree-node-children (plan-node 'fixture-transports))))
      (is (equal transports (plt::in-execution-order (reverse transports))))
      (is (equal (list (first (cpl:task-tree-node-children (second transports))) (third transports))
                 (plt::in-execution-order
                  (list (third transports) (first (cpl:task-tree-node-children (second transports))))))))))

(test a-renewed-designator-has-new-unresolved-locations-and-the-same-objects
  ;; FiveAM's IS reads ?symbols as its own, so the designators are bound to plain names.
  (let* ((object (desig:an object (type cup)))
         (location (desig:a location (on "CounterTop") (name "iai_kitchen_sink_area_counter_top")))
         (designator (let ((?object object) (?location location))
                       (desig:an action (type searching) (object ?object) (location ?location))))
         (renewed (plt::renewed-designator designator)))
    (is (not (eq designator renewed)))
    (is (eq object (desig:desig-prop-value renewed :object)))
    (is (not (eq location (desig:desig-prop-value renewed :location))))
    (is (equal (desig:properties location) (desig:properties (desig:desig-prop-value renewed :location))))
    (is (eq :searching (desig:desig-prop-value renewed :type)))
    (is-false (desig:effective renewed))))

(test an-inserted-action-node-performs-a-renewed-copy-at-every-run
  (with-fixture-plan (fixture-notes '(:a :b))
    (let* ((notes (cpl:task-tree-node-children (plan-node 'fixture-notes)))
           (recorded (fixture-action :type :noting :note :inserted))
           (node (plt::insert-action-node recorded (plan-node 'fixture-notes) :after (first notes))))
      (is (equal '((:note :a) (:note :inserted) (:note :b)) (performed 'fixture-notes '(:a :b))))
      (let ((first-run (exe:perform-node-designator node)))
        (is (not (eq recorded first-run)) "the node records the copy it performed")
        (performed 'fixture-notes '(:a :b))
        (is (not (eq first-run (exe:perform-node-designator node))))
        (is (eq :noting (cram-xform.reasoning:task-action-type node)))))))
