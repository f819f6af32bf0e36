;;;; The standard predicates defined on top of the prover: lists, comparisons, bagof and setof.

(in-package #:cram-xform.prolog)

(def-fact-group lists ()
  ;; member/2 walks lazy lists too: unification forces their tails as it goes.
  (<- (member ?element (?element . ?_)))
  (<- (member ?element (?_ . ?rest))
    (member ?element ?rest))

  (<- (append () ?list ?list))
  (<- (append (?head . ?tail) ?list (?head . ?result))
    (append ?tail ?list ?result)))

(defun proper-list-length (term)
  "The length of the list TERM (lazy lists are forced), or NIL when TERM
is not a proper list."
  (loop for cell = (deref term) then (deref (term-cdr cell))
        for length from 0
        while (consp cell)
        finally (return (and (null cell) length))))

(def-prolog-primitive length (list length)
  "LENGTH is the number of elements of the proper list LIST; with LIST
unbound and LENGTH a natural number, LIST is a list of new variables."
  (let ((known (proper-list-length list)))
    (cond (known (unify-terms length known))
          ((and (unbound-variable-p list) (typep length '(integer 0)))
           (unify-terms list (loop repeat length collect (fresh-variable *machine*))))
          (t nil))))

(def-fact-group comparisons ()
  (<- (equal ?lhs ?rhs)
    (== ?lhs ?rhs))
  (<- (< ?lhs ?rhs) (lisp-pred < ?lhs ?rhs))
  (<- (> ?lhs ?rhs) (lisp-pred > ?lhs ?rhs))
  (<- (<= ?lhs ?rhs) (lisp-pred <= ?lhs ?rhs))
  (<- (>= ?lhs ?rhs) (lisp-pred >= ?lhs ?rhs)))

;;; bagof/setof as in ISO Prolog: the variables of the goal that are neither
;;; in the template nor quantified with ^ (the witness) are bound, one
;;; solution per distinct witness, to the values the solutions of each
;;; collection share; the bag holds the templates of those solutions.

(def-prolog-primitive %bag-goal (template goal witness inner-goal)
  "WITNESS is the list of the free variables of GOAL for TEMPLATE and
INNER-GOAL is GOAL without its ^ quantifiers."
  (let ((quantified '())
        (goal goal))
    (loop while (and (consp goal) (symbolp (car goal)) (string= (symbol-name (car goal)) "^")
                     (consp (cdr goal)) (consp (cddr goal)))
          do (setf quantified (append (term-variables (second goal)) quantified)
                   goal (deref (third goal))))
    (let ((excluded (append (term-variables template) quantified)))
      (and (unify-terms witness (remove-if (lambda (variable) (member variable excluded))
                                           (term-variables goal)))
           (unify-terms inner-goal goal)))))

(defun group-bag-pairs (pairs)
  "PAIRS, a list of (witness . template), grouped by witness: a list of
(witness . templates), the witnesses in the standard order, the templates
in the order they came."
  (let ((sorted (stable-sort (copy-list pairs)
                             (lambda (a b) (minusp (compare-terms (car a) (car b))))))
        (groups '()))
    (dolist (pair sorted)
      (let ((group (find (car pair) groups :key #'car :test #'term-variant-p)))
        (if group
            (push (cdr pair) (cdr group))
            (push (list (car pair) (cdr pair)) groups))))
    (nreverse (mapcar (lambda (group) (cons (car group) (reverse (cdr group)))) groups))))

(def-prolog-primitive %bag-solutions (pairs witness bag sort)
  "Nondeterministically, WITNESS and BAG are a witness and its templates
among PAIRS, the (witness . template) solutions of a bagof; the templates
sorted and without duplicates when SORT is true."
  (when (consp pairs)
    (list-solutions (if (null witness)
                        (list (cons '() (mapcar #'cdr pairs)))
                        (group-bag-pairs pairs))
                    (lambda (group)
                      (and (unify-terms witness (car group))
                           (unify-terms bag (if sort (sort-terms (cdr group)) (cdr group))))))))

(def-fact-group bags ()
  (<- (bagof ?template ?goal ?bag)
    (%bag-goal ?template ?goal ?witness ?inner-goal)
    (findall (?witness . ?template) ?inner-goal ?pairs)
    (%bag-solutions ?pairs ?witness ?bag nil))

  (<- (setof ?template ?goal ?set)
    (%bag-goal ?template ?goal ?witness ?inner-goal)
    (findall (?witness . ?template) ?inner-goal ?pairs)
    (%bag-solutions ?pairs ?witness ?set t)))
