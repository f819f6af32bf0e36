;;;; Tests of src/plans/containers.lisp: container designators, accessing and closing the fridge, transporting from it.

(in-package #:cram-xform.plans.tests)

(def-suite containers :in plans :description "Containers and their plans.")

(in-suite containers)

(defun fridge-door-angle ()
  "The fridge door joint's position now."
  (btr:joint-state (world-object :kitchen) cram-xform.robot:*fridge-door-joint*))

(test a-fridge-designator-names-the-door-its-joint-and-its-limits
  (with-plan-world (:fridge)
    (let ((fridge (pp-plans:find-container (desig:an object (type fridge)))))
      (is (equal "iai_fridge_door" (pp-plans:container-link fridge)))
      (is (equal cram-xform.robot:*fridge-door-joint* (pp-plans:container-joint fridge)))
      (is (< (abs (- (/ pi 2) (pp-plans:container-open-position fridge))) 1d-9))
      (is (= 0 (pp-plans:container-closed-position fridge)))
      (is (not (pp-plans:container-open-p fridge))))))

(test a-drawer-designator-finds-the-joint-of-its-link
  (with-plan-world (:fridge)
    (let ((drawer (pp-plans:find-container
                   (desig:an object (type drawer) (urdf-name "sink_area_left_upper_drawer_main")))))
      (is (equal "sink_area_left_upper_drawer_main_joint" (pp-plans:container-joint drawer)))
      (is (< (abs (- 0.48d0 (pp-plans:container-open-position drawer))) 1d-9)))))

(test designators-of-no-container-say-what-is-wrong
  (with-plan-world (:fridge)
    (signals common-fail:designator-error
      (pp-plans:find-container (desig:an object (type wardrobe))))
    (signals common-fail:designator-error
      (pp-plans:find-container (desig:an object (type drawer))))
    (signals common-fail:designator-error
      (pp-plans:find-container (desig:an object (type drawer) (urdf-name "iai_fridge_main"))))))

(test accessing-opens-the-fridge-and-closing-closes-it
  (with-plan-world (:fridge)
    (let ((?fridge (desig:an object (type fridge))))
      (with-plan-run (value tree failure)
          (exe:perform (desig:an action (type accessing-container) (container ?fridge)))
        (is (null failure))
        (is (< (abs (- (/ pi 2) (fridge-door-angle))) 1d-9))
        (is (equal :navigating (first (first (rest (first (action-outline tree))))))))
      (with-plan-run (value tree failure)
          (exe:perform (desig:an action (type closing-container) (container ?fridge)))
        (is (null failure))
        (is (< (abs (fridge-door-angle)) 1d-9))))))

(test the-base-pose-for-opening-is-clear-of-the-opening-door
  (with-plan-world (:fridge)
    (let* ((?fridge (desig:an object (type fridge)))
           (robot (the-robot))
           (in-the-swing (cl-tf:make-pose (cl-tf:make-3d-vector 0.75d0 -1.05d0 0d0) (cl-tf:make-identity-rotation)))
           (aside (cl-tf:make-pose (cl-tf:make-3d-vector 0.4d0 -0.45d0 0d0) (cl-tf:make-identity-rotation)))
           (designator (desig:a location (reachable-for pr2) (clear-of-container ?fridge)
                                (location (desig:a location (pose (cl-tf:make-identity-pose)))))))
      (is (eq :reject (pp-plans:container-clearance-validator designator in-the-swing)))
      (is (eq :unknown (pp-plans:container-clearance-validator designator aside)))
      ;; The validator leaves the door and the robot as they were.
      (is (< (abs (fridge-door-angle)) 1d-9))
      (is (cl-tf:v= (cl-tf:origin *robot-start*) (cl-tf:origin (btr:pose robot)) 1d-9)))))

(test transporting-from-the-fridge-accesses-fetches-closes-and-delivers
  (with-plan-world (:fridge)
    (let ((?milk (desig:an object (type milk)))
          (?shelf (desig:a location (on "FridgeShelf") (name "iai_fridge_middle_shelf")))
          (?fridge (desig:an object (type fridge)))
          (?target (island-pose :milk -0.9d0 1.6d0)))
      (with-plan-run (value tree failure)
          (exe:perform (desig:an action (type transporting-from-container) (object ?milk) (location ?shelf)
                                 (container ?fridge) (target (desig:a location (pose ?target)))))
        (is (null failure))
        (is-true (< (planar-distance-to :milk-1 ?target) 0.005d0))
        (is (< (abs (fridge-door-angle)) 1d-9))
        (is (equal '(:accessing-container :fetching :closing-container :delivering)
                   (mapcar #'first (rest (first (action-outline tree))))))))))

(test with-the-fridge-left-open-both-objects-are-fetched-and-delivered-then-it-is-closed
  ;; The order the environment rule makes of two transports from the fridge.
  (with-plan-world (:fridge)
    (let ((?fridge (desig:an object (type fridge)))
          (?shelf (desig:a location (on "FridgeShelf") (name "iai_fridge_middle_shelf"))))
      (with-plan-run (value tree failure)
          (progn
            (exe:perform (desig:an action (type accessing-container) (container ?fridge)))
            (loop for ?type in '(:milk :cup)
                  for ?target in (list (island-pose :milk -0.9d0 1.5d0) (island-pose :cup -0.9d0 1.8d0))
                  do (let ((?object (desig:an object (type ?type))))
                       (exe:perform (desig:an action (type fetching) (object ?object) (location ?shelf)))
                       (exe:perform (desig:an action (type delivering) (object ?object)
                                              (target (desig:a location (pose ?target)))))))
            (exe:perform (desig:an action (type closing-container) (container ?fridge))))
        (is (null failure))
        (is (equal '(:accessing-container :fetching :delivering :fetching :delivering :closing-container)
                   (mapcar #'first (action-outline tree))))
        (is (< (planar-distance-to :milk-1 (island-pose :milk -0.9d0 1.5d0)) 0.005d0))
        (is (< (planar-distance-to :cup-1 (island-pose :cup -0.9d0 1.8d0)) 0.005d0))
        (is (< (abs (fridge-door-angle)) 1d-9))))))
