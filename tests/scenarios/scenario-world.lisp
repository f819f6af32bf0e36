;;;; Tests of scenarios/scenario-world.lisp: a scenario's world is built once and restored at every run.

(in-package #:cram-xform.scenarios.tests)

(def-suite scenario-world :in scenarios :description "Scenario worlds.")

(in-suite scenario-world)

(test a-scenario-world-holds-the-kitchen-the-robot-and-the-objects
  (let ((scenario (cram-xform.scenarios:find-scenario 1 :items 4)))
    (cram-xform.scenarios:with-scenario-world (scenario)
      (let ((world btr:*current-bullet-world*))
        (is (btr:object world :kitchen))
        (is (cl-tf:v= (cl-tf:origin (cram-xform.scenarios:scenario-robot-pose scenario))
                      (cl-tf:origin (btr:pose (btr:object world :pr2))) 1d-6))
        (dolist (object (cram-xform.scenarios:scenario-objects scenario))
          (is (btr:object world (cram-xform.scenarios:scenario-object-name object))))))))

(test the-world-is-built-once-and-comes-back-as-it-was
  (let ((scenario (cram-xform.scenarios:find-scenario 1 :items 2))
        (first-world nil)
        (milk-pose nil))
    (cram-xform.scenarios:with-scenario-world (scenario)
      (setf first-world btr:*current-bullet-world*
            milk-pose (btr:pose :milk-1))
      (btr:remove-object first-world :breakfast-cereal-1)
      (setf (btr:pose :milk-1) (cl-tf:make-pose (cl-tf:make-3d-vector 0 0 3) (cl-tf:make-identity-rotation))))
    (cram-xform.scenarios:with-scenario-world (scenario)
      (is (eq first-world btr:*current-bullet-world*))
      (is (btr:object first-world :breakfast-cereal-1))
      (is (cl-tf:pose= milk-pose (btr:pose :milk-1) 1d-9 1d-9)))))

(test a-thread-finding-the-world-in-use-runs-in-a-world-of-its-own
  (let ((scenario (cram-xform.scenarios:find-scenario 1 :items 2)))
    (cram-xform.scenarios:with-scenario-world (scenario)
      (let* ((outer btr:*current-bullet-world*)
             (inner nil)
             (thread (sb-thread:make-thread
                      (lambda ()
                        (cram-xform.scenarios:with-scenario-world (scenario)
                          (setf inner btr:*current-bullet-world*)
                          (btr:object btr:*current-bullet-world* :milk-1))))))
        (is (not (null (sb-thread:join-thread thread))))
        (is (not (eq outer inner)))
        (is (not (member inner (btr:live-worlds))))))))
