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

(defun looked-at-points (tree)
  "The points the looking actions of TREE looked at, in tree order."
  (mapcar (lambda (node)
            (cl-tf:origin (desig:reference (desig:desig-prop-value (exe:perform-node-designator node)
                                                                   :target))))
          (find-nodes tree :looking :kind :action)))

(test the-looks-of-a-search-spread-over-the-surface
  ;; The counter's places are sampled independently; taken one after the
  ;; other, two of six looks came as near as 0.1 m to each other while a whole
  ;; end of the counter went unseen (the tray of scenario-1-4 seed 141).
  (dolist (seed '(1 2 3))
    (with-plan-world (:counter :seed seed)
      (btr:remove-object btr:*current-bullet-world* :milk-1)
      (let ((?milk (desig:an object (type milk)))
            (?counter (counter-location)))
        (with-plan-run (value tree failure)
            (exe:perform (desig:an action (type searching) (object ?milk) (location ?counter)))
          (let ((points (looked-at-points tree)))
            (is (= (1+ pp-plans:*search-retries*) (length points)))
            ;; No look near one already made: the nearest two are 0.2 m apart.
            (is (<= 0.2d0 (loop for (point . others) on points
                                 when others
                                   minimize (loop for other in others minimize (cl-tf:v-dist point other)))))
            ;; The looks reach over most of the counter's usable 1.48 m.
            (let ((along (mapcar #'cl-tf:y points)))
              (is (<= 1.1d0 (- (reduce #'max along) (reduce #'min along)))))))))))
