;;;; Tests of src/utilities/bindings.lisp: pattern variables and binding alists.

(in-package #:cram-xform.utilities.tests)

(def-suite bindings :in utilities
  :description "Pattern variables, var-value, substitute-vars and with-vars-bound.")

(in-suite bindings)

(test variables-are-symbols-starting-with-a-question-mark
  (is-true (cut:is-var '?x))
  (is-true (cut:is-var :?x))
  (is-true (cut:is-var '?_))
  (is-false (cut:is-var 'x))
  (is-false (cut:is-var "?x"))
  (is-false (cut:is-var nil))
  (is-true (cut:is-unnamed-var (intern "?_" :keyword)))
  (is-false (cut:is-unnamed-var '?x)))

(test var-value-follows-chains-of-bindings
  (let ((bindings '((?x . ?y) (?y . (a ?z)) (?z . 3))))
    (is (equal '(a 3) (cut:var-value '?x bindings)))
    (is (eq '?w (cut:var-value '?w bindings)))
    (is (eq 'atom (cut:var-value 'atom bindings))))
  (is (eq '?x (cut:var-value '?x '((?x . ?y) (?y . ?x))))
      "a cycle of bindings leaves a variable"))

(test substitute-vars-replaces-nested-variables-and-shares-the-rest
  (let ((pattern '(f (g ?x) ?y (h k)))
        (bindings '((?x . 1) (?y . (?x ?x)))))
    (is (equal '(f (g 1) (1 1) (h k)) (cut:substitute-vars pattern bindings)))
    (is (eq (fourth pattern) (fourth (cut:substitute-vars pattern bindings))))
    (is (eq pattern (cut:substitute-vars pattern '((?unused . 1)))))))

(test substitute-vars-walks-long-lists-without-deep-recursion
  (let ((long (append (loop for index below 200000 collect index) '(?x))))
    (is (eq 'end (car (last (cut:substitute-vars long '((?x . end)))))))
    (is (equal '(?x) (cut:vars-in long)))))

(test substitute-vars-leaves-lazy-tails-unforced
  (let* ((forced nil)
         (lazy (cut:lazy-cons '?x (progn (setf forced t) nil))))
    (is (equal 1 (first (cut:substitute-vars lazy '((?x . 1))))))
    (is (not forced))))

(test add-bdg-extends-or-detects-a-conflict
  (is (equal '((?x . 1)) (cut:add-bdg '?x 1 '())))
  (multiple-value-bind (bindings ok) (cut:add-bdg '?x 1 '((?x . 1)))
    (is (equal '((?x . 1)) bindings))
    (is-true ok))
  (multiple-value-bind (bindings ok) (cut:add-bdg '?x 2 '((?x . 1)))
    (is (null bindings))
    (is-false ok))
  (is (null (cut:add-bdg '?_ 2 '()))))

(test vars-in-bound-and-ground
  (is (equal '(?a ?b) (cut:vars-in '(f ?a (g ?b ?a) . ?b))))
  (is-true (cut:is-bound '?x '((?x . (f ?y)))))
  (is-false (cut:is-bound '?x '((?x . ?y))))
  (is-false (cut:is-ground '(f ?x) '((?x . (g ?y)))))
  (is-true (cut:is-ground '(f ?x) '((?x . (g ?y)) (?y . 2)))))

(test with-vars-bound-binds-lisp-variables-to-the-values
  ;; FiveAM's IS reads bare ?-symbols as its own pattern variables, hence LIST.
  (is (equal '((1 2) ?unbound)
             (cut:with-vars-bound (?x ?unbound) '((?x . (1 ?y)) (?y . 2))
               (list ?x ?unbound))))
  (signals error (cut:with-vars-strictly-bound (?missing) '()
                   ?missing)))
