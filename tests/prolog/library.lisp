;;;; Tests of src/prolog/library.lisp: member, append, length, comparisons, bagof and setof.

(in-package #:cram-xform.prolog.tests)

(def-suite library :in prolog
  :description "The standard predicates.")

(in-suite library)

(prolog:def-fact-group library-test-facts ()
  (prolog:<- (test-age peter 7))
  (prolog:<- (test-age ann 11))
  (prolog:<- (test-age pat 8))
  (prolog:<- (test-age tom 11))
  (prolog:<- (test-class peter a))
  (prolog:<- (test-class ann b))
  (prolog:<- (test-class pat a))
  (prolog:<- (test-class tom b)))

(test member-enumerates-lists-and-lazy-lists
  (is (equal '(a b c) (values-of '?x '(member ?x (a b c)))))
  (is-true (provable-p '(member (b ?y) ((a 1) (b 2)))))
  (is-false (provable-p '(member d (a b c))))
  (let ((naturals (cut:lazy-list ((i 0)) (cut:cont i (1+ i)))))
    (is (equal '(0 1 2) (mapcar (lambda (solution) (cut:var-value '?x solution))
                                (cut:force-ll (cut:lazy-take 3 (prolog:prolog `(member ?x ,naturals)))))))
    (is-true (provable-p `(member 100 ,naturals)))))

(test append-joins-and-splits-lists
  (is (equal '((1 2 3)) (values-of '?l '(append (1) (2 3) ?l))))
  (is (equal '(() (1) (1 2)) (values-of '?front '(append ?front ?_ (1 2))))))

(test length-counts-and-makes-lists
  (is (equal '(3) (values-of '?n '(length (a b c) ?n))))
  (is (equal '(0) (values-of '?n '(length () ?n))))
  (is (= 2 (length (first (values-of '?l '(length ?l 2))))))
  (is-false (provable-p '(length (a . ?tail) ?n))))

(test comparisons-compare-numbers
  (is-true (provable-p '(< 1 2)))
  (is-false (provable-p '(> 1 2)))
  (is-true (provable-p '(<= 2 2)))
  (is-true (provable-p '(>= 3 2)))
  (is-true (provable-p '(equal (a ?x) (a 1)))))

(test bagof-groups-by-the-free-variables-and-fails-on-no-solution
  (is (equal '(((?class . a) (?names peter pat)) ((?class . b) (?names ann tom)))
             (solutions '(bagof ?name (test-class ?name ?class) ?names))))
  (is (equal '((peter ann pat tom)) (values-of '?names '(bagof ?name (^ ?class (test-class ?name ?class)) ?names))))
  (is (null (solutions '(bagof ?name (test-class ?name c) ?names)))))

(test setof-sorts-and-removes-duplicates
  (is (equal '((7 8 11)) (values-of '?ages '(setof ?age (^ ?name (test-age ?name ?age)) ?ages))))
  (is (equal '((ann tom)) (values-of '?names '(setof ?name (test-age ?name 11) ?names))))
  (is (equal '(((?age . 7) (?names peter)) ((?age . 8) (?names pat)) ((?age . 11) (?names ann tom)))
             (solutions '(setof ?name (test-age ?name ?age) ?names)))))

(test findall-keeps-order-and-duplicates-where-setof-does-not
  (is (equal '((7 11 8 11)) (values-of '?ages '(findall ?age (test-age ?_ ?age) ?ages))))
  (is (equal '((7 8 11)) (values-of '?ages '(setof ?age (^ ?name (test-age ?name ?age)) ?ages)))))
