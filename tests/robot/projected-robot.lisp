;;;; Tests of src/robot/projected-robot.lisp: running a body against the projection.

(in-package #:cram-xform.robot.tests)

(def-suite projected-robot :in robot :description "with-projected-robot.")

(in-suite projected-robot)

(test the-projected-robot-is-the-world-s-pr2-and-its-clock-runs
  (btr:with-new-world (world)
    (robot:spawn-kitchen)
    (let ((pr2 (robot:spawn-pr2 :pose (base-pose 0.3d0 0.5d0))))
      (robot:with-projected-robot
        (is (eq pr2 robot:*projected-robot*))
        (is (equal robot:*projection-process-modules* robot:*running-process-modules*))
        (is (= 0d0 (cpl:projection-time)))
        (go-to 0.8d0 0.5d0)
        (is (< 0d0 (cpl:projection-time)))
        ;; A nested projection keeps the clock.
        (let ((time (cpl:projection-time)))
          (robot:with-simulated-robot
            (is (= time (cpl:projection-time))))))
      (is (null robot:*projected-robot*))
      (is (= 0d0 (cpl:projection-time))))))

(test a-projection-needs-a-world-with-the-robot
  (let ((btr:*current-bullet-world* nil))
    (signals error (robot:with-projected-robot t)))
  (btr:with-new-world (world)
    (robot:spawn-kitchen)
    (signals error (robot:with-projected-robot t))))
