;;;; Tests of the base collision validator: base poses in collision are rejected, the robot stays where it was.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(defun base-pose (x y &optional (yaw 0))
  "The base pose at X Y on the floor turned by YAW."
  (cl-tf:make-pose-stamped "map" 0 (cl-tf:make-3d-vector x y 0) (cl-tf:euler->quaternion :az yaw)))

(test base-poses-where-the-robot-collides-are-rejected
  (with-kitchen-world (world :robot t)
    (let ((location (desig:a location (reachable-for pr2) (location (desig:a location (pose (base-pose 1.5 0.3)))))))
      (is (eq :reject (desig:base-collision-validator location (base-pose 1.2 0.3))))
      (is (eq :reject (desig:base-collision-validator location (base-pose -0.8 1.5))))
      (is (eq :unknown (desig:base-collision-validator location (base-pose 0.3 0.3))))
      (is (cl-tf:pose= (cl-tf:make-identity-pose) (btr:pose (btr:object world :pr2)))))))

(test the-validator-leaves-other-locations-and-robotless-worlds-alone
  (with-kitchen-world (world :robot t)
    (is (eq :unknown (desig:base-collision-validator (desig:a location (on "CounterTop"))
                                                     (base-pose 1.2 0.3)))))
  (with-kitchen-world (world)
    (is (eq :unknown (desig:base-collision-validator
                      (desig:a location (visible-for pr2) (location (desig:a location (pose (base-pose 1 1)))))
                      (base-pose 1.2 0.3))))))

(test the-robot-to-check-is-the-one-named-by-robot-name
  (with-kitchen-world (world :robot t)
    (let ((desig:*robot-name* :another-robot)
          (location (desig:a location (reachable-for pr2) (location (desig:a location (pose (base-pose 1.5 0.3)))))))
      (is (eq :unknown (desig:base-collision-validator location (base-pose 1.2 0.3)))))))

(test the-validator-is-registered-for-base-pose-locations
  (is (member 'desig:base-collision-validator (desig:location-validators))))
