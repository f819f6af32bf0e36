;;;; Tests of src/plans/delivering.lisp: navigate where the holding arm reaches the target, place, park.

(in-package #:cram-xform.plans.tests)

(def-suite delivering :in plans :description "The delivering plan.")

(in-suite delivering)

(defun deliver-object (?object ?target)
  "Perform delivering of the object designator ?OBJECT to the pose ?TARGET."
  (exe:perform (desig:an action (type delivering) (object ?object)
                         (target (desig:a location (pose ?target))))))

(test fetch-a-fetch-b-deliver-b-deliver-a-as-separate-actions
  ;; The order the both-hands rule makes of two transports.
  (with-plan-world (:counter)
    (let ((?cup-target (island-pose :cup -0.9d0 1.4d0))
          (?milk-target (island-pose :milk -0.9d0 1.8d0)))
      (with-plan-run (value tree failure)
          (let ((?cup (fetch-object :cup))
                (?milk (fetch-object :milk)))
            (deliver-object ?milk ?milk-target)
            (deliver-object ?cup ?cup-target))
        (is (null failure))
        (is (equal '(:fetching :fetching :delivering :delivering) (mapcar #'first (action-outline tree))))
        (is-true (< (planar-distance-to :cup-1 ?cup-target) 0.005d0))
        (is-true (< (planar-distance-to :milk-1 ?milk-target) 0.005d0))
        (is (equal '(:right :left) (pp-plans:free-arms)))))))

(test delivering-an-object-no-gripper-holds-fails-at-once
  (with-plan-world (:counter)
    (let ((?cup (desig:an object (type cup) (name :cup-1)))
          (?target (island-pose :cup -0.9d0 1.4d0)))
      (with-plan-run (value tree failure)
          (deliver-object ?cup ?target)
        (is (typep failure 'common-fail:object-undeliverable))
        (is (null (find-nodes tree :navigating)))))))

(test delivering-to-a-target-no-arm-reaches-gives-up-with-object-undeliverable
  (with-plan-world (:counter)
    ;; Inside the fridge, behind its closed door.
    (let ((?target (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:make-3d-vector 1.6d0 -1.0d0 0.85d0)
                                            (cl-tf:make-identity-rotation))))
      (with-plan-run (value tree failure)
          (deliver-object (fetch-object :cup) ?target)
        (is (typep failure 'common-fail:object-undeliverable))
        (is (eq (world-object :cup-1) (pp-plans:held-object :right)))))))
