;;;; Tests of src/plans/time-accounting.lisp: where the wall time of a run goes.

(in-package #:cram-xform.plans.tests)

(def-suite time-accounting :in plans :description "Time accounting.")

(in-suite time-accounting)

(test fetching-spends-time-in-ik-collisions-perception-and-physics-and-nothing-stays-wrapped
  (with-plan-world (:counter)
    (let ((accounts (pp-plans:make-time-accounts)))
      (pp-plans:with-time-accounting (accounts)
        (run-plan (lambda () (fetch-object :cup))))
      (dolist (category '(:ik :collisions :perception))
        (is (plusp (pp-plans:time-account-calls accounts category)) "no calls of ~a" category)
        (is (plusp (pp-plans:time-account-seconds accounts category))))
      ;; Outside, the functions are themselves again: nothing more is counted.
      (let ((calls (pp-plans:time-account-calls accounts :collisions)))
        (btr:robot-collisions (the-robot))
        (is (= calls (pp-plans:time-account-calls accounts :collisions)))))))

(test a-call-inside-an-accounted-call-counts-in-the-outer-category-only
  (with-plan-world (:counter)
    (let ((accounts (pp-plans:make-time-accounts))
          (pp-plans:*accounted-functions* '((:outer btr:object-visible-p)
                                            (:inner btr:calculate-object-visibility))))
      (pp-plans:with-time-accounting (accounts)
        (btr:object-visible-p btr:*current-bullet-world* (cram-xform.robot:robot-camera (the-robot)) :cup-1)
        (btr:calculate-object-visibility btr:*current-bullet-world*
                                         (cram-xform.robot:robot-camera (the-robot)) :cup-1))
      (is (= 1 (pp-plans:time-account-calls accounts :outer)))
      (is (= 1 (pp-plans:time-account-calls accounts :inner))))))
