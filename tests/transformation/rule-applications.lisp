;;;; Tests of src/transformation/rule-applications.lisp: which rule was applied to which nodes with which input schema.

(in-package #:cram-xform.transformation.tests)

(def-suite rule-applications :in transformation
  :description "The records of rule applications.")

(in-suite rule-applications)

(test an-application-records-its-rule-plan-input-schema-and-changed-nodes
  (with-fixture-plan (fixture-notes '(:a :b :c))
    (register-swap-notes-rule)
    (let* ((notes (cpl:task-tree-node-children (plan-node 'fixture-notes)))
           (application (nth-value 1 (plt:apply-rules 'fixture-notes))))
      (is (eq 'swap-notes-rule (plt:rule-application-rule application)))
      (is (eq 'fixture-notes (plt:rule-application-top-level-name application)))
      (let ((schema (plt:rule-application-input-schema application)))
        (is (= 1 (length schema)) "the rule asked for the first solution only")
        (is (eq (first notes) (path-node 'fixture-notes (cut:var-value '?first (first schema)))))
        (is (eq (second notes) (path-node 'fixture-notes (cut:var-value '?second (first schema))))))
      (is (equal (list (first notes) (plan-node 'fixture-notes))
                 (plt:rule-application-changed-nodes application))
          "the moved note and the parent it left and joined")
      (is (equal (list application) (plt:rule-applications 'fixture-notes))))))

(test a-rule-that-gives-a-node-other-parameters-changed-it
  (with-fixture-plan (fixture-notes '(:a :b))
    (plt:register-transformation-rule quiet-notes-rule '(untransformed-note ?note))
    (let ((notes (cpl:task-tree-node-children (plan-node 'fixture-notes)))
          (application (nth-value 1 (plt:apply-rules 'fixture-notes))))
      (is (equal (list (first notes)) (plt:rule-application-changed-nodes application)))
      (is-true (plt:transformed-task-p (first notes)))
      (is (eq 'quiet-notes-rule (plt:apply-rules 'fixture-notes)) "the other note is untransformed")
      (is (null (plt:apply-rules 'fixture-notes))))))

(test applications-are-listed-oldest-first-per-task-tree
  (with-fixture-plan (fixture-notes '(:a :b))
    (register-shout-notes-rule)
    (plt:apply-rules-until-none-applies 'fixture-notes)
    (let ((applications (plt:rule-applications 'fixture-notes))
          (notes (cpl:task-tree-node-children (plan-node 'fixture-notes))))
      (is (equal (list (list (first notes)) (list (second notes)))
                 (mapcar #'plt:rule-application-changed-nodes applications)))))
  (with-fixture-plan (fixture-notes '(:a :b))
    (is (null (plt:rule-applications 'fixture-notes)) "a new tree of the plan has none")))

(test transformed-task-p-tells-the-nodes-an-applied-rule-changed
  (with-fixture-plan (fixture-notes '(:a :b :c))
    (register-swap-notes-rule)
    (plt:apply-rules 'fixture-notes)
    (destructuring-bind (second first third) (cpl:task-tree-node-children (plan-node 'fixture-notes))
      (is-true (plt:transformed-task-p first))
      (is-false (plt:transformed-task-p second))
      (is-false (plt:transformed-task-p third))
      (is-true (plt:transformed-task-p (plan-node 'fixture-notes))))))

(test the-prolog-predicate-rule-applied-answers-which-rule-changed-which-node
  (with-fixture-plan (fixture-notes '(:a :b))
    (register-shout-notes-rule)
    (plt:apply-rules-until-none-applies 'fixture-notes)
    (let ((notes (cpl:task-tree-node-children (plan-node 'fixture-notes))))
      (is (equal (list (list 'shout-notes-rule (first notes)) (list 'shout-notes-rule (second notes)))
                 (mapcar (lambda (bindings)
                           (list (cut:var-value '?rule bindings) (cut:var-value '?task bindings)))
                         (cut:force-ll (prolog:prolog '(rule-applied fixture-notes ?rule ?task))))))
      (is-true (prolog:prolog '(rule-applied fixture-notes shout-notes-rule ?task)
                              `((?task . ,(second notes)))))
      (is (null (prolog:prolog '(rule-applied fixture-notes swap-notes-rule ?task))))
      (is (null (prolog:prolog '(rule-applied fixture-transports ?rule ?task)))))))
