;;;; Tests of src/plans/searching.lisp: the searching plan of thesis section 2.2.4.

(in-package #:cram-xform.plans.tests)

(def-suite searching :in plans :description "The searching plan.")

(in-suite searching)

(test searching-finds-the-milk-on-the-counter
  (with-plan-world (:counter)
    (let ((?milk (desig:an object (type milk)))
          (?counter (counter-location)))
      (with-plan-run (value tree failure)
          (exe:perform (desig:an action (type searching) (object ?milk) (location ?counter)))
        (is (null failure))
        (is (eq :milk-1 (desig:object-designator-name value)))
        (is-true (desig:desig-equal ?milk value))
        (is (equal '(:searching) (mapcar #'first (action-outline tree))))
        (is (equal '(:navigating :looking :detecting)
                   (mapcar #'first (rest (first (action-outline tree))))))))))

(test an-object-removed-from-the-world-is-nowhere-to-be-found
  (with-plan-world (:counter)
    (let ((world btr:*current-bullet-world*))
      (btr:remove-object world :milk-1)
      (let ((?milk (desig:an object (type milk)))
            (?counter (counter-location)))
        (with-plan-run (value tree failure)
            (exe:perform (desig:an action (type searching) (object ?milk) (location ?counter)))
          (is (typep failure 'common-fail:object-nowhere-to-be-found))
          (is-true (eq ?milk (common-fail:object-nowhere-to-be-found-object failure)))
          ;; It went to look at the first place and at each retry's other place.
          (is (= (1+ pp-plans:*search-retries*) (length (find-nodes tree :navigating :kind :action)))))))))
