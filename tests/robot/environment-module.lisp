;;;; Tests of src/robot/environment-module.lisp: moving the kitchen's doors and drawers.

(in-package #:cram-xform.robot.tests)

(def-suite environment-module :in robot :description "The environment manipulation process module.")

(in-suite environment-module)

(test opening-the-fridge-door-is-a-recorded-motion
  (with-projection (world :robot-pose (base-pose 0.3d0 0.5d0))
    (let ((?joint robot:*fridge-door-joint*)
          (?angle (/ pi 2))
          (kitchen (btr:find-object robot:*kitchen-name*)))
      (exe:perform (desig:a motion (type moving-environment-joint) (object kitchen) (joint ?joint)
                            (joint-angle ?angle)))
      (is (< (abs (- (/ pi 2) (btr:joint-state kitchen robot:*fridge-door-joint*))) 1d-9))
      (let ((record (first (robot:task-tree-motion-records (current-tree)))))
        (is (= 0d0 (robot:motion-record-property record :joint-start)))
        (is (= (/ pi 2) (robot:motion-record-property record :joint-goal))))
      (signals error
        (exe:perform (desig:a motion (type moving-environment-joint) (object kitchen) (joint ?joint)
                              (joint-angle 3)))))))

(test a-door-that-would-open-into-the-robot-stays-shut
  (with-projection (world :robot-pose (base-pose 0.75d0 -1.2d0))
    (let ((?joint robot:*fridge-door-joint*)
          (?angle (/ pi 2)))
      (is (null (robot:robot-world-collisions robot:*projected-robot*)))
      (signals common-fail:manipulation-goal-not-reached
        (exe:perform (desig:a motion (type moving-environment-joint) (object kitchen) (joint ?joint)
                              (joint-angle ?angle))))
      (is (= 0d0 (btr:joint-state (btr:find-object robot:*kitchen-name*) robot:*fridge-door-joint*))))))
