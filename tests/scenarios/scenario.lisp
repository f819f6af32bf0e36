;;;; Tests of scenarios/scenario.lisp: scenarios as data, registered and found.

(in-package #:cram-xform.scenarios.tests)

(def-suite scenario :in scenarios :description "Scenarios as data.")

(in-suite scenario)

(defun a-pose (x y z)
  "The pose at X Y Z, not turned."
  (cl-tf:make-pose (cl-tf:make-3d-vector x y z) (cl-tf:make-identity-rotation)))

(test a-scenario-holds-its-plan-world-and-goals
  (let* ((cup (cram-xform.scenarios:make-scenario-object :test-cup :cup (a-pose 1.4 0.9 0.9)))
         (scenario (cram-xform.scenarios:make-scenario
                    :name :test-scenario :plan 'some-plan :arguments '(1 2)
                    :objects (list cup) :robot-pose (a-pose 0 0 0)
                    :goals (list (cram-xform.scenarios:make-goal :test-cup (a-pose -0.9 1.5 0.9))))))
    (is (eq 'some-plan (cram-xform.scenarios:scenario-plan scenario)))
    (is (equal '(1 2) (cram-xform.scenarios:scenario-arguments scenario)))
    (is (equal (list cup) (cram-xform.scenarios:scenario-objects scenario)))
    (is (eq :test-cup (cram-xform.scenarios:goal-object
                       (first (cram-xform.scenarios:scenario-goals scenario)))))))

(test a-goal-about-no-object-of-the-scenario-is-refused
  (signals error
    (cram-xform.scenarios:make-scenario
     :name :bad-scenario :plan 'some-plan :robot-pose (a-pose 0 0 0)
     :goals (list (cram-xform.scenarios:make-goal :nothing (a-pose 0 0 0))))))

(test a-scenario-without-a-robot-pose-is-refused
  (signals error (cram-xform.scenarios:make-scenario :name :bad-scenario :plan 'some-plan)))

(test scenarios-are-found-by-name-and-the-thesis-ones-by-number
  (let ((scenario (cram-xform.scenarios:find-scenario 1 :items 3)))
    (is (eq :scenario-1-3 (cram-xform.scenarios:scenario-name scenario)))
    (is (eq scenario (cram-xform.scenarios:find-scenario :scenario-1-3)))
    (is (eq scenario (cram-xform.scenarios:find-scenario scenario)))
    (is (member :scenario-1-3 (cram-xform.scenarios:scenario-names))))
  (signals error (cram-xform.scenarios:find-scenario :no-such-scenario))
  (signals error (cram-xform.scenarios:find-scenario 4)))
