;;;; Tests of src/robot/reachability.lisp: IK solutions checked for collisions in the world.

(in-package #:cram-xform.robot.tests)

(def-suite reachability :in robot :description "Reachability with collision checks.")

(in-suite reachability)

(defparameter *in-the-fridge*
  (cl-tf:make-pose (cl-tf:make-3d-vector 1.45d0 -0.95d0 0.86d0) (cl-tf:make-identity-rotation))
  "A tool pose inside the fridge, above its middle shelf, reached straight from the front.")

(defparameter *before-the-fridge* (base-pose 0.82d0 -0.55d0)
  "Where the PR2 stands to reach into the fridge: far enough from the opened
door (along y -1.36) that its parked right elbow clears it.")

(test a-closed-fridge-door-is-in-the-way-an-open-one-is-not
  (let ((*random-state* (sb-ext:seed-random-state 3)))
    (with-kitchen-world (world)
      (let ((robot (cram-xform.robot:spawn-pr2 :pose *before-the-fridge*))
            (kitchen (btr:find-object cram-xform.robot:*kitchen-name*)))
        (is (null (btr:robot-collisions robot)))
        ;; The goal is within the arm's reach either way ...
        (is (not (null (cram-xform.robot:ik robot :right *in-the-fridge*))))
        ;; ... but with the door closed the arm would go through it.
        (multiple-value-bind (solution reason collisions)
            (cram-xform.robot:reachable-p robot :right *in-the-fridge*)
          (is (null solution))
          (is (eq :collision reason))
          (is (find "iai_fridge_door" collisions :key #'third :test #'equal)))
        (setf (btr:joint-state kitchen cram-xform.robot:*fridge-door-joint*) (/ pi 2))
        (is (null (btr:robot-collisions robot)))
        (let ((solution (cram-xform.robot:reachable-p robot :right *in-the-fridge*)))
          (is (not (null solution)))
          ;; Checking left the robot as it was.
          (is (= -1.712d0 (btr:joint-state robot "r_shoulder_pan_joint")))
          (is (null (cram-xform.robot:configuration-collisions robot solution))))))))

(test reaching-into-the-counter-top-collides
  (let ((*random-state* (sb-ext:seed-random-state 4)))
    (with-kitchen-world (world)
      (let ((robot (cram-xform.robot:spawn-pr2 :pose (base-pose 0.65d0 0.6d0)))
            (below-the-top (cl-tf:make-pose (cl-tf:make-3d-vector 1.3d0 0.45d0 0.8d0)
                                            (cl-tf:euler->quaternion :ay (/ pi 2))))
            (above-the-top (cl-tf:make-pose (cl-tf:make-3d-vector 1.3d0 0.45d0 0.95d0)
                                            (cl-tf:euler->quaternion :ay (/ pi 2)))))
        (is (eq :collision (nth-value 1 (cram-xform.robot:reachable-p robot :right below-the-top))))
        (is (not (null (cram-xform.robot:reachable-p robot :right above-the-top))))))))

(test allowed-collisions-are-not-counted
  (let ((*random-state* (sb-ext:seed-random-state 5)))
    (with-kitchen-world (world)
      (let ((robot (cram-xform.robot:spawn-pr2 :pose *before-the-fridge*)))
        (is (not (null (cram-xform.robot:reachable-p
                        robot :right *in-the-fridge*
                        :allowed-collisions `((t ,cram-xform.robot:*kitchen-name* "iai_fridge_door"))))))))))

(test an-unreachable-goal-says-why
  (with-kitchen-world (world)
    (let ((robot (cram-xform.robot:spawn-pr2 :pose (base-pose 0.3d0 0.5d0))))
      (is (eq :out-of-reach
              (nth-value 1 (cram-xform.robot:reachable-p
                            robot :left (cl-tf:make-pose (cl-tf:make-3d-vector 2.5d0 0.5d0 0.9d0)
                                                         (cl-tf:make-identity-rotation)))))))))

(test a-cup-on-the-counter-can-be-grasped-from-the-front
  (let ((*random-state* (sb-ext:seed-random-state 6))
        (sink (cram-xform.robot:surface-top-height cram-xform.robot:*sink-counter-top*)))
    (with-kitchen-world (world)
      (let* ((robot (cram-xform.robot:spawn-pr2 :pose (base-pose 0.75d0 0.6d0)))
             (cup-pose (cram-xform.robot:standing-pose :cup sink 1.4d0 0.45d0))
             (cup (cram-xform.robot:spawn-object 'cup :cup cup-pose)))
        (multiple-value-bind (configurations reason)
            (cram-xform.robot:grasp-configurations robot :right :cup :front cup-pose :object cup)
          (is (null reason))
          (is (= 3 (length configurations)))
          (loop for configuration in configurations
                for goal in (cram-xform.robot:grasp-poses :cup :front cup-pose)
                do (is (< (cl-tf:pose-distance goal (cram-xform.robot:tool-frame-pose
                                                     robot :right :joint-positions configuration))
                          1d-3))))
        ;; Without leave to touch the cup, the closing gripper collides with it.
        (is (eq :collision (nth-value 1 (cram-xform.robot:grasp-configurations
                                         robot :right :cup :front cup-pose))))
        ;; Far down the counter the cup is out of reach.
        (is (eq :out-of-reach
                (nth-value 1 (cram-xform.robot:grasp-configurations
                              robot :right :cup :front
                              (cram-xform.robot:standing-pose :cup sink 1.4d0 -2.5d0)))))))))
