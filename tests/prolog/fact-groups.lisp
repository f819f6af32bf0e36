;;;; Tests of src/prolog/fact-groups.lisp: redefining groups and who may define a functor.

(in-package #:cram-xform.prolog.tests)

(def-suite fact-groups :in prolog
  :description "def-fact-group: replacement, extendable functors, removal.")

(in-suite fact-groups)

(test redefining-a-fact-group-replaces-its-clauses
  (prolog:def-fact-group fact-groups-test-replaced ()
    (prolog:<- (test-replaced-colour red))
    (prolog:<- (test-replaced-colour green))
    (prolog:<- (test-replaced-shape round)))
  (is (equal '(red green) (values-of '?c '(test-replaced-colour ?c))))
  (prolog:def-fact-group fact-groups-test-replaced ()
    (prolog:<- (test-replaced-colour blue)))
  (is (equal '(blue) (values-of '?c '(test-replaced-colour ?c))))
  (signals prolog:undefined-predicate (prolog:prolog '(test-replaced-shape ?s)))
  (is-true (prolog:remove-fact-group 'fact-groups-test-replaced))
  (signals prolog:undefined-predicate (prolog:prolog '(test-replaced-colour ?c))))

(test a-functor-of-another-group-needs-to-be-declared-extendable
  (prolog:def-fact-group fact-groups-test-owner ()
    (prolog:<- (test-owned one)))
  (handler-case (progn (prolog:def-fact-group fact-groups-test-intruder ()
                         (prolog:<- (test-owned two)))
                       (fail "no condition"))
    (prolog:fact-group-conflict (condition)
      (is (equal '(fact-groups-test-owner) (prolog:fact-group-conflict-owners condition)))
      (is (eq 'fact-groups-test-intruder (prolog:fact-group-conflict-group condition)))
      (is (search "TEST-OWNED" (princ-to-string condition)))))
  (is (equal '(one) (values-of '?x '(test-owned ?x))) "the refused group changed nothing")
  (prolog:def-fact-group fact-groups-test-extender (test-owned)
    (prolog:<- (test-owned two)))
  (is (equal '(one two) (values-of '?x '(test-owned ?x))))
  (prolog:remove-fact-group 'fact-groups-test-extender)
  (prolog:remove-fact-group 'fact-groups-test-owner))

(test an-owner-can-declare-its-functor-extendable-for-everyone
  (prolog:def-fact-group fact-groups-test-open-owner (test-open)
    (prolog:<- (test-open one)))
  (prolog:def-fact-group fact-groups-test-open-extender ()
    (prolog:<- (test-open two)))
  (is (equal '(one two) (values-of '?x '(test-open ?x))))
  (prolog:def-fact-group fact-groups-test-open-owner (test-open)
    (prolog:<- (test-open uno)))
  (is (equal '(uno two) (values-of '?x '(test-open ?x)))
      "a redefined group keeps its place among the groups")
  (prolog:remove-fact-group 'fact-groups-test-open-extender)
  (prolog:remove-fact-group 'fact-groups-test-open-owner))

(defmacro test-fact (head)
  "A clause of HEAD, written through a macro."
  `(prolog:<- ,head))

(test clauses-may-come-from-macros-and-from-a-foreign-arrow
  (eval `(prolog:def-fact-group fact-groups-test-written ()
           (test-fact (test-written macro))
           (,(intern "<-" :cram-xform.prolog.tests.elsewhere) (test-written foreign-arrow))))
  (is (equal '(macro foreign-arrow) (values-of '?how '(test-written ?how))))
  (prolog:remove-fact-group 'fact-groups-test-written))

(test a-clause-outside-a-fact-group-is-an-error
  (signals error (eval '(prolog:<- (test-stray ?x)))))

(test control-constructs-cannot-be-redefined
  (signals prolog:fact-group-conflict
    (prolog:def-fact-group fact-groups-test-redefining-not ()
      (prolog:<- (not ?x)))))
