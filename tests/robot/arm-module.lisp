;;;; Tests of src/robot/arm-module.lisp: moving tool frames through IK with collision checks, and arm joints.

(in-package #:cram-xform.robot.tests)

(def-suite arm-module :in robot :description "The arms process module.")

(in-suite arm-module)

(defparameter *above-the-counter*
  (cl-tf:make-pose (cl-tf:make-3d-vector 1.3d0 0.45d0 1.0d0) (cl-tf:make-identity-rotation))
  "A tool pose above the sink counter, reachable from 0.75 0.6.")

(test moving-tcp-puts-the-tool-at-its-goal
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0))
    (let ((?goal *above-the-counter*))
      (exe:perform (desig:a motion (type moving-tcp) (right-pose ?goal)))
      (is (< (cl-tf:pose-distance ?goal (robot:tool-frame-pose robot:*projected-robot* :right)) 1d-3))
      (is (null (robot:robot-world-collisions robot:*projected-robot*))))))

(test both-arms-move-at-once
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0))
    (let ((?left (cl-tf:make-pose (cl-tf:make-3d-vector 1.2d0 0.85d0 1.05d0) (cl-tf:make-identity-rotation)))
          (?right (cl-tf:make-pose (cl-tf:make-3d-vector 1.2d0 0.35d0 1.05d0) (cl-tf:make-identity-rotation))))
      (exe:perform (desig:a motion (type moving-tcp) (left-pose ?left) (right-pose ?right)))
      (is (< (cl-tf:pose-distance ?left (robot:tool-frame-pose robot:*projected-robot* :left)) 1d-3))
      (is (< (cl-tf:pose-distance ?right (robot:tool-frame-pose robot:*projected-robot* :right)) 1d-3))
      (let ((record (first (robot:task-tree-motion-records (current-tree)))))
        (is (cl-tf:pose= ?left (robot:motion-record-property record :left-goal-pose) 1d-9 1d-9))
        (is (cl-tf:pose= ?right (robot:motion-record-property record :right-goal-pose) 1d-9 1d-9))))))

(test moving-tcp-starts-from-the-configuration-a-check-found
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0) :seed 21)
    (let* ((robot robot:*projected-robot*)
           (?goal *above-the-counter*)
           ;; Found from another start than the arm's own: another elbow than
           ;; a solve from the parked arm finds.
           (?checked (loop repeat 10
                           thereis (robot:reachable-p robot :right ?goal
                                                      :seed (robot::random-arm-seed :right)
                                                      :torso :search))))
      (is-true ?checked)
      (exe:perform (desig:a motion (type moving-tcp) (right-pose ?goal) (right-configuration ?checked)))
      (is (< (cl-tf:pose-distance ?goal (robot:tool-frame-pose robot :right)) 1d-3))
      (loop for (joint . value) in ?checked
            do (is (< (abs (- value (btr:joint-state robot joint))) 1d-6)
                   "~a is at ~,4f, not at ~,4f as the check found" joint (btr:joint-state robot joint) value)))))

(test moving-tcp-to-an-unreachable-pose-signals-ik-failure
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0))
    (let ((?far (cl-tf:make-pose (cl-tf:make-3d-vector 2.5d0 0.5d0 0.9d0) (cl-tf:make-identity-rotation)))
          (?in-the-counter (cl-tf:make-pose (cl-tf:make-3d-vector 1.3d0 0.45d0 0.8d0)
                                            (cl-tf:euler->quaternion :ay (/ pi 2))))
          (joints (btr:joint-states robot:*projected-robot*)))
      (let ((failure (handler-case (exe:perform (desig:a motion (type moving-tcp) (left-pose ?far)))
                       (common-fail:ik-failure (failure) failure))))
        (is (typep failure 'common-fail:ik-failure))
        (is (cl-tf:pose= ?far (common-fail:ik-failure-pose failure) 1d-9 1d-9)))
      ;; Reachable, but only through the counter top.
      (signals common-fail:ik-failure
        (exe:perform (desig:a motion (type moving-tcp) (right-pose ?in-the-counter))))
      (is (equal joints (btr:joint-states robot:*projected-robot*)))
      (is (= 2 (length (robot:task-tree-motion-records (current-tree) :succeeded nil)))))))

(test allowed-hand-collisions-let-the-gripper-touch-the-object
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0))
    (let* ((box (btr:add-object world :box 'block (cl-tf:make-pose (cl-tf:make-3d-vector 1.32d0 0.45d0 1.0d0)
                                                                   (cl-tf:make-identity-rotation))
                                :size '(0.06d0 0.06d0 0.06d0)))
           (?goal *above-the-counter*)
           (?box box))
      (signals common-fail:ik-failure
        (exe:perform (desig:a motion (type moving-tcp) (right-pose ?goal))))
      (exe:perform (desig:a motion (type moving-tcp) (right-pose ?goal)
                            (collision-mode allow-hand) (collision-object ?box)))
      (is (< (cl-tf:pose-distance ?goal (robot:tool-frame-pose robot:*projected-robot* :right)) 1d-3))
      (signals common-fail:designator-error
        (exe:perform (desig:a motion (type moving-tcp) (right-pose ?goal) (collision-mode sometimes)))))))

(test a-held-cup-may-not-be-moved-into-the-counter-unless-it-is-the-object-being-put-down
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0) :seed 6)
    (let* ((cup (robot:spawn-object :cup :cup (counter-pose :cup 1.4d0 0.45d0)))
           (?cup cup)
           (grasp (second (robot:grasp-poses :cup :front (btr:pose cup))))
           ;; The tool 3 cm lower: the cup's bottom in the counter, the fingers above it.
           (?sunk (cl-tf:make-pose (cl-tf:v- (cl-tf:origin grasp) (cl-tf:make-3d-vector 0 0 0.03d0))
                                   (cl-tf:orientation grasp))))
      (pick-up :right :cup cup)
      (is (eq cup (robot:gripper-object robot:*projected-robot* :right)))
      (let ((lifted (robot:tool-frame-pose robot:*projected-robot* :right)))
        (signals common-fail:ik-failure
          (exe:perform (desig:a motion (type moving-tcp) (right-pose ?sunk) (collision-mode avoid-all))))
        (is (cl-tf:pose= lifted (robot:tool-frame-pose robot:*projected-robot* :right) 1d-9 1d-9)))
      (exe:perform (desig:a motion (type moving-tcp) (right-pose ?sunk)
                            (collision-mode allow-hand) (collision-object ?cup)))
      (is (< (cl-tf:pose-distance ?sunk (robot:tool-frame-pose robot:*projected-robot* :right)) 1d-3)))))

(test parking-and-setting-arm-joints
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0))
    (let ((robot robot:*projected-robot*)
          (?goal *above-the-counter*))
      (exe:perform (desig:a motion (type moving-tcp) (right-pose ?goal)))
      (exe:perform (desig:a motion (type moving-arm-joints) (right-joint-states :park)))
      (is (equal (robot:parked-arm-positions :right) (robot:arm-joint-positions robot :right)))
      (let* ((values '(-1.712d0 -0.256d0 -1.463d0 -2.12d0 1.766d0 -0.5d0 0.051d0))
             (?values values))
        (exe:perform (desig:a motion (type moving-arm-joints) (right-joint-states ?values)))
        (is (equal values (mapcar #'cdr (robot:arm-joint-positions robot :right)))))
      (signals error
        (exe:perform (desig:a motion (type moving-arm-joints)
                              (left-joint-states (("r_elbow_flex_joint" . 0d0))))))
      (signals common-fail:designator-error (exe:perform (desig:a motion (type moving-arm-joints)))))))

(test joints-that-would-hit-the-counter-are-not-set
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0))
    (let ((?reaching-down '(0d0 0.3d0 0d0 0d0 0d0 0d0 0d0))
          (before (robot:arm-joint-positions robot:*projected-robot* :right)))
      (signals common-fail:manipulation-goal-not-reached
        (exe:perform (desig:a motion (type moving-arm-joints) (right-joint-states ?reaching-down))))
      (is (equal before (robot:arm-joint-positions robot:*projected-robot* :right))))))
