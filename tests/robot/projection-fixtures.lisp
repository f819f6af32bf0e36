;;;; Fixtures of the projected robot's tests: a projected run in the kitchen, and looking at what the camera sees.

(in-package #:cram-xform.robot.tests)

(defun call-with-projection (function robot-pose seed)
  "Call FUNCTION with the world in a new world holding the kitchen and the PR2
at ROBOT-POSE, inside an anonymous top-level plan running the projected robot,
*random-state* seeded with SEED.  A plan failure FUNCTION does not handle fails
the test."
  (btr:with-new-world (world)
    (robot:spawn-kitchen)
    (robot:spawn-pr2 :pose robot-pose)
    (let ((*random-state* (sb-ext:seed-random-state seed)))
      ;; A plan failure is no error, and FiveAM would not catch one.
      (handler-case (cpl:top-level
                      (robot:with-projected-robot
                        (funcall function world)))
        (cpl:plan-failure (failure)
          (fail "Unexpected plan failure: ~a" failure))))))

(defmacro with-projection ((world &key (robot-pose '(base-pose 0.3d0 0.5d0)) (seed 1)) &body body)
  "Run BODY in a projected run (see `call-with-projection') with WORLD bound to its world."
  `(call-with-projection (lambda (,world) (declare (ignorable ,world)) ,@body) ,robot-pose ,seed))

(defun current-tree ()
  "The task tree of the running top-level plan."
  (cpl:task-tree-node-root (cpl:current-task-tree-node)))

(defun go-to (x y &optional (yaw 0d0))
  "Perform a going motion to the base pose X Y YAW."
  (let ((?pose (base-pose x y yaw)))
    (exe:perform (desig:a motion (type going) (pose ?pose)))))

(defun look-at (pose)
  "Perform a looking motion at POSE."
  (let ((?pose pose))
    (exe:perform (desig:a motion (type looking) (pose ?pose)))))

(defun detect (type)
  "Perform a detecting motion for an object of TYPE; returns its result."
  (let* ((?type type)
         (?object (desig:an object (type ?type))))
    (exe:perform (desig:a motion (type detecting) (object ?object)))))

(defun camera-angle-to (point)
  "The angle between the projected robot's camera axis and the direction to POINT."
  (let* ((camera (robot:perception-camera robot:*projected-robot*))
         (local (cl-tf:transform-point (cl-tf:transform-inv (cl-tf:pose->transform (btr:camera-pose camera)))
                                       point)))
    (atan (sqrt (+ (expt (cl-tf:y local) 2) (expt (cl-tf:z local) 2))) (cl-tf:x local))))

(defun counter-pose (type x y)
  "The pose of an object of TYPE standing on the sink counter at X Y."
  (robot:standing-pose type (robot:surface-top-height robot:*sink-counter-top*) x y))
