;;;; Tests of src/prolog/unify.lisp: unification of patterns under binding sets.

(in-package #:cram-xform.prolog.tests)

(def-suite unify :in prolog
  :description "prolog:unify on patterns and binding sets.")

(in-suite unify)

(test atoms-unify-when-equal
  (is-true (prolog:unify-p 'a 'a))
  (is-false (prolog:unify-p 'a 'b))
  (is-true (prolog:unify-p "kitchen" (copy-seq "kitchen")))
  (is-false (prolog:unify-p "kitchen" "Kitchen"))
  (is-true (prolog:unify-p 1 1))
  (is-false (prolog:unify-p 1 1.0))
  (is-false (prolog:unify-p 'a '(a))))

(test variables-bind-and-chains-are-followed
  (multiple-value-bind (bindings ok) (prolog:unify '(f ?x ?y) '(f ?y 3))
    (is-true ok)
    (is (eql 3 (cut:var-value '?x bindings)))
    (is (eql 3 (cut:var-value '?y bindings))))
  (multiple-value-bind (bindings ok) (prolog:unify '?x 'a '((?x . b)))
    (is (null bindings))
    (is-false ok))
  (multiple-value-bind (bindings ok) (prolog:unify '?x '?x)
    (is (null bindings))
    (is-true ok)))

(test the-anonymous-variable-matches-anything-and-binds-nothing
  (multiple-value-bind (bindings ok) (prolog:unify '(f ?_ ?_) '(f 1 2))
    (is-true ok)
    (is (null bindings)))
  (is (equal '((?x . 2)) (prolog:unify '(f ?_ ?x) '(f (deep (list)) 2)))))

(test nested-lists-unify-element-by-element
  (let ((bindings (prolog:unify '(a (b ?x (c ?y)) . ?rest) '(a (b 1 (c (2 3))) d e))))
    (is (eql 1 (cut:var-value '?x bindings)))
    (is (equal '(2 3) (cut:var-value '?y bindings)))
    (is (equal '(d e) (cut:var-value '?rest bindings))))
  (is-false (prolog:unify-p '(a b) '(a b c)))
  (is-false (prolog:unify-p '(a (b ?x)) '(a (b 1 2))))
  (is-true (prolog:unify-p '(?x ?x) '((1 2) (1 2))))
  (is-false (prolog:unify-p '(?x ?x) '((1 2) (1 3)))))

(test lazy-lists-unify-as-the-lists-they-stand-for
  (let ((lazy (cut:lazy-list ((i 1)) (when (<= i 3) (cut:cont i (1+ i))))))
    (is (equal '(2 3) (cut:force-ll (cut:var-value '?rest (prolog:unify '(1 . ?rest) lazy)))))
    (is-true (prolog:unify-p '(1 2 3) lazy))))
