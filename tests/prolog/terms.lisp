;;;; Tests of src/prolog/terms.lisp: moving terms in and out of the machine, and their standard order.

(in-package #:cram-xform.prolog.tests)

(def-suite terms :in prolog
  :description "Terms: export and import, copies, the standard order.")

(in-suite terms)

(test the-standard-order-ranks-numbers-symbols-strings-then-lists
  (is (equal '(1 2.5 3 #\a apple banana "apple" (a) (a b) (b))
             (prolog::sort-terms (list '(b) "apple" 'banana 3 '(a b) #\a 2.5 'apple 1 '(a))))))

(test sorting-terms-removes-identical-ones-and-keeps-other-objects-in-order
  (let ((first-object (vector 1)) (second-object (vector 1)))
    (is (equal (list 'a first-object second-object)
               (prolog::sort-terms (list first-object 'a second-object first-object 'a))))))

(test resolving-a-term-shares-what-holds-no-variable
  (let* ((machine (prolog::make-machine))
         (tail (prolog::fresh-variable machine))
         (element (prolog::fresh-variable machine))
         (ground (list 'a (list 'b 'c) 'd)))
    (is (eq ground (prolog:resolved-term ground)))
    (prolog::machine-unify machine tail '(y z))
    (prolog::machine-unify machine element 'x)
    (let ((through-link (list* 'w tail)))
      (is (equal '(w y z) (prolog:resolved-term through-link))))
    (let* ((shared (list 'e 'f))
           (term (list 'a element shared))
           (resolved (prolog:resolved-term term)))
      (is (equal '(a x (e f)) resolved))
      (is (eq shared (third resolved))))
    (let ((open (list* 1 2 (prolog::fresh-variable machine '?rest))))
      (is (equal '(1 2 . ?rest) (prolog:term-pattern open))))))

(test exported-variables-come-back-as-the-same-variables
  (let* ((machine (prolog::make-machine))
         (variable (prolog::fresh-variable machine))
         (map (prolog::make-variable-map))
         (exported (prolog::export-term (list 'f variable variable) map)))
    (is (cut:is-var (second exported)))
    (is (eq (second exported) (third exported)))
    (let ((imported (prolog::import-term machine (list 'g (second exported) '?new '?new) map)))
      (is (eq variable (second imported)))
      (is (prolog::logic-variable-p (third imported)))
      (is (eq (third imported) (fourth imported))))))

(test a-fresh-copy-renames-unbound-variables-consistently
  (let* ((machine (prolog::make-machine))
         (x (prolog::fresh-variable machine))
         (y (prolog::fresh-variable machine)))
    (prolog::machine-unify machine y 5)
    (let ((copy (prolog::copy-term-fresh machine (list x y x))))
      (is (not (eq x (first copy))))
      (is (eq (first copy) (third copy)))
      (is (eql 5 (second copy))))))

(test variants-differ-only-in-the-names-of-their-variables
  (let* ((machine (prolog::make-machine))
         (a (prolog::fresh-variable machine))
         (b (prolog::fresh-variable machine))
         (c (prolog::fresh-variable machine)))
    (is-true (prolog::term-variant-p (list 'f a a) (list 'f b b)))
    (is-false (prolog::term-variant-p (list 'f a a) (list 'f b c)))
    (is-false (prolog::term-variant-p (list 'f a 1) (list 'f b 2)))))
