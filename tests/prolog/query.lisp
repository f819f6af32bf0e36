;;;; Tests of src/prolog/query.lisp: the lazy list of solutions, its binding sets, bad queries.

(in-package #:cram-xform.prolog.tests)

(def-suite query :in prolog
  :description "prolog: laziness, binding sets, conditions of bad queries.")

(in-suite query)

(defvar *naturals-computed* 0
  "How many times the recursive clause of TEST-NATURAL has been entered.")

(defun note-natural-computed (n)
  "Count one more natural number computed and return N's successor."
  (incf *naturals-computed*)
  (1+ n))

(prolog:def-fact-group query-test-predicates ()
  (prolog:<- (test-natural 0))
  (prolog:<- (test-natural ?n)
    (test-natural ?m)
    (lisp-fun note-natural-computed ?m ?n))
  (prolog:<- (test-same ?x ?x))
  (prolog:<- (test-explode ?x)
    (lisp-pred error "exploded on ~s" ?x)))

(test a-predicate-with-infinitely-many-solutions-gives-its-first-ones
  (setf *naturals-computed* 0)
  (let ((naturals (prolog:prolog '(test-natural ?n))))
    (is (eql 0 (cut:var-value '?n (car naturals))) "car gives the first solution, as in CRAM")
    (is (= 0 *naturals-computed*) "nothing beyond the first solution is computed")
    (is (equal '(0 1 2 3 4) (mapcar (lambda (solution) (cut:var-value '?n solution))
                                    (cut:force-ll (cut:lazy-take 5 naturals)))))
    ;; The k-th solution of this left recursion takes k steps: 1+2+3+4 for
    ;; the first five, and none for a sixth.
    (is (= 10 *naturals-computed*))
    (is (eql 10 (cut:var-value '?n (cut:lazy-elt naturals 10))))))

(test map-solutions-visits-each-solution-once-in-order
  (let ((seen '()))
    (is (= 3 (prolog:map-solutions (lambda (solution) (push (cut:var-value '?x solution) seen))
                                   '(member ?x (a b c)))))
    (is (equal '(c b a) seen)))
  (let ((count 0))
    (is (= 1 (prolog:do-solutions (solution '(member ?x (1 2 3)) '((?x . 2)))
               (is (equal '((?x . 2)) solution))
               (incf count))))
    (is (= 1 count))))

(test a-query-without-solutions-is-nil-and-a-solution-without-bindings-is-empty
  (is (null (prolog:prolog '(fail))))
  (is (equal '(nil) (solutions '(true)))))

(test solutions-bind-the-query-variables-in-their-order-and-keep-the-given-bindings
  (is (equal '(((?a . 1) (?b . 2))) (solutions '(and (== (?a ?b) ?_) (== ?b 2) (== ?a 1)))))
  (is (equal '(((?b . 2) (?a . 1))) (solutions '(and (== ?b 2) (== ?a 1)))))
  (is (equal '(((?x . 1) (?given . yes))) (solutions '(== ?x 1) '((?given . yes)))))
  (is (equal '(((?x . 5) (?y . 5))) (solutions '(test-same ?x ?y) '((?y . 5)))))
  (is (equal '(((?x . 5) (?z . 0))) (solutions '(test-same ?x 5) '((?z . 0)))))
  (is (null (solutions '(== ?x 2) '((?x . 1))))))

(test unbound-variables-in-solutions-are-variables
  (is (equal '(((?y . ?x))) (solutions '(test-same ?x ?y))))
  (let ((value (cut:var-value '?x (first (solutions '(== ?x (f ?_)))))))
    (is (eq 'f (first value)))
    (is (cut:is-var (second value)))))

(test unbound-variables-reach-lisp-as-the-symbols-they-were-written-as
  (let ((path '((goal (perform ?designator)) (top-level plan))))
    (is-true (provable-p '(lisp-pred equal ?path ((goal (perform ?designator)) (top-level plan)))
                         `((?path . ,path))))
    (is (equal (list path) (values-of '?copy '(lisp-fun copy-tree ?path ?copy) `((?path . ,path)))))))

(test terms-with-long-lists-go-in-and-out-without-deep-recursion
  (let* ((long (loop for index below 200000 collect index))
         (with-variable (append long '(?end))))
    (is (equal long (first (values-of '?copy '(== ?copy ?list) `((?list . ,long))))))
    (is (equal '(200000) (values-of '?length '(lisp-fun length ?list ?length) `((?list . ,long)))))
    (let ((value (first (values-of '?list `(== ?list ,with-variable)))))
      (is (= 200001 (length value)))
      (is (eq '?end (car (last value)))))
    (is (equal '(done) (values-of '?end `(and (== ?list ,with-variable) (== ?list ,(append long '(done)))))))
    (is-true (prolog:unify-p with-variable (append long '(x))))))

(test a-query-that-does-not-parse-signals-a-syntax-error-naming-it
  (handler-case (progn (prolog:prolog '(and (test-natural ?n) "a string")) (fail "no condition"))
    (prolog:prolog-syntax-error (condition)
      (is (equal "a string" (prolog:prolog-error-form condition)))
      (is (equal '(and (test-natural ?n) "a string") (prolog:prolog-error-context condition)))))
  (signals prolog:prolog-syntax-error (prolog:prolog 42))
  (signals prolog:prolog-syntax-error (prolog:prolog '(?functor a)))
  (signals prolog:prolog-syntax-error (prolog:prolog '(not)))
  (signals prolog:prolog-syntax-error (prolog:prolog '(test-natural . ?n))))

(test a-query-calling-an-unknown-predicate-signals-naming-it
  (handler-case (progn (prolog:prolog '(and (true) (test-no-such-predicate 1 ?x))) (fail "no condition"))
    (prolog:undefined-predicate (condition)
      (is (string= "TEST-NO-SUCH-PREDICATE" (prolog:undefined-predicate-name condition)))
      (is (= 2 (prolog:undefined-predicate-arity condition)))
      (is (search "TEST-NO-SUCH-PREDICATE/2" (princ-to-string condition)))))
  (signals prolog:undefined-predicate (prolog:prolog '(call test-no-such-predicate))))

(test an-error-in-lisp-aborts-the-query
  (let ((solutions (prolog:prolog '(or (true) (test-explode 1)))))
    (is (equal '(nil) (list (car solutions))))
    (signals simple-error (cut:lazy-cdr solutions))
    (signals prolog:query-aborted (cut:lazy-cdr solutions))))
