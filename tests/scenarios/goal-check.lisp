;;;; Tests of scenarios/goal-check.lisp: which objects stand, let go of, within tolerance of their targets.

(in-package #:cram-xform.scenarios.tests)

(def-suite goal-check :in scenarios :description "The goal check.")

(in-suite goal-check)

(defun scenario-1-2 ()
  "Scenario 1 with two items."
  (cram-xform.scenarios:find-scenario 1 :items 2))

(defun result-of (check object)
  "The goal result of OBJECT in CHECK."
  (find object (cram-xform.scenarios:goal-check-results check)
        :key #'cram-xform.scenarios:object-goal-result-object))

(test in-the-initial-world-no-object-has-reached-its-goal
  (let ((scenario (scenario-1-2)))
    (cram-xform.scenarios:with-scenario-world (scenario)
      (let ((check (cram-xform.scenarios:check-goals scenario)))
        (is (not (cram-xform.scenarios:goal-check-passed-p check)))
        (is (equal '(:breakfast-cereal-1 :milk-1) (cram-xform.scenarios:goal-check-failed-objects check)))
        (let ((milk (result-of check :milk-1)))
          ;; The milk stands still, on the sink counter, far from the island.
          (is (cram-xform.scenarios:object-goal-result-stable-p milk))
          (is (> (cram-xform.scenarios:object-goal-result-distance milk) 2)))))))

(test objects-standing-at-their-targets-reach-their-goals-and-held-ones-do-not
  (let ((scenario (scenario-1-2)))
    (cram-xform.scenarios:with-scenario-world (scenario)
      (dolist (goal (cram-xform.scenarios:scenario-goals scenario))
        (setf (btr:pose (cram-xform.scenarios:goal-object goal)) (cram-xform.scenarios:goal-target goal)))
      (is (cram-xform.scenarios:goal-check-passed-p (cram-xform.scenarios:check-goals scenario)))
      ;; Held by the robot, the milk has not reached its goal, wherever it is.
      (let ((robot (btr:object btr:*current-bullet-world* :pr2)))
        (btr:attach-object robot :milk-1 :link "r_gripper_tool_frame")
        (let ((milk (result-of (cram-xform.scenarios:check-goals scenario) :milk-1)))
          (is (cram-xform.scenarios:object-goal-result-held-p milk))
          (is (not (cram-xform.scenarios:object-goal-result-reached-p milk))))
        (btr:detach-object robot :milk-1)))))

(test an-object-beside-its-target-reaches-it-within-the-tolerance-only
  (let ((scenario (scenario-1-2)))
    (cram-xform.scenarios:with-scenario-world (scenario)
      (dolist (goal (cram-xform.scenarios:scenario-goals scenario))
        (let ((target (cram-xform.scenarios:goal-target goal)))
          (setf (btr:pose (cram-xform.scenarios:goal-object goal))
                (cl-tf:make-pose (cl-tf:v+ (cl-tf:origin target) (cl-tf:make-3d-vector 0 0.2d0 0))
                                 (cl-tf:orientation target)))))
      (is (cram-xform.scenarios:goal-check-passed-p (cram-xform.scenarios:check-goals scenario :tolerance 0.25d0)))
      (is (not (cram-xform.scenarios:goal-check-passed-p
                (cram-xform.scenarios:check-goals scenario :tolerance 0.1d0)))))))

(test a-removed-object-has-not-reached-its-goal
  (let ((scenario (scenario-1-2)))
    (cram-xform.scenarios:with-scenario-world (scenario)
      (btr:remove-object btr:*current-bullet-world* :milk-1)
      (let ((milk (result-of (cram-xform.scenarios:check-goals scenario) :milk-1)))
        (is (null (cram-xform.scenarios:object-goal-result-pose milk)))
        (is (not (cram-xform.scenarios:object-goal-result-reached-p milk)))))))
