;;;; Tests of the common failure hierarchy and of handling it as the thesis' searching plan does.

(in-package #:cram-xform.language.tests)

(in-suite language)

(test the-common-failures-form-cram-s-hierarchy
  (is (subtypep 'common-fail:object-not-found 'common-fail:perception-failure))
  (is (subtypep 'common-fail:perception-failure 'common-fail:low-level-failure))
  (is (subtypep 'common-fail:ik-failure 'common-fail:manipulation-failure))
  (is (subtypep 'common-fail:gripper-closed-completely 'common-fail:gripping-failed))
  (is (subtypep 'common-fail:object-unstable 'common-fail:manipulation-failure))
  (is (subtypep 'common-fail:navigation-pose-in-collision 'common-fail:navigation-pose-unreachable))
  (is (subtypep 'common-fail:object-nowhere-to-be-found 'common-fail:high-level-failure))
  (is (subtypep 'common-fail:designator-error 'cpl:plan-failure))
  (is (subtypep 'common-fail:low-level-failure 'cpl:simple-plan-failure))
  (is (not (subtypep 'common-fail:object-not-found 'common-fail:high-level-failure))))

(test failures-carry-their-object-pose-and-description
  (let ((failure (make-condition 'common-fail:navigation-pose-unreachable :pose '(1 2 3))))
    (is (equal '(1 2 3) (common-fail:navigation-failure-pose-stamped failure)))
    (is (equal '(1 2 3) (common-fail:failure-pose failure)))
    (is (equal "Navigation pose unreachable" (common-fail:error-description failure)))
    (is (search "Navigation pose unreachable (pose (1 2 3))" (princ-to-string failure))))
  (let ((failure (make-condition 'common-fail:object-nowhere-to-be-found
                                 :object :cup :description "No cup anywhere")))
    (is (eq :cup (common-fail:object-nowhere-to-be-found-object failure)))
    (is (search "No cup anywhere (object CUP)" (princ-to-string failure)))))

(test cram-s-names-catch-the-same-failures
  (is (typep (make-condition 'common-fail:object-not-found) 'common-fail:object-not-found-object))
  (is (typep (make-condition 'common-fail:object-not-found) 'common-fail:perception-low-level-failure))
  (is (typep (make-condition 'common-fail:ik-failure) 'common-fail:manipulation-pose-unreachable))
  (is (eq :caught (cpl:with-failure-handling ((common-fail:object-not-found-object () (return :caught)))
                    (cpl:fail 'common-fail:object-not-found)))))

;;; The searching plan of thesis section 2.2.4, with a list of locations
;;; standing in for the location designator's solutions.

(defun next-solution (locations)
  "The locations after the first, or a designator error when there are none."
  (or (rest locations)
      (cpl:fail 'common-fail:designator-error :designator locations)))

(cpl:def-cram-function searching-for (?object ?search-locations)
  (cpl:with-retry-counters ((attempts 5))
    (cpl:with-failure-handling
        ((common-fail:object-not-found-object (e)
           (declare (ignore e))
           (cpl:do-retry attempts
             (handler-case
                 (setf ?search-locations (next-solution ?search-locations))
               (common-fail:designator-error ()
                 (cpl:fail 'common-fail:object-nowhere-to-be-found :object ?object)))
             (if ?search-locations
                 (cpl:retry)
                 (cpl:fail 'common-fail:object-nowhere-to-be-found :object ?object)))
           (cpl:fail 'common-fail:object-nowhere-to-be-found :object ?object)))
      (let ((?location (first ?search-locations)))
        (exe:perform (action :navigating ?location))
        (exe:perform (action :looking ?location)))
      (exe:perform (action :detecting ?object)))))

(cpl:def-top-level-cram-function search-cup (locations found-at)
  (let ((looking-at nil))
    (let ((*failing* (lambda (action)
                       (case (test-action-type action)
                         (:looking (setf looking-at (test-action-object action)) nil)
                         (:detecting (and (not (eq looking-at found-at))
                                          'common-fail:object-not-found))))))
      (searching-for :cup locations))))

(test the-searching-plan-tries-the-next-location-after-each-miss
  (fresh-tree 'search-cup)
  (with-performing ()
    (is (eq :cup (search-cup '(:sink :counter :fridge) :fridge)))
    (is (equal '((:navigating :sink) (:looking :sink) (:detecting :cup)
                 (:navigating :counter) (:looking :counter) (:detecting :cup)
                 (:navigating :fridge) (:looking :fridge) (:detecting :cup))
               (performed))))
  (let ((searching (first (cpl:task-tree-node-children (top-level-node 'search-cup)))))
    (is (equal '(:succeeded :succeeded :failed :succeeded :succeeded :failed
                 :succeeded :succeeded :succeeded)
               (mapcar #'cpl:task-tree-node-status (cpl:task-tree-node-children searching))))
    (is (equal '(1 2 3 4 5 6 7 8 9)
               (mapcar #'cpl:task-tree-node-call-number (cpl:task-tree-node-children searching))))))

(test the-searching-plan-gives-up-when-the-locations-run-out
  (fresh-tree 'search-cup)
  (with-performing ()
    (let ((failure (handler-case (search-cup '(:sink :counter) :nowhere)
                     (common-fail:object-nowhere-to-be-found (failure) failure))))
      (is (typep failure 'common-fail:object-nowhere-to-be-found))
      (is (eq :cup (common-fail:failure-object failure))))
    (is (= 6 (length (performed)))))
  (is (typep (cpl:task-tree-node-failure (top-level-node 'search-cup))
             'common-fail:object-nowhere-to-be-found)))
