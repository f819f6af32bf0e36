;;;; Tests of src/transformation/environment-rule.lisp: a container is opened once before the first fetch from it and closed once after the last.

(in-package #:cram-xform.transformation.tests)

(def-suite environment-rule :in transformation
  :description "The environment-rule.")

(in-suite environment-rule)

(defparameter *container-actions*
  '(:accessing-container :fetching :closing-container :delivering)
  "The actions of a transport from a container.")

(defun container-transports (run)
  "The transporting-from-container nodes of RUN's plan, in order."
  (action-nodes (run-top-node run) '(:transporting-from-container)))

(test on-recorded-scenario-2-the-schema-lists-every-transport-from-the-fridge
  (let ((run (recorded-run 2)))
    (with-recorded-plan (plan run)
      (is (equal (mapcar (lambda (transport)
                           (cons transport
                                 (mapcar (lambda (type)
                                           (find type (cpl:task-tree-node-children transport)
                                                 :key #'cram-xform.reasoning:task-action-type))
                                         '(:accessing-container :closing-container))))
                         (container-transports run))
                 (mapcar (lambda (bindings)
                           (mapcar (lambda (variable) (schema-nodes plan (cut:var-value variable bindings)))
                                   '(plt::?transport plt::?accessing plt::?closing)))
                         (cut:force-ll (plt:rule-input-schema 'plt:environment-rule plan))))))))

(test on-recorded-scenario-1-the-environment-rule-finds-nothing
  (with-recorded-plan (plan (recorded-run 1))
    (is (null (plt:rule-input-schema 'plt:environment-rule plan)))))

(test scenario-2-transformed-opens-and-closes-the-fridge-once-and-reaches-its-goal
  (let ((run (record-run 2)))
    (with-recorded-plan (plan run)
      (plt:with-rule-registry (:only '(plt:environment-rule))
        (let ((applications (plt:apply-rules-until-none-applies plan)))
          (is (= 1 (length applications)))
          (is (equal '(:closing-container :accessing-container :closing-container :accessing-container)
                     (remove-if-not (lambda (type)
                                      (member type '(:accessing-container :closing-container)))
                                    (mapcar #'cram-xform.reasoning:task-action-type
                                            (plt:rule-application-changed-nodes (first applications)))))))))
    (let ((transformed (run-transformed run)))
      (is-true (run-passed-p transformed) "~a" (cram-xform.scenarios:scenario-run-goal-check transformed))
      (is (equal '((:accessing-container nil) (:fetching :milk) (:delivering :milk)
                   (:fetching :cup) (:delivering :cup)
                   (:fetching :breakfast-cereal) (:closing-container nil) (:delivering :breakfast-cereal))
                 (action-sequence (run-top-node transformed) *container-actions*))))))

(test scenario-3-transformed-leaves-the-fridge-open-between-its-two-fetches
  (let ((run (record-run 3)))
    (with-recorded-plan (plan run)
      (plt:with-rule-registry (:only '(plt:environment-rule))
        (is (= 1 (length (plt:apply-rules-until-none-applies plan))))))
    (let ((transformed (run-transformed run)))
      (is-true (run-passed-p transformed) "~a" (cram-xform.scenarios:scenario-run-goal-check transformed))
      (is (equal '((:accessing-container nil) (:fetching :milk) (:delivering :milk)
                   (:fetching :cup) (:closing-container nil) (:delivering :cup))
                 (nthcdr 4 (action-sequence (run-top-node transformed) *container-actions*)))
          "after the two transports from the counter"))))
