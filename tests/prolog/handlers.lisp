;;;; Tests of src/prolog/handlers.lisp: predicates written in Lisp, as handlers and as primitives.

(in-package #:cram-xform.prolog.tests)

(def-suite handlers :in prolog
  :description "def-prolog-handler and def-prolog-primitive.")

(in-suite handlers)

(defvar *handler-solutions-computed* 0
  "How many solutions TEST-HANDLER-NATURAL has computed.")

(prolog:def-prolog-handler test-handler-natural (bindings ?n)
  "Every natural number for ?N, lazily."
  (cut:lazy-list ((i 0))
    (incf *handler-solutions-computed*)
    (multiple-value-bind (new-bindings ok) (prolog:unify ?n i bindings)
      (if ok (cut:cont new-bindings (1+ i)) (cut:next (1+ i))))))

(prolog:def-prolog-handler test-handler-sum (bindings ?a ?b ?sum)
  (let ((a (cut:var-value ?a bindings))
        (b (cut:var-value ?b bindings)))
    (when (and (numberp a) (numberp b))
      (multiple-value-bind (new-bindings ok) (prolog:unify ?sum (+ a b) bindings)
        (when ok (list new-bindings))))))

(prolog:def-prolog-handler test-handler-optional (bindings ?x &optional (?y 'default))
  (multiple-value-bind (new-bindings ok) (prolog:unify (list ?x ?y) '(given default) bindings)
    (when ok (list new-bindings))))

(prolog:def-prolog-primitive test-primitive-element (element list)
  "ELEMENT is an element of the list LIST."
  (prolog:list-solutions list (lambda (candidate) (prolog:unify-terms element candidate))))

(prolog:def-prolog-primitive test-primitive-in-vector (element vector)
  "ELEMENT is an element of VECTOR, from its second element on."
  (prolog:vector-solutions vector (lambda (candidate) (prolog:unify-terms element candidate))
                           :start 1))

(prolog:def-prolog-primitive test-primitive-below (number limit)
  "NUMBER counts up from 0 to below LIMIT, each counted only when asked for."
  (let ((next 0))
    (prolog:candidate-solutions (lambda ()
                                  (if (< next limit)
                                      (values (prog1 next (incf next)) t)
                                      (values nil nil)))
                                (lambda (candidate) (prolog:unify-terms number candidate)))))

(prolog:def-prolog-primitive test-primitive-double (number double)
  (and (numberp number) (prolog:unify-terms double (* 2 number))))

(test a-handler-gives-its-solutions-lazily
  (setf *handler-solutions-computed* 0)
  (is (equal '(0 1 2) (mapcar (lambda (solution) (cut:var-value '?n solution))
                              (cut:force-ll (cut:lazy-take 3 (prolog:prolog '(test-handler-natural ?n)))))))
  (is (<= *handler-solutions-computed* 4))
  (is-true (provable-p '(test-handler-natural 7)))
  (is (equal '(3) (values-of '?s '(and (test-handler-natural ?n) (== ?n 1) (test-handler-sum ?n 2 ?s) (cut))))))

(test a-handler-sees-its-arguments-with-the-current-bindings
  (is (equal '(5) (values-of '?s '(and (== ?a 2) (test-handler-sum ?a 3 ?s)))))
  (is-false (provable-p '(test-handler-sum ?a 3 ?s)))
  (is-false (provable-p '(test-handler-sum 1 2 4))))

(test a-handler-with-optional-arguments
  (is-true (provable-p '(test-handler-optional given)))
  (is-false (provable-p '(test-handler-optional given other)))
  (signals prolog:predicate-arity-error (prolog:prolog '(test-handler-optional a b c))))

(test a-primitive-works-on-the-prover-s-terms
  (is (equal '(a b c) (values-of '?x '(test-primitive-element ?x (a b c)))))
  (is (equal '(b) (values-of '?x '(and (test-primitive-element ?x (a b c)) (== ?x b)))))
  (is (equal '(6) (values-of '?d '(test-primitive-double 3 ?d))))
  (is (equal '(b c) (values-of '?x `(test-primitive-in-vector ?x ,(vector 'a 'b 'c)))))
  (is (equal '(0 1 2) (values-of '?n '(test-primitive-below ?n 3))))
  (is (equal '(2) (values-of '?n '(and (test-primitive-below ?n 1000000) (== ?n 2) (cut)))))
  (is-false (provable-p '(test-primitive-double ?n ?d)))
  (is (equal '(1 2) (values-of '?x `(test-primitive-element ?x ,(cut:lazy-list ((i 1)) (when (<= i 2) (cut:cont i (1+ i)))))))))

(test definitions-in-lisp-and-clauses-exclude-each-other
  (signals prolog:fact-group-conflict
    (prolog:def-fact-group handlers-test-clash ()
      (prolog:<- (test-primitive-double 1 2))))
  (signals prolog:fact-group-conflict
    (prolog:def-prolog-handler test-colour (bindings ?x)
      (list (cut:add-bdg ?x 'purple bindings))))
  (signals prolog:fact-group-conflict
    (prolog:def-prolog-primitive not (goal)
      (prolog:unbound-variable-p goal))))

(prolog:def-prolog-primitive test-primitive-path-of (index path)
  "PATH is the INDEX-th of two Lisp paths, bound through unify-value."
  (let ((paths '(((goal (perform ?designator) :call 2) (top-level plan))
                 ((goal (perform ?designator)) (top-level plan)))))
    (prolog:list-solutions (alexandria:iota 2)
                           (lambda (candidate)
                             (and (prolog:unify-terms index candidate)
                                  (prolog:unify-value path (nth candidate paths)))))))

(test a-value-bound-as-lisp-data-unifies-as-any-term-and-comes-back-as-it-is
  ;; Both paths come back, the ?designator in them as data.
  (is (equal '(((goal (perform ?designator) :call 2) (top-level plan))
               ((goal (perform ?designator)) (top-level plan)))
             (values-of '?path '(test-primitive-path-of ?_ ?path))))
  ;; Inside a bigger term of the query.
  (is (equal '((((goal (perform ?designator)) (top-level plan)) done))
             (values-of '?pair '(and (test-primitive-path-of 1 ?path) (== ?pair (?path done))))))
  ;; A partly bound term is unified with the value, not overwritten.
  (is (equal '(0) (values-of '?index '(test-primitive-path-of ?index ((goal ?form :call 2) . ?_)))))
  (is (equal '((goal (perform ?designator) :call 2) (goal (perform ?designator)))
             (values-of '?part '(test-primitive-path-of ?_ (?part ?_)))))
  ;; Backtracking unbinds it: the second branch sees ?path free.
  (is (equal '(3) (values-of '?path '(or (and (test-primitive-path-of 0 ?path) fail) (== ?path 3))))))
