;;;; Tests of src/transformation/top-level-plan.lisp: top-level-name and top-level-path answer for the plan the rules work on.

(in-package #:cram-xform.transformation.tests)

(def-suite top-level-plan :in transformation
  :description "The plan the applicability queries look at.")

(in-suite top-level-plan)

(test top-level-name-and-path-answer-for-the-plan-named-and-nothing-else
  (with-fixture-plan (fixture-notes '(:a))
    (is (equal `(((?name . fixture-notes) (?path . ((cpl:top-level fixture-notes)))))
               (query-solutions 'fixture-notes '(and (top-level-name ?name) (top-level-path ?path)))))
    (is (eq (plan-node 'fixture-notes)
            (path-node 'fixture-notes
                       (cut:var-value '?path (first (query-solutions 'fixture-notes '(top-level-path ?path)))))))
    (is (null (cut:force-ll (prolog:prolog '(top-level-name ?name))))
        "outside a plan the rules work on there is none")
    (is (null (query-solutions 'fixture-transports '(top-level-path ?path)))
        "a plan that has not run has no node")))

(test top-level-plan-node-is-the-node-of-the-plan
  (with-fixture-plan (fixture-notes '(:a))
    (is (eq (plan-node 'fixture-notes) (plt:top-level-plan-node 'fixture-notes)))
    (is (null (plt:top-level-plan-node 'fixture-transports)))))

(test the-thesis-queries-find-the-plan-through-top-level-name-and-path
  (with-fixture-plan (fixture-transports *four-transports*)
    (is (= 4 (length (query-solutions 'fixture-transports
                                      '(and (top-level-name ?name) (top-level-path ?path)
                                        (task-transporting-action ?name ?path ?task ?_))))))))
