;;;; The PR2's arms, grippers, torso and head: joint and link names, chains, poses it knows.

(in-package #:cram-xform.robot)

(defparameter *arms* '(:left :right)
  "The PR2's arms.")

(defparameter *torso-joint* "torso_lift_joint"
  "The prismatic joint lifting the PR2's torso, 0 to 0.33 m.")

(defparameter *arm-base-link* "torso_lift_link"
  "The link both arm chains start at: their IK goals are solved in its frame.")

(defparameter *robot-base-link* "base_footprint"
  "The PR2's root link, on the floor under the base's centre; the robot's base
pose is this link's pose in the map.")

(defparameter *camera-frame* "wide_stereo_optical_frame"
  "The head camera perception renders from (z along the view, x right, y down).")

(defparameter *head-pan-joint* "head_pan_joint" "The head's pan joint (about z).")
(defparameter *head-tilt-joint* "head_tilt_joint" "The head's tilt joint (about y, down positive).")

(defparameter *gripper-open-position* 0.09d0
  "The opening of a fully open gripper in metres (the *_gripper_joint position;
the fingers are then at 0.548 rad).")

(defparameter *gripper-closed-position* 0d0
  "The opening of a closed, empty gripper.")

(defun check-arm (arm)
  "Signal an error naming ARM unless it is :left or :right."
  (unless (member arm *arms*)
    (error "~s is no arm of the PR2; the arms are ~{~s~^ and ~}." arm *arms*)))

(defun arm-prefix (arm)
  "The prefix of ARM's joint and link names: \"l_\" or \"r_\"."
  (check-arm arm)
  (if (eq arm :left) "l_" "r_"))

(defun arm-name (arm suffix)
  "The name of ARM's joint or link SUFFIX, such as \"l_elbow_flex_joint\"."
  (concatenate 'string (arm-prefix arm) suffix))

(defparameter *arm-joint-suffixes*
  '("shoulder_pan_joint" "shoulder_lift_joint" "upper_arm_roll_joint" "elbow_flex_joint"
    "forearm_roll_joint" "wrist_flex_joint" "wrist_roll_joint")
  "The seven arm joints of either arm, from the shoulder out, without their prefix.")

(defun arm-joint-names (arm)
  "The names of ARM's seven joints, from the shoulder to the wrist."
  (mapcar (lambda (suffix) (arm-name arm suffix)) *arm-joint-suffixes*))

(defun tool-frame (arm)
  "The link between ARM's finger tips that grasps are planned for."
  (arm-name arm "gripper_tool_frame"))

(defun gripper-joint (arm)
  "ARM's gripper joint: its position is the opening between the finger tips."
  (arm-name arm "gripper_joint"))

(defun gripper-links (arm)
  "The links of ARM's gripper: the palm, the fingers and the finger tips, the
links allowed to touch an object it holds."
  (mapcar (lambda (suffix) (arm-name arm suffix))
          '("gripper_palm_link" "gripper_l_finger_link" "gripper_r_finger_link"
            "gripper_l_finger_tip_link" "gripper_r_finger_tip_link")))

(defun arm-links (arm)
  "The links of ARM that move with its joints, from the shoulder to the finger tips."
  (append (mapcar (lambda (suffix) (arm-name arm suffix))
                  '("shoulder_pan_link" "shoulder_lift_link" "upper_arm_roll_link"
                    "upper_arm_link" "elbow_flex_link" "forearm_roll_link" "forearm_link"
                    "wrist_flex_link" "wrist_roll_link"))
          (gripper-links arm)
          (list (tool-frame arm))))

(defparameter *parked-arm-positions*
  '((:left 1.712d0 -0.264d0 1.38d0 -2.12d0 16.996d0 -0.073d0 0d0)
    (:right -1.712d0 -0.256d0 -1.463d0 -2.12d0 1.766d0 -0.07d0 0.051d0))
  "The PR2's parked arm configuration (arm joint values from the shoulder out);
forearm_roll is continuous, so the left arm's 16.996 rad is a legal value.")

(defun parked-arm-positions (arm)
  "ARM's parked joint values as an alist (joint-name . value), shoulder first."
  (mapcar #'cons (arm-joint-names arm) (rest (assoc arm *parked-arm-positions*))))

(defun arm-chain (arm)
  "The kinematic chain of ARM from the torso to its tool frame."
  (ffi:kinematic-chain (pr2-kinematic-model) *arm-base-link* (tool-frame arm)))

(defun torso-chain ()
  "The kinematic chain from the base footprint to the torso (one variable: the torso)."
  (ffi:kinematic-chain (pr2-kinematic-model) *robot-base-link* *arm-base-link*))

(defun torso-limits ()
  "The torso joint's lower and upper limits, as two values."
  (let* ((model (pr2-kinematic-model))
         (index (ffi:kinematic-variable-index model *torso-joint*)))
    (values (aref (ffi:kinematic-model-lower-limits model) index)
            (aref (ffi:kinematic-model-upper-limits model) index))))
