;;;; Tests of src/plans/robot-knowledge.lisp: the robot, its free arms, what each gripper holds.

(in-package #:cram-xform.plans.tests)

(def-suite robot-knowledge :in plans :description "What the plans know of the robot.")

(in-suite robot-knowledge)

(test the-plans-find-the-robot-by-its-name-and-know-its-grippers-are-free
  (with-plan-world (:counter)
    (is (eq (the-robot) (pp-plans:plan-robot)))
    (is (equal '(:right :left) (pp-plans:free-arms)))
    (is (null (pp-plans:held-object :left)))
    (is (pp-plans:arms-parked-p))))

(test a-held-object-is-known-by-its-gripper-and-takes-that-arm
  (with-plan-world (:counter)
    (let ((cup (world-object :cup-1))
          (?cup (desig:an object (type cup) (name :cup-1))))
      (cram-xform.robot:hold-object (the-robot) :left cup)
      (is (eq cup (pp-plans:held-object :left)))
      (is (equal '(:right) (pp-plans:free-arms)))
      (is-true (eq :left (pp-plans:object-arm ?cup)))
      (is-true (eq cup (pp-plans:object-world-object ?cup)))
      (is (null (pp-plans:object-arm (desig:an object (type milk) (name :milk-1))))))))

(test without-a-robot-of-that-name-the-plans-say-so
  (with-plan-world (:counter)
    (let ((desig:*robot-name* :no-such-robot))
      (signals error (pp-plans:plan-robot)))))

(test the-next-location-solution-is-nil-when-there-is-none
  (let ((?pose (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:make-3d-vector 1 1 0) (cl-tf:make-identity-rotation))))
    (is-true (null (pp-plans:next-location-solution (desig:a location (pose ?pose)))))))
