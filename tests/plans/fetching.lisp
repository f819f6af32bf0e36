;;;; Tests of src/plans/fetching.lisp: search, navigate where an arm reaches, pick up with a free arm, park.

(in-package #:cram-xform.plans.tests)

(def-suite fetching :in plans :description "The fetching plan.")

(in-suite fetching)

(test fetching-the-cup-searches-navigates-picks-up-and-parks
  (with-plan-world (:counter)
    (with-plan-run (value tree failure)
        (fetch-object :cup)
      (is (null failure))
      (is (eq (world-object :cup-1) (pp-plans:held-object :right)))
      (is (pp-plans:arms-parked-p))
      (let ((outline (action-outline tree)))
        (is (eq :fetching (first (first outline))))
        (is (equal '(:searching :navigating :picking-up :parking-arms)
                   (remove-duplicates (mapcar #'first (rest (first outline))) :from-end t)))))))

(test fetching-a-second-object-takes-the-other-arm
  (with-plan-world (:counter)
    (with-plan-run (value tree failure)
        (list (fetch-object :cup) (fetch-object :milk))
      (is (null failure))
      (is (eq (world-object :cup-1) (pp-plans:held-object :right)))
      (is (eq (world-object :milk-1) (pp-plans:held-object :left)))
      (is (eq :left (pp-plans:object-arm (second value)))))))

(test fetching-with-both-grippers-full-fails-with-object-unfetchable
  (with-plan-world (:counter)
    (with-plan-run (value tree failure)
        (progn (fetch-object :cup) (fetch-object :milk) (fetch-object :breakfast-cereal))
      (is (typep failure 'common-fail:object-unfetchable))
      (is (equal '(:succeeded :succeeded :failed)
                 (mapcar #'cpl:task-tree-node-status (find-nodes tree :fetching)))))))

(test fetching-an-object-that-is-not-there-fails-as-searching-does
  (with-plan-world (:counter)
    (btr:remove-object btr:*current-bullet-world* :cup-1)
    (with-plan-run (value tree failure)
        (fetch-object :cup)
      (is (typep failure 'common-fail:object-nowhere-to-be-found))
      (is (eq :failed (cpl:task-tree-node-status (first (find-nodes tree :fetching))))))))
