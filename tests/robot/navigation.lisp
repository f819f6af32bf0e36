;;;; Tests of src/robot/navigation.lisp: going to base poses, and not into the furniture.

(in-package #:cram-xform.robot.tests)

(def-suite navigation :in robot :description "The navigation process module.")

(in-suite navigation)

(test going-to-a-free-pose-moves-the-base
  (with-projection (world)
    (go-to 0.5d0 0.1d0 1d0)
    (is (cl-tf:pose= (base-pose 0.5d0 0.1d0 1d0) (btr:pose robot:*projected-robot*) 1d-9 1d-9))
    (is (null (robot:robot-world-collisions robot:*projected-robot*)))))

(test going-into-the-island-fails-and-leaves-the-base
  (with-projection (world)
    (go-to 0.5d0 0.5d0)
    (let ((failure (handler-case (go-to -1d0 1.7d0)
                     (common-fail:navigation-pose-unreachable (failure) failure))))
      (is (typep failure 'common-fail:navigation-pose-unreachable))
      (is (cl-tf:pose= (base-pose -1d0 1.7d0) (common-fail:navigation-failure-pose-stamped failure)
                       1d-6 1d-6))
      (is (search "kitchen_island" (common-fail:error-description failure))))
    (is (cl-tf:pose= (base-pose 0.5d0 0.5d0) (btr:pose robot:*projected-robot*) 1d-9 1d-9))))

(test a-goal-in-the-robot-frame-is-relative-to-the-base
  (with-projection (world :robot-pose (base-pose 0.3d0 0.5d0 (/ pi 2)))
    (let ((?goal (cl-tf:make-pose-stamped "base_footprint" 0d0 (cl-tf:make-3d-vector 0.2d0 0d0 0d0)
                                          (cl-tf:make-identity-rotation))))
      (exe:perform (desig:a motion (type going) (pose ?goal)))
      (is (cl-tf:pose= (base-pose 0.3d0 0.7d0 (/ pi 2)) (btr:pose robot:*projected-robot*) 1d-6 1d-6)))))

(test a-base-goal-is-put-on-the-floor
  (with-projection (world)
    (let ((?goal (cl-tf:make-pose (cl-tf:make-3d-vector 0.5d0 0.5d0 0.3d0)
                                  (cl-tf:euler->quaternion :ax 0.2d0 :az 0.5d0))))
      (exe:perform (desig:a motion (type going) (pose ?goal)))
      (is (cl-tf:pose= (base-pose 0.5d0 0.5d0 0.5d0) (btr:pose robot:*projected-robot*) 1d-9 1d-9)))))

(defun long-box-before-the-right-gripper (world robot)
  "A 0.6 m long box in WORLD, reaching out 0.55 m before ROBOT's right tool frame."
  (btr:add-object world :box 'long-box
                  (cl-tf:make-pose (cl-tf:v+ (cl-tf:origin (robot:tool-frame-pose robot :right))
                                             (cl-tf:make-3d-vector 0.25d0 0d0 0d0))
                                   (cl-tf:make-identity-rotation))
                  :size '(0.6d0 0.05d0 0.1d0) :mass 0.2d0))

(test what-the-robot-carries-must-fit-too
  (with-projection (world :robot-pose (base-pose 0.3d0 0.5d0))
    (let* ((robot robot:*projected-robot*)
           (box (long-box-before-the-right-gripper world robot)))
      (robot:hold-object robot :right box)
      ;; The base alone fits at x 0.6; the long box held out before it
      ;; would reach into the counter.
      (is (null (robot:robot-world-collisions robot)))
      (signals common-fail:navigation-pose-unreachable (go-to 0.6d0 0.3d0))
      (is (cl-tf:pose= (base-pose 0.3d0 0.5d0) (btr:pose robot) 1d-9 1d-9)))))

(test whether-what-the-robot-carries-is-in-the-way-at-a-pose
  (with-projection (world :robot-pose (base-pose 0.3d0 0.5d0))
    (let* ((robot robot:*projected-robot*)
           (box (long-box-before-the-right-gripper world robot)))
      (is (not (robot:carried-objects-collide-at-p robot (base-pose 0.6d0 0.3d0))))
      (robot:hold-object robot :right box)
      (is (robot:carried-objects-collide-at-p robot (base-pose 0.6d0 0.3d0)))
      (is (not (robot:carried-objects-collide-at-p robot (base-pose 0.3d0 0.5d0))))
      (is (cl-tf:pose= (base-pose 0.3d0 0.5d0) (btr:pose robot) 1d-9 1d-9)))))
