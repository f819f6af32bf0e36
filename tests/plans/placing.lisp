;;;; Tests of src/plans/placing.lisp: reach, put, open (detach), retract, close, check that the object stands still.

(in-package #:cram-xform.plans.tests)

(def-suite placing :in plans :description "The placing plan.")

(in-suite placing)

(test placing-puts-the-milk-down-where-it-stands-still-and-lets-go
  (with-plan-world (:counter)
    (let ((?target (island-pose :milk -0.9d0 1.6d0)))
      (with-plan-run (value tree failure)
          (let ((?milk (fetch-object :milk)))
            (exe:perform (desig:an action (type navigating)
                                   (location (desig:a location (reachable-for pr2)
                                                      (location (desig:a location (pose ?target)))
                                                      (object ?milk)))))
            (exe:perform (desig:an action (type placing) (object ?milk)
                                   (target (desig:a location (pose ?target))))))
        (is (null failure))
        (is-true (< (planar-distance-to :milk-1 ?target) 0.005d0))
        (is (null (pp-plans:held-object :right)))
        (is (null (pp-plans:held-object :left)))
        (is (btr:stable-p btr:*current-bullet-world* :milk-1))
        ;; The designator knows where the milk was put.
        (is-true (< (cl-tf:v-dist (cl-tf:origin (desig:object-pose (desig:reference value))) (cl-tf:origin ?target))
               0.005d0))
        (is (equal '(:moving-tcp :moving-tcp :opening-gripper :moving-tcp :closing-gripper)
                   (mapcar #'first (rest (first (last (action-outline tree)))))))))))

(test placing-in-the-air-fails-with-object-unstable-after-retracting
  (with-plan-world (:counter)
    (with-plan-run (value tree failure)
        (let* ((?milk (fetch-object :milk))
               (object (btr:pose (world-object :milk-1)))
               ;; Where the parked hand holds it, a little higher: in the air.
               (?air (cl-tf:make-pose-stamped "map" 0d0
                                              (cl-tf:v+ (cl-tf:origin object) (cl-tf:make-3d-vector 0 0 0.05d0))
                                              (cl-tf:orientation object))))
          (exe:perform (desig:an action (type placing) (object ?milk)
                                 (target (desig:a location (pose ?air))))))
      (is (typep failure 'common-fail:object-unstable))
      (is (find-nodes tree :moving-tcp :status :succeeded))
      (is (null (pp-plans:held-object :right))))))

(test placing-an-object-no-gripper-holds-fails-with-object-undeliverable
  (with-plan-world (:counter)
    (let ((?cup (desig:an object (type cup) (name :cup-1)))
          (?target (island-pose :cup -0.9d0 1.6d0)))
      (with-plan-run (value tree failure)
          (exe:perform (desig:an action (type placing) (object ?cup)
                                 (target (desig:a location (pose ?target)))))
        (is (typep failure 'common-fail:object-undeliverable))))))
