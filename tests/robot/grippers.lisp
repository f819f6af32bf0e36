;;;; Tests of src/robot/grippers.lisp: the grippers' openings and the objects they hold.

(in-package #:cram-xform.robot.tests)

(def-suite grippers :in robot :description "Grippers and the objects in them.")

(in-suite grippers)

(test grippers-open-and-close-within-their-range
  (with-kitchen-world (world)
    (let ((robot (cram-xform.robot:spawn-pr2 :pose (base-pose 0.3d0 0.5d0))))
      (is (= 0.09d0 (cram-xform.robot:open-gripper robot :left)))
      (is (= 0d0 (cram-xform.robot:close-gripper robot :left)))
      (is (= 0.09d0 (cram-xform.robot:set-gripper-opening robot :right 0.5d0))))))

(test a-held-object-follows-the-gripper-until-released
  (with-kitchen-world (world)
    (let* ((robot (cram-xform.robot:spawn-pr2 :pose (base-pose 0.3d0 0.5d0)))
           (tool (cram-xform.robot:tool-frame-pose robot :right))
           (cup (cram-xform.robot:spawn-object 'cup :cup
                                               (cram-xform.robot:object-relative->map
                                                tool (cl-tf:transform->pose
                                                      (cl-tf:transform-inv
                                                       (cl-tf:pose->transform
                                                        (cram-xform.robot:grasp-pose :cup :front))))))))
      (is (null (cram-xform.robot:gripper-object robot :right)))
      (cram-xform.robot:hold-object robot :right cup :type :cup :grasp :front)
      (is (eq cup (cram-xform.robot:gripper-object robot :right)))
      (is (null (cram-xform.robot:gripper-object robot :left)))
      (is (= 0.08d0 (btr:joint-state robot (cram-xform.robot:gripper-joint :right))))
      ;; Turning the shoulder carries the cup along: it stays at the grasp.
      (btr:set-robot-state-from-joints '(("r_shoulder_pan_joint" . -0.5d0)) robot)
      (let ((grasp (cram-xform.robot:object-relative->map
                    (btr:pose cup) (cram-xform.robot:grasp-pose :cup :front))))
        (is (cl-tf:pose= grasp (cram-xform.robot:tool-frame-pose robot :right) 1d-9 1d-9)))
      (signals error (cram-xform.robot:hold-object
                      robot :right (cram-xform.robot:spawn-object
                                    'milk :milk (cram-xform.robot:standing-pose :milk 0.85d0 1.5d0 0.5d0))))
      (is (eq cup (cram-xform.robot:release-object robot :right)))
      (is (null (cram-xform.robot:gripper-object robot :right)))
      ;; Released in the air, the cup falls.
      (is (not (btr:stable-p world 'cup))))))
