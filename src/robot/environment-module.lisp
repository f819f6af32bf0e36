;;;; The environment manipulation process module: moving a joint of the kitchen (a door, a drawer).

(in-package #:cram-xform.robot)

;;; The thesis has no kinematics for opening containers; the projected robot
;;; moves the container's joint directly, so that the task tree still holds
;;; a motion saying how far the door turned or the drawer slid.

(def-process-module environment-manipulation (move-environment-joint)
  "Carries out moving-environment-joint motions: sets a joint of an environment object.")

(defparameter *environment-joint-speed* 0.5d0
  "How fast the robot moves a door (rad/s) or a drawer (m/s).")

(defun move-environment-joint (object joint value)
  "Set the joint JOINT of the URDF object OBJECT (a name) of the projected
robot's world to VALUE (within its limits); fails with
manipulation-goal-not-reached, leaving it, when the robot or what it carries
would then collide with it."
  (let* ((robot (projected-robot))
         (environment (btr:find-object object (btr:world robot))))
    (unless (typep environment 'btr:robot-object)
      (error "~s is no URDF object whose joints could move." object))
    (unless (realp value)
      (error "The joint value ~s for ~s of ~s is not a number." value joint object))
    (multiple-value-bind (lower upper) (btr:joint-limits environment joint)
      (when (and lower (not (<= lower value upper)))
        (error "The value ~s is outside the limits ~s to ~s of the joint ~s of ~s."
               value lower upper joint object)))
    (let ((start (btr:joint-state environment joint))
          (value (coerce value 'double-float)))
      (setf (btr:joint-state environment joint) value)
      (let ((collisions (robot-world-collisions robot)))
        (when collisions
          (setf (btr:joint-state environment joint) start)
          (motion-failed 'common-fail:manipulation-goal-not-reached
                         :properties (list :object object :joint joint :joint-goal value)
                         :description (format nil "With ~a of ~a at ~,3f the robot collides with ~{~a~^, ~}"
                                              joint object value collisions))))
      (motion-done (+ *motion-setup-time* (/ (abs (- value start)) *environment-joint-speed*))
                   :object object :joint joint :joint-start start :joint-goal value))))
