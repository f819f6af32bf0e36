;;;; Tests of src/plans/picking-up.lisp: pre-grasp, grasp, grip (attach), lift.

(in-package #:cram-xform.plans.tests)

(def-suite picking-up :in plans :description "The picking-up plan.")

(in-suite picking-up)

(defun perceived-object (?type name)
  "An object designator of ?TYPE resolved to the world object NAME where it stands."
  (desig:resolve-object-designator (desig:an object (type ?type)) :name name
                                   :pose (pp-plans:pose-in-map (btr:pose (world-object name)))))

(test picking-up-grips-and-lifts-the-cup
  (with-plan-world (:counter)
    (setf (btr:pose (the-robot)) (cl-tf:make-pose (cl-tf:make-3d-vector 0.75d0 0.9d0 0d0)
                                                  (cl-tf:make-identity-rotation)))
    (let ((?cup (perceived-object :cup :cup-1))
          (start-z (cl-tf:z (cl-tf:origin (btr:pose (world-object :cup-1))))))
      (multiple-value-bind (?arm ?grasp) (pp-plans:feasible-grasp (the-robot) (world-object :cup-1) '(:right))
        (is-true (eq :right ?arm))
        (with-plan-run (value tree failure)
            (exe:perform (desig:an action (type picking-up) (object ?cup) (arm ?arm) (grasp ?grasp)))
          (is (null failure))
          (is (eq (world-object :cup-1) (pp-plans:held-object :right)))
          (is (> (cl-tf:z (cl-tf:origin (btr:pose (world-object :cup-1)))) (+ start-z 0.02d0)))
          (is (equal '((:picking-up (:opening-gripper) (:moving-tcp) (:moving-tcp) (:gripping) (:moving-tcp)))
                     (action-outline tree)))
          (let ((opening (first (cram-xform.robot:task-tree-motion-records tree :type :opening-gripper))))
            (is (= (pp-plans:pre-grasp-opening :cup ?grasp)
                   (cram-xform.robot:motion-record-property opening :position))
                "the gripper opened through its process module only as wide as the grasp needs")))))))

(test picking-up-where-the-arm-cannot-reach-fails-with-an-ik-failure
  (with-plan-world (:counter)
    (let ((?cup (perceived-object :cup :cup-1)))
      (with-plan-run (value tree failure)
          (exe:perform (desig:an action (type picking-up) (object ?cup) (arm right) (grasp front)))
        (is (typep failure 'common-fail:ik-failure))
        (is (null (pp-plans:held-object :right)))))))

(defun lift-height-for-box (height)
  "How high `clear-lift-pose' lifts a box HEIGHT tall, held at its middle,
standing on the fridge's bottom shelf (the middle shelf 0.38 m above), the
fridge open and the robot in front of it."
  (let* ((world btr:*current-bullet-world*)
         (robot (the-robot))
         (shelf 0.4d0)
         (box (btr:add-object world :box :test-box
                              (cl-tf:make-pose (cl-tf:make-3d-vector 1.35d0 -0.9d0 (+ shelf (/ height 2)))
                                               (cl-tf:make-identity-rotation))
                              :size (list 0.06d0 0.06d0 height) :types '(:box))))
    (setf (btr:joint-state (world-object :kitchen) "iai_fridge_door_joint") (/ pi 2)
          (btr:pose robot) (cl-tf:make-pose (cl-tf:make-3d-vector 0.72d0 -0.62d0 0d0)
                                            (cl-tf:euler->quaternion :az -0.3d0)))
    (unwind-protect
         (let ((grasp-pose (cl-tf:make-pose (cl-tf:make-3d-vector 1.35d0 -0.9d0 (+ shelf (/ height 2)))
                                            (cl-tf:make-identity-rotation))))
           (btr:set-robot-state-from-joints
            (cram-xform.robot:reachable-p robot :right grasp-pose :torso :search
                                          :allowed-collisions (cram-xform.robot:gripper-allowed-collisions :right box))
            robot)
           (cram-xform.robot:hold-object robot :right box)
           (- (cl-tf:z (cl-tf:origin (pp-plans:clear-lift-pose robot :right grasp-pose box)))
              (cl-tf:z (cl-tf:origin grasp-pose))))
      (cram-xform.robot:release-object robot :right)
      (btr:remove-object world :test-box))))

(test a-tall-box-under-a-shelf-is-lifted-only-as-far-as-there-is-room
  (with-plan-world (:fridge)
    (let ((short (lift-height-for-box 0.1d0))
          (tall (lift-height-for-box 0.3d0)))
      (is (< (abs (- short (first pp-plans:*lift-heights*))) 1d-9))
      (is (< tall (first pp-plans:*lift-heights*))))))
