;;;; Tests of src/prolog/compiler.lisp: clauses and the control constructs behave as in Prolog.

(in-package #:cram-xform.prolog.tests)

(def-suite compiler :in prolog
  :description "Compiled clauses and the control constructs: cut, negation, ->, findall, ...")

(in-suite compiler)

(prolog:def-fact-group compiler-test-predicates ()
  (prolog:<- (test-colour red))
  (prolog:<- (test-colour green))
  (prolog:<- (test-colour blue))

  (prolog:<- (test-first-colour ?colour)
    (test-colour ?colour)
    (cut))

  ;; The cut commits to this clause: the second clause is not tried once
  ;; the first has passed its cut.
  (prolog:<- (test-classify ?colour warm)
    (== ?colour red)
    (cut))
  (prolog:<- (test-classify ?_ cold))

  ;; Each of these has a second clause, which is only tried when the cut of
  ;; the first clause is local to its construct.
  (prolog:<- (test-cut-in-condition first)
    (-> (cut) (fail)))
  (prolog:<- (test-cut-in-condition second))

  (prolog:<- (test-cut-in-branch ?colour)
    (or (and (test-colour ?colour) (cut))
        (== ?colour none)))

  (prolog:<- (test-cut-inside-call ?colour)
    (call (and (test-colour ?colour) (cut))))
  (prolog:<- (test-cut-inside-call second))

  (prolog:<- (test-cut-inside-not)
    (not (and (test-colour ?colour) (cut) (== ?colour green))))

  (prolog:<- (test-count . ?arguments)
    (lisp-fun length ?arguments ?count)
    (== ?count 3))

  (prolog:<- (test-pair (?first ?second) ?first ?second)))

(test facts-and-rules-give-their-solutions-in-order
  (is (equal '(red green blue) (values-of '?c '(test-colour ?c))))
  (is (equal '(((?first . 1) (?second . 2)))
             (solutions '(test-pair (1 2) ?first ?second))))
  (is (equal '((1 2)) (values-of '?pair '(test-pair ?pair 1 2)))))

(test a-dotted-head-takes-any-number-of-arguments
  (is-true (provable-p '(test-count a b c)))
  (is-false (provable-p '(test-count a b))))

(test cut-commits-to-the-clause-and-to-the-choices-before-it
  (is (equal '(red) (values-of '?c '(test-first-colour ?c))))
  (is (equal '(warm) (values-of '?class '(test-classify red ?class))))
  (is (equal '(cold) (values-of '?class '(test-classify green ?class))))
  (is (equal '(red) (values-of '?c '(and (test-colour ?c) (cut)))))
  (is (equal '(red red red) (values-of '?c '(and (member ?_ (1 2 3)) (test-first-colour ?c))))))

(test cut-in-a-branch-of-or-cuts-the-clause
  (is (equal '(red) (values-of '?c '(test-cut-in-branch ?c)))))

(test cut-is-local-to-conditions-calls-and-negations
  (is (equal '(second) (values-of '?c '(test-cut-in-condition ?c))))
  (is (equal '(red second) (values-of '?c '(test-cut-inside-call ?c))))
  (is-true (provable-p '(test-cut-inside-not))))

(test negation-is-failure-to-prove-and-binds-nothing
  (is-true (provable-p '(not (test-colour yellow))))
  (is-false (provable-p '(not (test-colour red))))
  (is (equal '(((?c . green)))
             (solutions '(and (test-colour ?c) (not (== ?c red)) (not (== ?c blue))))))
  (is (equal '(nil) (solutions '(not (not (== ?x 1)))))
      "a double negation proves without binding ?x"))

(test a-negated-unification-is-a-test-that-binds-nothing
  (is-false (provable-p '(not (== ?x ?y))))
  (is-false (provable-p '(not (== (f ?x) (f 1)))))
  (is (equal '(((?x . 1) (?y . 3))) (solutions '(and (== ?x 1) (not (== ?x 2)) (== ?y 3)))))
  (is (equal '(5) (values-of '?x '(and (not (== (a ?x) (b ?y))) (== ?x 5)))))
  (is (equal '(2) (values-of '?x '(and (member ?x (1 2)) (not (== ?x 1)))))))

(test if-then-else-takes-the-first-solution-of-its-condition
  (is (equal '(((?c . red) (?result . found)))
             (solutions '(-> (test-colour ?c) (== ?result found) (== ?result none)))))
  (is (equal '(((?result . none)))
             (solutions '(-> (test-colour yellow) (== ?result found) (== ?result none)))))
  (is (null (solutions '(-> (test-colour yellow) (true)))))
  (is (equal '(1 2) (values-of '?x '(-> (true) (member ?x (1 2)) (fail))))
      "the then branch may have several solutions"))

(test once-keeps-the-first-solution
  (is (equal '(red) (values-of '?c '(once (test-colour ?c))))))

(test findall-collects-every-solution-in-order
  (is (equal '((red green blue)) (values-of '?all '(findall ?c (test-colour ?c) ?all))))
  (is (equal '(((red . 1) (green . 1) (red . 2) (green . 2)))
             (values-of '?all '(findall (?c . ?n) (and (member ?n (1 2)) (member ?c (red green))) ?all))))
  (is (equal '(()) (values-of '?all '(findall ?c (test-colour yellow) ?all))))
  (is (null (solutions '(findall ?c (test-colour ?c) (red))))))

(test findall-copies-unbound-variables-of-the-template
  (let ((all (first (values-of '?all '(findall (?c ?free) (test-colour ?c) ?all)))))
    (is (= 3 (length all)))
    (is (every (lambda (entry) (cut:is-var (second entry))) all))
    (is (not (eq (second (first all)) (second (second all)))))))

(test forall-holds-when-every-solution-passes
  (is-true (provable-p '(forall (member ?x (red green)) (test-colour ?x))))
  (is-false (provable-p '(forall (member ?x (red yellow)) (test-colour ?x)))))

(test unification-boundness-and-groundness
  (is (equal '((f 1)) (values-of '?x '(== ?x (f 1)))))
  (is-false (provable-p '(== (f ?x) (g ?x))))
  (is-true (provable-p '(bound (f ?x))))
  (is-false (provable-p '(bound ?x)))
  (is-true (provable-p '(and (== ?x 1) (bound ?x))))
  (is-false (provable-p '(ground (f ?x))))
  (is-true (provable-p '(and (== ?x (g 1)) (ground (f ?x))))))

(test lisp-fun-and-lisp-pred-call-lisp-on-resolved-arguments
  (is (equal '(5) (values-of '?sum '(and (== ?a 2) (lisp-fun + ?a 3 ?sum)))))
  (is (equal '((1 2 3)) (values-of '?list '(lisp-fun list 1 2 3 ?list))))
  (is-true (provable-p '(lisp-pred < 1 2)))
  (is-false (provable-p '(lisp-pred < 2 1)))
  (is-true (provable-p '(lisp-pred cut:is-var ?unbound))
           "an unbound variable reaches Lisp as a ?symbol"))

(test call-adds-arguments-to-a-goal
  (is (equal '(red green blue) (values-of '?c '(call test-colour ?c))))
  (is (equal '(((?a . 1) (?b . 2))) (solutions '(call (test-pair (1 2)) ?a ?b))))
  (is (equal '(red) (values-of '?c '(and (== ?goal (test-colour ?c)) (call ?goal) (cut))))))

(test malformed-clauses-are-refused-with-a-condition
  (signals prolog:prolog-syntax-error
    (prolog:def-fact-group compiler-test-malformed ()
      (prolog:<- ("not a functor" ?x))))
  (signals prolog:prolog-syntax-error
    (prolog:def-fact-group compiler-test-malformed ()
      (prolog:<- (test-malformed ?x) 42)))
  (signals prolog:prolog-syntax-error
    (prolog:def-fact-group compiler-test-malformed ()
      (prolog:<- (test-malformed ?x) (not ?x ?x))))
  (is-false (prolog::find-predicate 'test-malformed)
            "a refused group defines nothing"))
