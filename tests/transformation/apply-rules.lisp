;;;; Tests of src/transformation/apply-rules.lisp: the first applicable enabled rule in priority order is applied, and the next run follows it.

(in-package #:cram-xform.transformation.tests)

(def-suite apply-rules :in transformation
  :description "Applying transformation rules to a recorded plan.")

(in-suite apply-rules)

(test a-rule-written-here-applies-to-a-plan-defined-here-and-the-next-run-follows-it
  (with-fixture-plan (fixture-notes '(:a :b :c))
    (register-swap-notes-rule)
    (multiple-value-bind (name application) (plt:apply-rules 'fixture-notes)
      (is (eq 'swap-notes-rule name))
      (is (plt:rule-application-p application)))
    (is (equal '((:note :b) (:note :a) (:note :c)) (performed 'fixture-notes '(:a :b :c))))
    (is (equal '((:note :b) (:note :a) (:note :c)) (performed 'fixture-notes '(:a :b :c)))
        "the transformed tree stays transformed")))

(test applying-a-rule-does-not-run-the-plan
  (with-fixture-plan (fixture-notes '(:a :b))
    (register-shout-notes-rule)
    (let ((*performed* '())
          (runs (cpl:task-tree-run-count (tree-of 'fixture-notes))))
      (plt:apply-rules 'fixture-notes)
      (is (null *performed*))
      (is (= runs (cpl:task-tree-run-count (tree-of 'fixture-notes)))))
    (is (equal '((:note (:loud :a)) (:note :b)) (performed 'fixture-notes '(:a :b))))))

(test a-rule-that-runs-the-plan-gets-rule-ran-plan
  (with-fixture-plan (fixture-notes '(:a))
    (plt:register-transformation-rule running-rule '(true))
    (let ((condition (handler-case (progn (plt:apply-rules 'fixture-notes) nil)
                       (plt:rule-ran-plan (condition) condition))))
      (is (typep condition 'plt:rule-ran-plan))
      (is (search "RUNNING-RULE" (princ-to-string condition)))))
  (with-fixture-plan (fixture-notes '(:a))
    (plt:register-transformation-rule node-running-rule '(true))
    (signals plt:rule-ran-plan (plt:apply-rules 'fixture-notes))))

(test apply-rules-is-called-again-until-nothing-applies
  (with-fixture-plan (fixture-notes '(:a :b :c :d))
    (register-swap-notes-rule)
    (is (eq 'swap-notes-rule (plt:apply-rules 'fixture-notes)))
    (is (eq 'swap-notes-rule (plt:apply-rules 'fixture-notes)))
    (is (null (plt:apply-rules 'fixture-notes)))
    (is (equal '((:note :b) (:note :a) (:note :d) (:note :c))
               (performed 'fixture-notes '(:a :b :c :d))))))

(test apply-rules-until-none-applies-returns-every-application
  (with-fixture-plan (fixture-notes '(:a :b :c :d))
    (register-swap-notes-rule)
    (let ((applications (plt:apply-rules-until-none-applies 'fixture-notes)))
      (is (equal '(swap-notes-rule swap-notes-rule) (mapcar #'plt:rule-application-rule applications))))
    (is (null (plt:apply-rules-until-none-applies 'fixture-notes)))))

(test a-rule-that-applies-for-ever-is-reported
  (with-fixture-plan (fixture-notes '(:a))
    (plt:register-transformation-rule idle-rule '(true))
    (signals error (plt:apply-rules-until-none-applies 'fixture-notes :limit 3))))

(test priorities-decide-between-two-applicable-rules
  (with-fixture-plan (fixture-notes '(:a :b))
    (register-swap-notes-rule)
    (register-shout-notes-rule)
    (is (equal '(swap-notes-rule shout-notes-rule) (plt:applicable-rules 'fixture-notes)))
    (plt:prioritize-rule 'shout-notes-rule 'swap-notes-rule)
    (is (equal '(shout-notes-rule swap-notes-rule) (plt:applicable-rules 'fixture-notes)))
    (is (eq 'shout-notes-rule (plt:apply-rules 'fixture-notes)))
    (is (equal '((:note (:loud :a)) (:note :b)) (performed 'fixture-notes '(:a :b))))))

(test disabled-rules-are-skipped
  (with-fixture-plan (fixture-notes '(:a :b))
    (register-swap-notes-rule)
    (register-shout-notes-rule)
    (plt:disable-transformation-rule 'swap-notes-rule)
    (is (equal '(shout-notes-rule) (plt:applicable-rules 'fixture-notes)))
    (is (eq 'shout-notes-rule (plt:apply-rules 'fixture-notes)))
    (is (eq 'shout-notes-rule (plt:apply-rules 'fixture-notes)) "the other note is shouted next")
    (is (null (plt:apply-rules 'fixture-notes)))
    (plt:enable-transformation-rule 'swap-notes-rule)
    (is (null (plt:apply-rules 'fixture-notes)) "both notes are transformed: nothing to swap")
    (is (equal '((:note (:loud :a)) (:note (:loud :b))) (performed 'fixture-notes '(:a :b))))))

(test the-input-schema-of-a-rule-is-the-lazy-list-of-its-query-s-solutions
  (with-fixture-plan (fixture-notes '(:a :b :c))
    (register-swap-notes-rule)
    (let* ((notes (cpl:task-tree-node-children (plan-node 'fixture-notes)))
           (schema (plt:rule-input-schema 'swap-notes-rule 'fixture-notes)))
      (is (equal (list (list (first notes) (second notes)) (list (second notes) (third notes)))
                 (mapcar (lambda (bindings)
                           (list (path-node 'fixture-notes (cut:var-value '?first bindings))
                                 (path-node 'fixture-notes (cut:var-value '?second bindings))))
                         (cut:force-ll schema)))))
    (plt:disable-transformation-rule 'swap-notes-rule)
    (is-true (plt:rule-input-schema 'swap-notes-rule 'fixture-notes) "disabled or not")
    (is (null (plt:applicable-rules 'fixture-notes)))))

(test no-rule-applies-to-a-plan-without-the-pattern
  (with-fixture-plan (fixture-notes '(:a))
    (register-swap-notes-rule)
    (is (null (plt:rule-input-schema 'swap-notes-rule 'fixture-notes)))
    (is (null (plt:apply-rules 'fixture-notes)))))

(test a-plan-that-has-not-run-has-nothing-to-transform
  (cpl:with-fresh-task-trees ()
    (let ((condition (handler-case (progn (plt:apply-rules 'fixture-notes) nil)
                       (plt:no-recorded-task-tree (condition) condition))))
      (is (typep condition 'plt:no-recorded-task-tree))
      (when condition
        (is (eq 'fixture-notes (plt:no-recorded-task-tree-top-level-name condition)))))
    (signals plt:no-recorded-task-tree (plt:rule-input-schema 'plt:both-hands-rule 'fixture-notes))))

(test rules-apply-to-a-task-tree-given-itself
  (let ((tree (cpl:with-fresh-task-trees ()
                (performed 'fixture-notes '(:a :b))
                (tree-of 'fixture-notes))))
    (plt:with-rule-registry (:only '())
      (register-swap-notes-rule)
      (is (eq 'swap-notes-rule (plt:apply-rules tree)))
      (is (= 1 (length (plt:rule-applications tree)))))
    (cpl:with-fresh-task-trees ()
      (cpl:register-top-level-task-tree 'fixture-notes tree)
      (is (equal '((:note :b) (:note :a)) (performed 'fixture-notes '(:a :b)))))))
