;;;; Tests of motion designators: grounded through motion-grounding facts, as the robot layer will ground them.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(prolog:def-fact-group test-motion-groundings (desig:motion-grounding)
  (prolog:<- (desig:motion-grounding ?designator (test-move-base ?pose))
    (desig:desig-prop ?designator (:type :test-driving))
    (desig:desig-prop ?designator (:pose ?pose))))

(test facts-ground-a-motion-type
  (let* ((pose (map-pose 1 0 0))
         (designator (let ((?pose pose)) (desig:a motion (type test-driving) (pose ?pose)))))
    (is (typep designator 'desig:motion-designator))
    (is (equal (list 'test-move-base pose) (desig:reference designator)))
    (is (null (desig:next-solution designator)))))

(test a-motion-nothing-grounds-is-a-designator-error
  (signals desig:designator-error (desig:reference (desig:a motion (type test-flying)))))
