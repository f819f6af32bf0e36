;;;; Tests of src/world/conditions.lisp: each condition's report names what was wrong.

(in-package #:cram-xform.world.tests)

(def-suite conditions :in world
  :description "The world layer's conditions.")

(in-suite conditions)

(defun report-of (condition-type &rest initargs)
  "The report of a condition of CONDITION-TYPE made with INITARGS."
  (princ-to-string (apply #'make-condition condition-type initargs)))

(test reports-name-the-object-link-and-joint
  (is (search "CUP-1" (report-of 'btr:unknown-object-error :name :cup-1)))
  (is (search "CUP-1" (report-of 'btr:object-exists-error :name :cup-1)))
  (let ((report (report-of 'btr:unknown-link-error :object :pr2 :link "elbow_link")))
    (is (search "PR2" report))
    (is (search "elbow_link" report)))
  (let ((report (report-of 'btr:unknown-joint-error :object :pr2 :joint "elbow_joint")))
    (is (search "PR2" report))
    (is (search "elbow_joint" report)))
  (is (search "mimics" (report-of 'btr:joint-error :object :arm :joint "finger"
                                                   :message "it mimics the joint \"shoulder\"")))
  (is (search "follow" (report-of 'btr:attachment-error :message "A would follow itself."))))
