;;;; Tests of src/robot/arms.lisp: the PR2's tool frames where the URDF puts them.

(in-package #:cram-xform.robot.tests)

(def-suite arms :in robot :description "The PR2's arms, tool frames and parked pose.")

(in-suite arms)

(defun close-to-p (expected actual &optional (tolerance 1d-6))
  "True when the lists of numbers EXPECTED and ACTUAL agree within TOLERANCE."
  (every (lambda (e a) (< (abs (- e a)) tolerance)) expected actual))

(defun pose-numbers (pose)
  "POSE as the list x y z qx qy qz qw, with the quaternion's w made non-negative."
  (let ((numbers (cl-tf:pose->list pose)))
    (if (minusp (seventh numbers))
        (append (subseq numbers 0 3) (mapcar #'- (subseq numbers 3)))
        numbers)))

(test the-tool-frames-at-the-zero-configuration
  ;; Straight arms along x: from the floor 0.051 (base) + 0.739675 (torso) up;
  ;; from the torso, -0.05 + 0.1 (shoulder lift) + 0.4 + 0.321 + 0.18 forward,
  ;; 0.188 to the side.
  (let ((robot (cram-xform.robot:make-robot-state :arms :zero)))
    (is (close-to-p '(0.951d0 0.188d0 0.790675d0 0 0 0 1)
                    (pose-numbers (cram-xform.robot:tool-frame-pose robot :left))))
    (is (close-to-p '(0.951d0 -0.188d0 0.790675d0 0 0 0 1)
                    (pose-numbers (cram-xform.robot:tool-frame-pose robot :right))))))

(test the-tool-frames-at-the-parked-pose
  ;; The product, joint by joint, of the URDF's translations and the rotations
  ;; Rz(pan) Ry(lift) Rx(roll) Ry(elbow) Rx(forearm roll) Ry(wrist flex) Rx(wrist
  ;; roll), worked out separately from the kinematics code.
  (let ((robot (cram-xform.robot:make-robot-state)))
    (is (close-to-p '(0.334583d0 0.457288d0 0.918144d0 0.009979d0 -0.049784d0 -0.216854d0 0.974883d0)
                    (pose-numbers (cram-xform.robot:tool-frame-pose robot :left))))
    (is (close-to-p '(0.339022d0 -0.466949d0 0.882773d0 -0.010798d0 -0.015789d0 0.208931d0 0.977743d0)
                    (pose-numbers (cram-xform.robot:tool-frame-pose robot :right))))))

(test the-torso-lifts-the-tool-frames-and-the-camera
  (let ((down (cram-xform.robot:make-robot-state :arms :zero))
        (up (cram-xform.robot:make-robot-state :arms :zero
                                               :joint-positions '(("torso_lift_joint" . 0.33d0)))))
    (is (close-to-p '(0.951d0 0.188d0 1.120675d0)
                    (pose-numbers (cram-xform.robot:tool-frame-pose up :left))))
    ;; The camera: 1.287 m up with the torso down, 1.617 m with it up.
    (is (close-to-p '(0.06913d0 0.03d0 1.286725d0 -0.5d0 0.5d0 -0.5d0 0.5d0)
                    (pose-numbers (cram-xform.robot:robot-link-pose
                                   down cram-xform.robot:*camera-frame*))))
    (is (close-to-p '(0.06913d0 0.03d0 1.616725d0)
                    (pose-numbers (cram-xform.robot:robot-link-pose
                                   up cram-xform.robot:*camera-frame*))))))

(test the-base-pose-carries-the-tool-frames
  (let* ((base (cl-tf:make-pose (cl-tf:make-3d-vector 1d0 2d0 0d0)
                                (cl-tf:axis-angle->quaternion (cl-tf:make-3d-vector 0 0 1) (/ pi 2))))
         (robot (cram-xform.robot:make-robot-state :base-pose base :arms :zero)))
    ;; Turned 90 degrees: the arm points along y.
    (is (close-to-p '(0.812d0 2.951d0 0.790675d0)
                    (pose-numbers (cram-xform.robot:tool-frame-pose robot :left))))))

(test arms-name-their-joints-and-links
  (is (equal '("r_shoulder_pan_joint" "r_shoulder_lift_joint" "r_upper_arm_roll_joint"
               "r_elbow_flex_joint" "r_forearm_roll_joint" "r_wrist_flex_joint" "r_wrist_roll_joint")
             (cram-xform.robot:arm-joint-names :right)))
  (is (string= "l_gripper_tool_frame" (cram-xform.robot:tool-frame :left)))
  (is (string= "l_gripper_joint" (cram-xform.robot:gripper-joint :left)))
  (is (member "r_gripper_r_finger_tip_link" (cram-xform.robot:gripper-links :right) :test #'string=))
  (signals error (cram-xform.robot:tool-frame :middle)))

(test the-gripper-opening-drives-the-fingers
  (let* ((model (cram-xform.robot:pr2-kinematic-model))
         (positions (cram-xform.ffi:make-joint-positions
                     model (list (cons (cram-xform.robot:gripper-joint :left)
                                       cram-xform.robot:*gripper-open-position*))))
         (joints (cram-xform.ffi:all-joint-positions model positions))
         (finger (cram-xform.ffi:urdf-joint-index
                  (cram-xform.ffi:find-urdf-joint (cram-xform.robot:pr2-description)
                                                  "l_gripper_l_finger_joint"))))
    ;; Fully open is 0.548 rad at the fingers.
    (is (< (abs (- 0.548d0 (aref joints finger))) 1d-3))))
