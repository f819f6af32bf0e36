;;;; Tests of src/robot/location-validators.lisp: base poses from which the robot reaches or sees its target.

(in-package #:cram-xform.robot.tests)

(def-suite location-validators :in robot :description "The reachable-for and visible-for validators.")

(in-suite location-validators)

(defun first-solutions (designator count)
  "The first COUNT solutions of the location DESIGNATOR (fewer if it has fewer)."
  (loop for current = designator then (desig:next-solution current)
        repeat count
        while current
        collect (desig:reference current)))

(defun reaches-p (robot object type)
  "True when an arm of ROBOT, standing where it stands, reaches OBJECT of TYPE at one of its grasps."
  (some (lambda (arm)
          (some (lambda (grasp)
                  (robot:reachable-p robot arm (second (robot:grasp-poses type grasp (btr:pose object)))
                                     :torso :search
                                     :allowed-collisions (robot:gripper-allowed-collisions arm object)))
                (robot:object-type-grasps type)))
        robot:*arms*))

(defparameter *fridge-inside*
  (cl-tf:make-pose (cl-tf:make-3d-vector 1.45d0 -0.95d0 0.86d0) (cl-tf:make-identity-rotation))
  "A point inside the fridge, above its middle shelf.")

(test reachable-for-poses-let-ik-reach-the-object
  (with-projection (world :robot-pose (base-pose 0d0 0.5d0) :seed 11)
    (let* ((cup (robot:spawn-object :cup :cup (counter-pose :cup 1.4d0 0.45d0)))
           (?cup (desig:an object (type cup) (name cup)))
           (poses (first-solutions (desig:a location (reachable-for pr2) (object ?cup)) 4))
           (robot robot:*projected-robot*))
      (is (= 4 (length poses)))
      (dolist (pose poses)
        (setf (btr:pose robot) pose)
        (is (reaches-p robot cup :cup) "Nothing reaches the cup from ~a" pose)))))

(test reachable-for-rejects-poses-out-of-reach
  (with-projection (world :robot-pose (base-pose 0d0 0.5d0))
    (robot:spawn-object :cup :cup (counter-pose :cup 1.4d0 0.45d0))
    (let* ((?cup (desig:an object (type cup) (name cup)))
           (designator (desig:a location (reachable-for pr2) (object ?cup))))
      (is (eq :reject (robot:reachable-for-validator designator (base-pose 0.2d0 0.45d0))))
      (is (eq :accept (robot:reachable-for-validator designator (base-pose 0.75d0 0.45d0))))
      ;; The robot is put back where it stood.
      (is (cl-tf:pose= (base-pose 0d0 0.5d0) (btr:pose robot:*projected-robot*) 0d0 0d0))
      (is (eq :unknown (robot:reachable-for-validator (desig:a location (visible-for pr2) (object ?cup))
                                                      (base-pose 0.75d0 0.45d0))))
      ;; A location without an object to grasp is reached with the tool level.
      (let ((?place (counter-pose :cup 1.4d0 0.2d0)))
        (is (eq :accept (robot:reachable-for-validator
                         (desig:a location (reachable-for pr2) (location (desig:a location (pose ?place))))
                         (base-pose 0.75d0 0.3d0))))))))

(test reachable-for-an-object-to-pick-up-needs-the-whole-grasp-sequence
  (with-projection (world :robot-pose (base-pose 0d0 0.5d0) :seed 11)
    (let* ((cup (robot:spawn-object :cup :cup (counter-pose :cup 1.4d0 0.45d0)))
           (?cup (desig:an object (type cup) (name cup)))
           (robot robot:*projected-robot*)
           (at-the-edge (base-pose 0.45d0 0.25d0)))
      (setf (btr:pose robot) at-the-edge)
      ;; From the edge of its reach an arm gets to the cup's front grasp pose,
      ;; the torso searched, but at no grasp through the pre-grasp, the grasp
      ;; and the lift, as picking it up moves.
      (is (reaches-p robot cup :cup))
      (is (notany (lambda (arm)
                    (some (lambda (grasp)
                            (robot:grasp-configurations robot arm :cup grasp (btr:pose cup)
                                                        :object cup :torso :search))
                          (robot:object-type-grasps :cup)))
                  robot:*arms*))
      (is (eq :reject (robot:reachable-for-validator
                       (desig:a location (reachable-for pr2) (object ?cup)) at-the-edge))))))

(test visible-for-poses-see-the-object
  (with-projection (world :robot-pose (base-pose 0d0 0.5d0) :seed 12)
    (let* ((cup (robot:spawn-object :cup :cup (counter-pose :cup 1.4d0 0.45d0)))
           (?cup (desig:an object (type cup) (name cup)))
           (poses (first-solutions (desig:a location (visible-for pr2) (object ?cup)) 3)))
      (is (= 3 (length poses)))
      (dolist (?pose poses)
        (exe:perform (desig:a motion (type going) (pose ?pose)))
        (look-at (btr:pose cup))
        (is (eq :cup (desig:object-identifier (desig:reference (detect :cup)))))))))

(test visible-for-rejects-poses-from-which-the-target-is-hidden
  (with-projection (world :robot-pose (base-pose -0.3d0 0.5d0))
    (robot:spawn-object :cup :cup (counter-pose :cup 1.4d0 0.3d0))
    (let* ((?cup (desig:an object (type cup) (name cup)))
           (designator (desig:a location (visible-for pr2) (object ?cup))))
      (robot:spawn-object :cereal :breakfast-cereal (counter-pose :breakfast-cereal 1.3d0 0.3d0))
      (is (eq :reject (robot:visible-for-validator designator (base-pose 0.6d0 0.3d0))))
      (is (eq :accept (robot:visible-for-validator designator (base-pose 0.8d0 1.2d0 -1d0))))
      (is (cl-tf:pose= (base-pose -0.3d0 0.5d0) (btr:pose robot:*projected-robot*) 0d0 0d0))
      (is (= 0d0 (btr:joint-state robot:*projected-robot* robot:*head-pan-joint*))))))

(test visible-for-a-location-needs-a-clear-line-of-sight
  (with-projection (world :robot-pose (base-pose -0.3d0 0.5d0))
    (let* ((?inside *fridge-inside*)
           (designator (desig:a location (visible-for pr2) (location (desig:a location (pose ?inside))))))
      (is (eq :reject (robot:visible-for-validator designator (base-pose 0.5d0 -0.9d0))))
      (setf (btr:joint-state (btr:find-object robot:*kitchen-name*) robot:*fridge-door-joint*) (/ pi 2))
      (is (eq :accept (robot:visible-for-validator designator (base-pose 0.5d0 -0.9d0)))))))
