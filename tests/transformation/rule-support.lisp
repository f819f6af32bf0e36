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

(test a-renewed-designator-has-new-unresolved-locations-and-objects
  ;; FiveAM's IS reads ?symbols as its own, so the designators are bound to plain names.
  (let* ((tray (desig:an object (type tray)))
         (object (desig:an object (type cup)))
         (location (let ((?tray tray)) (desig:a location (on-carrier ?tray) (for (desig:an object (type cup))))))
         (designator (let ((?object object) (?location location))
                       (desig:an action (type searching) (object ?object) (location ?location))))
         (renewed (plt::renewed-designator designator))
         (renewed-location (desig:desig-prop-value renewed :location)))
    (is (not (eq designator renewed)))
    (is (eq :searching (desig:desig-prop-value renewed :type)))
    (is-false (desig:effective renewed))
    (is (not (eq object (desig:desig-prop-value renewed :object))))
    (is (equal '((:type :cup)) (desig:properties (desig:desig-prop-value renewed :object))))
    (is (not (eq location renewed-location)))
    (is (not (eq tray (desig:desig-prop-value renewed-location :on-carrier)))
        "the designators inside a location are renewed too")
    (is (equal '((:type :tray)) (desig:properties (desig:desig-prop-value renewed-location :on-carrier))))))

(cpl:def-top-level-cram-function fixture-run-copies (designator)
  "The copies of DESIGNATOR this run works on: two uses, and a use of the first copy."
  (let* ((first-use (plt::run-copy designator))
         (second-use (plt::run-copy designator)))
    (list first-use second-use (plt::run-copy first-use))))

(test each-run-works-on-its-own-copy-of-an-object-designator-a-rule-made
  (cpl:with-fresh-task-trees ()
    (let* ((tray (desig:an object (type tray)))
           (first-run (fixture-run-copies tray))
           (second-run (fixture-run-copies tray)))
      (is (every (lambda (copy) (eq copy (first first-run))) first-run)
          "every use in a run, also of the run's copy, gets the same copy")
      (is (every (lambda (copy) (eq copy (first second-run))) second-run))
      (is (not (eq (first first-run) (first second-run))) "the next run gets a copy of its own")
      (is (not (eq tray (first first-run))))
      (is (equal '((:type :tray)) (desig:properties (first second-run))))
      (is (not (eq (plt::run-copy tray) (plt::run-copy tray))) "outside a run, a new copy each time"))))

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
