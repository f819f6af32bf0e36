;;;; Where a robot is and how its joints stand: the protocol the kinematic functions read.

(in-package #:cram-xform.robot)

(defgeneric robot-base-pose (robot)
  (:documentation "The pose of ROBOT's base_footprint in the map, a cl-tf pose."))

(defgeneric robot-joint-position (robot joint-name)
  (:documentation "The position of ROBOT's joint JOINT-NAME (rad or m)."))

(defstruct (robot-state (:constructor %make-robot-state))
  "A PR2 standing somewhere: its base pose in the map and the positions of the
variables of its kinematic model."
  (base-pose (cl-tf:make-identity-pose) :type cl-tf:pose)
  (joint-positions (make-array 0 :element-type 'double-float) :type ffi:double-vector))

(setf (documentation 'robot-state-p 'function) "True for a `robot-state'."
      (documentation 'robot-state-base-pose 'function)
      "The pose of the robot state's base_footprint in the map."
      (documentation 'robot-state-joint-positions 'function)
      "The robot state's joint positions, one per variable of the PR2's kinematic model.")

(defun make-robot-state (&key (base-pose (cl-tf:make-identity-pose)) joint-positions
                           (arms :parked))
  "A PR2 robot state at BASE-POSE with the joints of JOINT-POSITIONS (an alist of
(joint-name . value)) set; the arms start parked (ARMS :parked) or at zero
(ARMS :zero) and the grippers closed, before JOINT-POSITIONS applies."
  (let* ((model (pr2-kinematic-model))
         (positions (ffi:make-joint-positions
                     model
                     (when (eq arms :parked)
                       (append (parked-arm-positions :left) (parked-arm-positions :right))))))
    (loop for (name . value) in joint-positions
          do (setf (aref positions (ffi:kinematic-variable-index model name))
                   (coerce value 'double-float)))
    (%make-robot-state :base-pose base-pose :joint-positions positions)))

(defmethod robot-base-pose ((robot robot-state))
  (robot-state-base-pose robot))

(defmethod robot-joint-position ((robot robot-state) joint-name)
  (aref (robot-state-joint-positions robot)
        (ffi:kinematic-variable-index (pr2-kinematic-model) joint-name)))

(defun robot-joint-positions (robot)
  "ROBOT's positions of all variables of the PR2's kinematic model, a fresh double-vector."
  (let* ((model (pr2-kinematic-model))
         (names (ffi:kinematic-model-variable-names model))
         (positions (make-array (length names) :element-type 'double-float)))
    (dotimes (i (length names) positions)
      (setf (aref positions i) (coerce (robot-joint-position robot (svref names i)) 'double-float)))))
