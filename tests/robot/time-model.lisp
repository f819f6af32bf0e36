;;;; Tests of src/robot/time-model.lisp: how long motions take in projection.

(in-package #:cram-xform.robot.tests)

(def-suite time-model :in robot :description "The time model of motions.")

(in-suite time-model)

(test driving-farther-or-turning-more-takes-longer
  (let ((start (base-pose 0d0 0d0)))
    (is (< (robot:base-motion-duration start (base-pose 1d0 0d0))
           (robot:base-motion-duration start (base-pose 2d0 0d0))))
    (is (< (robot:base-motion-duration start start)
           (robot:base-motion-duration start (base-pose 0d0 0d0 1d0))))
    ;; The base is holonomic: a small turn on the way costs nothing extra.
    (is (= (robot:base-motion-duration start (base-pose 2d0 0d0))
           (robot:base-motion-duration start (base-pose 2d0 0d0 0.1d0))))
    ;; Turning by 2 pi - 0.1 is turning by 0.1 the other way.
    (is (= (robot:base-motion-duration start (base-pose 0d0 0d0 0.1d0))
           (robot:base-motion-duration start (base-pose 0d0 0d0 (- (* 2 pi) 0.1d0)))))))

(test every-motion-takes-its-setup-time
  (is (= robot:*motion-setup-time* (robot:base-motion-duration (base-pose 1d0 1d0) (base-pose 1d0 1d0))))
  (is (= robot:*motion-setup-time* (robot:arm-motion-duration 0d0 0d0)))
  (is (< robot:*motion-setup-time* (robot:gripper-motion-duration)))
  (is (< robot:*motion-setup-time* (robot:perception-duration))))

(test an-arm-motion-is-as-slow-as-its-slowest-part
  (is (< (robot:arm-motion-duration 0.1d0 0d0) (robot:arm-motion-duration 0.5d0 0d0)))
  (is (< (robot:arm-motion-duration 0.1d0 0d0) (robot:arm-motion-duration 0.1d0 3d0)))
  ;; The torso is slow: lifting it 10 cm outlasts a long reach.
  (is (< (robot:arm-motion-duration 0.5d0 1d0) (robot:arm-motion-duration 0.5d0 1d0 0.1d0))))

(test continuous-joints-turn-the-short-way
  (is (= 0d0 (robot::joint-distance '(("r_forearm_roll_joint" . 0d0))
                                    `(("r_forearm_roll_joint" . ,(* 2 pi))))))
  (is (< (abs (- 0.5d0 (robot::joint-distance '(("r_elbow_flex_joint" . -1d0) ("r_forearm_roll_joint" . 0d0))
                                              '(("r_elbow_flex_joint" . -0.5d0)
                                                ("r_forearm_roll_joint" . 6.2d0)))))
         1d-9)))
