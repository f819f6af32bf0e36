;;;; Tests of src/robot/inverse-kinematics.lisp: the PR2's arm IK in the map frame.

(in-package #:cram-xform.robot.tests)

(def-suite inverse-kinematics :in robot :description "IK of the PR2's arms.")

(in-suite inverse-kinematics)

(defun random-arm-configuration (arm)
  "Random values within the limits for ARM's joints, as an alist; continuous
joints anywhere in -pi..pi."
  (let ((model (cram-xform.robot:pr2-kinematic-model)))
    (mapcar (lambda (name)
              (let* ((index (cram-xform.ffi:kinematic-variable-index model name))
                     (continuous (= 1 (sbit (cram-xform.ffi:kinematic-model-continuous model) index)))
                     (lower (if continuous (- pi) (aref (cram-xform.ffi:kinematic-model-lower-limits model) index)))
                     (upper (if continuous pi (aref (cram-xform.ffi:kinematic-model-upper-limits model) index))))
                (cons name (+ lower (random (- upper lower))))))
            (cram-xform.robot:arm-joint-names arm))))

(defun pose-errors (goal actual)
  "The position (m) and orientation (rad) errors of the pose ACTUAL from GOAL."
  (values (cl-tf:pose-distance goal actual)
          (cl-tf:angle-between-quaternions (cl-tf:orientation goal) (cl-tf:orientation actual))))

(test ik-solves-random-reachable-goals
  (let* ((*random-state* (sb-ext:seed-random-state 20240601))
         (robot (cram-xform.robot:make-robot-state
                 :base-pose (cl-tf:make-pose (cl-tf:make-3d-vector 0.5d0 -0.3d0 0d0)
                                             (cl-tf:axis-angle->quaternion
                                              (cl-tf:make-3d-vector 0 0 1) 0.7d0))))
         (goals 1000)
         (good 0))
    (dotimes (i goals)
      (let* ((arm (if (evenp i) :left :right))
             (goal (cram-xform.robot:tool-frame-pose
                    robot arm :joint-positions (random-arm-configuration arm)))
             (solution (cram-xform.robot:ik robot arm goal)))
        (when solution
          (multiple-value-bind (position-error orientation-error)
              (pose-errors goal (cram-xform.robot:tool-frame-pose robot arm :joint-positions solution))
            (when (and (< position-error 1d-3) (< orientation-error 1d-3))
              (incf good))))))
    (is (>= good (* 0.995 goals)) "~d of ~d goals solved within 1 mm and 1 mrad" good goals)))

(test ik-solutions-stay-within-the-joint-limits
  (let* ((*random-state* (sb-ext:seed-random-state 7))
         (robot (cram-xform.robot:make-robot-state))
         (model (cram-xform.robot:pr2-kinematic-model)))
    (dotimes (i 50)
      (let ((solution (cram-xform.robot:ik robot :right
                                           (cram-xform.robot:tool-frame-pose
                                            robot :right :joint-positions (random-arm-configuration :right)))))
        (loop for (name . value) in solution
              for index = (cram-xform.ffi:kinematic-variable-index model name)
              do (is (<= (aref (cram-xform.ffi:kinematic-model-lower-limits model) index)
                         value
                         (aref (cram-xform.ffi:kinematic-model-upper-limits model) index))))))))

(test a-goal-2-m-away-is-out-of-reach
  (let ((robot (cram-xform.robot:make-robot-state)))
    (multiple-value-bind (solution reason)
        (cram-xform.robot:ik robot :left
                             (cl-tf:make-pose (cl-tf:make-3d-vector 2d0 0.19d0 0.8d0)
                                              (cl-tf:make-identity-rotation)))
      (is (null solution))
      (is (eq :out-of-reach reason)))))

(test a-high-goal-needs-the-torso-up
  ;; 1.45 m up, straight ahead: beyond the arm with the torso down, within it
  ;; with the torso lifted.
  (let ((robot (cram-xform.robot:make-robot-state))
        (goal (cl-tf:make-pose (cl-tf:make-3d-vector 0.75d0 -0.188d0 1.45d0)
                               (cl-tf:make-identity-rotation))))
    (is (null (cram-xform.robot:ik robot :right goal)))
    (let ((solution (cram-xform.robot:ik robot :right goal :torso :search)))
      (is (not (null solution)))
      (is (> (cdr (assoc "torso_lift_joint" solution :test #'string=)) 0.1d0))
      (is (< (cl-tf:pose-distance goal (cram-xform.robot:tool-frame-pose robot :right
                                                                           :joint-positions solution))
             1d-3)))))

(test goals-may-be-given-in-a-frame-of-the-robot
  (let* ((robot (cram-xform.robot:make-robot-state
                 :base-pose (cl-tf:make-pose (cl-tf:make-3d-vector 1d0 1d0 0d0)
                                             (cl-tf:make-identity-rotation))))
         (goal (cl-tf:make-pose-stamped "base_footprint" 0d0 (cl-tf:make-3d-vector 0.6d0 -0.2d0 0.9d0)
                                        (cl-tf:make-identity-rotation)))
         (solution (cram-xform.robot:ik robot :right goal)))
    (is (not (null solution)))
    (is (< (cl-tf:v-dist (cl-tf:make-3d-vector 1.6d0 0.8d0 0.9d0)
                         (cl-tf:origin (cram-xform.robot:tool-frame-pose robot :right
                                                                         :joint-positions solution)))
           1d-3))
    (signals error (cram-xform.robot:ik robot :right
                                        (cl-tf:make-pose-stamped "no_such_frame" 0d0
                                                                 (cl-tf:make-3d-vector 0 0 0)
                                                                 (cl-tf:make-identity-rotation))))))

(test ik-draws-its-restarts-from-the-random-state
  (let ((robot (cram-xform.robot:make-robot-state))
        (goal (cl-tf:make-pose (cl-tf:make-3d-vector 0.55d0 -0.45d0 0.75d0)
                               (cl-tf:euler->quaternion :ay (/ pi 2)))))
    (flet ((solve (seed)
             (let ((*random-state* (sb-ext:seed-random-state seed)))
               (cram-xform.robot:ik robot :right goal :seed '(0 0 0 0 0 0 0)))))
      (is (equalp (solve 11) (solve 11))))))
