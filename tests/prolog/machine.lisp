;;;; Tests of src/prolog/machine.lisp: backtracking undoes bindings, and the search keeps no history.

(in-package #:cram-xform.prolog.tests)

(def-suite machine :in prolog
  :description "The machine: bindings, backtracking, what it keeps between solutions.")

(in-suite machine)

(prolog:def-fact-group machine-test-predicates ()
  (prolog:<- (test-copy () ()))
  (prolog:<- (test-copy (?head . ?tail) (?head . ?copy))
    (test-copy ?tail ?copy))
  (prolog:<- (test-nested ?x (?x ?y) ?y)))

(defun machine-after-first-solution (query)
  "The machine of QUERY once it has found its first solution."
  (let ((running (prolog::start-query query '())))
    (prolog::next-solution running)
    (prolog::query-machine running)))

(test backtracking-undoes-the-bindings-of-the-failed-branch
  (is (equal '(2) (values-of '?x '(or (and (== ?x 1) (fail)) (== ?x 2)))))
  (is (equal '((1 . 1) (2 . 2))
             (mapcar (lambda (solution) (cons (cut:var-value '?x solution)
                                              (cut:var-value '?y solution)))
                     (solutions '(and (member ?x (1 2)) (== ?y ?x)))))))

(test variables-bound-to-each-other-share-their-later-value
  (is (equal '((b c)) (values-of '?pair '(and (test-nested ?a ?pair ?b) (== ?a b) (== ?b c))))))

(test a-deterministic-recursion-leaves-neither-trail-nor-choicepoints
  (let ((machine (machine-after-first-solution
                  `(test-copy ,(loop for i below 20000 collect i) ?copy))))
    (is (null (prolog::machine-choicepoints machine)))
    (is (zerop (prolog::machine-trail-top machine)))))

(test enumerating-solutions-keeps-only-the-current-alternatives
  (let* ((running (prolog::start-query `(member ?x ,(loop for i below 5000 collect i)) '()))
         (machine (prolog::query-machine running))
         (deepest 0)
         (highest-trail 0))
    (loop while (nth-value 1 (prolog::next-solution running))
          while (eq (prolog::query-status running) :ready)
          do (setf deepest (max deepest (loop for choicepoint = (prolog::machine-choicepoints machine)
                                                then (prolog::choicepoint-previous choicepoint)
                                              while choicepoint count t))
                   highest-trail (max highest-trail (prolog::machine-trail-top machine))))
    (is (<= deepest 1))
    (is (<= highest-trail 1))))
