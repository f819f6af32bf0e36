;;;; Tests of src/prolog/query-check.lisp: a query is checked, without proving it, for syntax and for what it calls with how many arguments.

(in-package #:cram-xform.prolog.tests)

(def-suite query-check :in prolog
  :description "check-query: parses, defined predicates, numbers of arguments.")

(in-suite query-check)

(defvar *check-proved* 0
  "How many times a goal of the checked fixture predicates ran.")

(defun note-check-proved ()
  "Count one goal run."
  (incf *check-proved*))

(prolog:def-prolog-primitive test-check-pair (left right)
  "LEFT and RIGHT unify."
  (prolog:unify-terms left right))

(prolog:def-fact-group query-check-test-predicates ()
  (prolog:<- (test-check-fine ?x)
    (lisp-pred note-check-proved)
    (test-check-pair ?x a))
  (prolog:<- (test-check-deep ?x)
    (test-check-fine ?x))
  ;; A clause calling a predicate of its own with a number of arguments it
  ;; has no clause for, and one calling a Lisp predicate with too many.
  (prolog:<- (test-check-wrong-inside ?x)
    (test-check-fine ?x ?x))
  (prolog:<- (test-check-lisp-wrong-inside ?x)
    (not (test-check-pair ?x ?x ?x)))
  (prolog:<- (test-check-undefined-inside ?x)
    (or (== ?x 1) (test-check-nowhere ?x))))

(test a-query-calling-defined-predicates-rightly-passes-unproved
  (setf *check-proved* 0)
  (let ((query '(and (test-check-deep ?x) (findall ?y (member ?y (1 2)) ?ys) (call ?goal))))
    (is (eq query (prolog:check-query query)))
    (is (= 0 *check-proved*) "nothing is proved")))

(test a-query-calling-a-predicate-with-the-wrong-number-of-arguments-is-refused
  (handler-case (progn (prolog:check-query '(and (true) (test-check-pair a))) (fail "no condition"))
    (prolog:predicate-arity-error (condition)
      (is (string= "TEST-CHECK-PAIR" (prolog:predicate-arity-error-name condition)))
      (is (= 1 (prolog:predicate-arity-error-arity condition)))))
  (signals prolog:predicate-arity-error (prolog:check-query '(forall (member ?x (1)) (length ?x))))
  (handler-case (progn (prolog:check-query '(not (test-check-fine a b))) (fail "no condition"))
    (prolog:undefined-predicate (condition)
      (is (string= "TEST-CHECK-FINE" (prolog:undefined-predicate-name condition)))
      (is (= 2 (prolog:undefined-predicate-arity condition))))))

(test wrong-calls-in-the-clauses-a-query-reaches-are-refused
  (signals prolog:undefined-predicate (prolog:check-query '(test-check-wrong-inside ?x)))
  (signals prolog:predicate-arity-error (prolog:check-query '(test-check-lisp-wrong-inside ?x)))
  (signals prolog:undefined-predicate (prolog:check-query '(test-check-undefined-inside ?x)))
  (is-true (provable-p '(test-check-undefined-inside 1))
           "the prover itself meets the undefined predicate only on the branch that calls it"))

(test malformed-queries-and-undefined-predicates-are-refused
  (signals prolog:prolog-syntax-error (prolog:check-query '(and (not))))
  (signals prolog:prolog-syntax-error (prolog:check-query '("not a goal")))
  (signals prolog:undefined-predicate (prolog:check-query '(test-check-no-such-predicate ?x))))
