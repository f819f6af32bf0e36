;;;; The torso process module: lifting or lowering the torso, if the robot stays clear of the world.

(in-package #:cram-xform.robot)

(def-process-module torso (move-torso)
  "Carries out moving-torso motions: sets the torso joint.")

(defun move-torso (height)
  "Set the projected robot's torso to HEIGHT (m, within its limits) when the
robot and what it carries collide with nothing there; else leave it and fail
with manipulation-goal-not-reached."
  (let ((robot (projected-robot))
        (designator (motion-context-designator (current-motion))))
    (unless (realp height)
      (cpl:fail 'common-fail:designator-error
                :designator designator
                :description (format nil "The torso height ~s is not a number" height)))
    (multiple-value-bind (lower upper) (torso-limits)
      (let ((start (btr:joint-state robot *torso-joint*))
            (height (coerce height 'double-float)))
        (unless (<= lower height upper)
          (motion-failed 'common-fail:manipulation-goal-not-reached
                         :properties (list :torso-goal height)
                         :description (format nil "The torso height ~,3f m is outside its range ~,3f to ~,3f m"
                                              height lower upper)))
        (setf (btr:joint-state robot *torso-joint*) height)
        (let ((collisions (robot-world-collisions robot)))
          (when collisions
            (setf (btr:joint-state robot *torso-joint*) start)
            (motion-failed 'common-fail:manipulation-goal-not-reached
                           :properties (list :torso-goal height)
                           :description (format nil "With the torso at ~,3f m the robot collides with ~{~a~^, ~}"
                                                height collisions))))
        (motion-done (torso-motion-duration start height) :torso-start start :torso-goal height)))))
