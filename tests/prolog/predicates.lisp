;;;; Tests of src/prolog/predicates.lisp: predicates by name and arity, and the first-argument index.

(in-package #:cram-xform.prolog.tests)

(def-suite predicates :in prolog
  :description "The predicate registry and the clause index.")

(in-suite predicates)

(defpackage #:cram-xform.prolog.tests.elsewhere
  (:use #:cl))

(prolog:def-fact-group predicates-test-facts ()
  (prolog:<- (test-located cup table))
  (prolog:<- (test-located bowl counter))
  (prolog:<- (test-located ?anything floor))
  (prolog:<- (test-located (inside ?container) ?container))
  (prolog:<- (test-located spoon drawer))
  (prolog:<- (test-arity a))
  (prolog:<- (test-arity a b)))

(defun choicepoints-after-first-solution (query)
  "How many choicepoints QUERY leaves after its first solution."
  (let ((running (prolog::start-query query '())))
    (prolog::next-solution running)
    (loop for choicepoint = (prolog::machine-choicepoints (prolog::query-machine running))
            then (prolog::choicepoint-previous choicepoint)
          while choicepoint count t)))

(test the-first-argument-selects-the-matching-clauses-in-order
  (is (equal '(table floor) (values-of '?place '(test-located cup ?place))))
  (is (equal '(floor drawer) (values-of '?place '(test-located spoon ?place))))
  (is (equal '(floor box) (values-of '?place '(test-located (inside box) ?place))))
  (is (equal '(cup bowl :variable (inside :variable) spoon)
             (mapcar (lambda (solution)
                       (let ((thing (cut:var-value '?thing solution)))
                         (cond ((cut:is-var thing) :variable)
                               ((consp thing) (list (first thing) :variable))
                               (t thing))))
                     (solutions '(test-located ?thing ?_))))))

(test a-constant-first-argument-with-one-matching-clause-leaves-no-choicepoint
  (is (= 0 (choicepoints-after-first-solution '(test-arity a))))
  (is (= 1 (choicepoints-after-first-solution '(test-located cup ?place)))))

(test predicates-are-found-by-name-from-any-package
  (let ((query (list (intern "TEST-LOCATED" :cram-xform.prolog.tests.elsewhere)
                     'cup (intern "?WHERE" :cram-xform.prolog.tests.elsewhere))))
    (is (equal '(table floor)
               (values-of (intern "?WHERE" :cram-xform.prolog.tests.elsewhere) query)))))

(test the-arity-tells-predicates-of-one-name-apart
  (is-true (provable-p '(test-arity a)))
  (is-true (provable-p '(test-arity a b)))
  (is-false (provable-p '(test-arity b)))
  (handler-case (progn (prolog:prolog '(test-arity a b c)) (fail "no condition"))
    (prolog:undefined-predicate (condition)
      (is (string= "TEST-ARITY" (prolog:undefined-predicate-name condition)))
      (is (= 3 (prolog:undefined-predicate-arity condition))))))
