;;;; Terms of a running query: resolving, copying, moving them to and from ?variable patterns, ordering.

(in-package #:cram-xform.prolog)

;;; Inside the machine a term is Lisp data in which logic variables may
;;; occur.  Outside it (query results, handler arguments, Lisp functions
;;; called by lisp-fun) a term is a pattern in which ?symbols stand for the
;;; variables.  Walking a term never forces a lazy tail: a lazy list comes
;;; from Lisp and holds no logic variable in its unforced part.

(defun map-term (function term)
  "TERM with every logic variable (bound ones followed) replaced by what
FUNCTION returns for it, FUNCTION being called on the unbound variables.
Parts that do not change are shared, and walking them allocates nothing."
  (declare (optimize speed) (function function))
  (labels ((walk (term)
             ;; A variable bound to Lisp data is not walked further: that
             ;; data holds no logic variable (see `unify-value').
             (loop while (and (logic-variable-p term) (not (eq (lvar-value term) +unbound+)))
                   do (when (lvar-value-ground-p term)
                        (return-from walk (lvar-value term)))
                      (setf term (lvar-value term)))
             (let ((term term))
               (cond ((logic-variable-p term) (funcall function term))
                     ((consp term) (walk-list term))
                     (t term))))
           (walk-list (list)
             ;; The spine is walked in a loop, the elements recursively, so
             ;; that a long list nests no calls.  Nothing is copied until a
             ;; change (a changed element, or a link through a bound
             ;; variable); then the cells before it are copied and the rest
             ;; is built as it is walked.
             (let ((cell list)
                   (copy nil)
                   (copy-end nil))
               (flet ((extend (element)
                        (let ((new-cell (list element)))
                          (if copy-end
                              (setf (cdr copy-end) new-cell)
                              (setf copy new-cell))
                          (setf copy-end new-cell)))
                      (start-copy (before)
                        (unless copy
                          (loop for each = list then (cdr each)
                                until (eq each before)
                                do (let ((new-cell (list (car each))))
                                     (if copy-end
                                         (setf (cdr copy-end) new-cell)
                                         (setf copy new-cell))
                                     (setf copy-end new-cell))))))
                 (loop
                   (let* ((element (car cell))
                          (new-element (walk element)))
                     (cond (copy (extend new-element))
                           ((not (eq new-element element))
                            (start-copy cell)
                            (extend new-element))))
                   (let* ((link (cdr cell))
                          (rest (if (lazy-tail-p link) link (deref link))))
                     (when (and (not copy) (not (eq rest link)))
                       (start-copy (cdr cell))
                       (unless copy
                         (extend (car cell))))
                     (if (consp rest)
                         (setf cell rest)
                         (let ((new-rest (if (logic-variable-p rest) (funcall function rest) rest)))
                           (when (and (not copy) (not (eq new-rest rest)))
                             (start-copy (cdr cell)))
                           (return (if copy
                                       (progn (setf (cdr copy-end) new-rest) copy)
                                       list))))))))))
    (walk term)))

(defun resolved-term (term)
  "TERM with its bound logic variables replaced by their values; unbound
ones stay.  Inside a predicate written in Lisp, this is what an argument
stands for."
  (map-term #'identity term))

(defun ground-term-p (term)
  "True when TERM holds no unbound logic variable."
  (labels ((walk (term)
             ;; Along a list in a loop, into its elements recursively.
             (loop
               (setf term (deref term))
               (cond ((logic-variable-p term) (return nil))
                     ((consp term)
                      (unless (walk (car term))
                        (return nil))
                      (let ((rest (cdr term)))
                        (when (lazy-tail-p rest)
                          (return t))
                        (setf term rest)))
                     (t (return t))))))
    (walk term)))

(defun term-variables (term)
  "The unbound logic variables in TERM, each once, in the order they occur."
  (let ((variables '()))
    (labels ((walk (term)
               (loop
                 (setf term (deref term))
                 (cond ((logic-variable-p term)
                        (pushnew term variables)
                        (return))
                       ((consp term)
                        (walk (car term))
                        (let ((rest (cdr term)))
                          (when (lazy-tail-p rest)
                            (return))
                          (setf term rest)))
                       (t (return))))))
      (walk term))
    (nreverse variables)))

(defun copy-term-fresh (machine term)
  "A copy of TERM, resolved, whose unbound variables are new ones of MACHINE
(the same new variable for each occurrence of an old one)."
  (let ((renaming '()))
    (map-term (lambda (variable)
                (or (cdr (assoc variable renaming))
                    (let ((fresh (fresh-variable machine)))
                      (push (cons variable fresh) renaming)
                      fresh)))
              term)))

;;; A variable map relates the logic variables of a term handed out of the
;;; machine to the ?symbols standing for them, so that what comes back in
;;; (a handler's binding sets, a Lisp function's result) means the same
;;; variables.

(defstruct (variable-map (:constructor make-variable-map ()) (:copier nil))
  "Pairs (logic-variable . ?symbol) of the variables handed out of the machine."
  (pairs '()))

(defun variable-symbol (variable map)
  "The ?symbol standing for the logic VARIABLE under MAP, chosen on first use:
the symbol the variable was written as, as in CRAM, unless another variable
of MAP stands for it already; else a new one."
  (or (cdr (assoc variable (variable-map-pairs map)))
      (let* ((name (lvar-name variable))
             (symbol (if (and name (not (rassoc name (variable-map-pairs map))))
                         name
                         (gensym "?G"))))
        (push (cons variable symbol) (variable-map-pairs map))
        symbol)))

(defun export-term (term map)
  "TERM resolved, each unbound logic variable replaced by its ?symbol under MAP."
  (map-term (lambda (variable) (variable-symbol variable map)) term))

(defun term-pattern (term)
  "Inside a primitive: the term TERM as Lisp data, as lisp-fun hands its
arguments to Lisp: resolved, each unbound variable replaced by the ?symbol it
was written as (as in CRAM, so that data holding ?symbols, such as a task's
path with its (perform ?designator), comes back as it went in)."
  (let ((map nil))
    (map-term (lambda (variable)
                (variable-symbol variable (or map (setf map (make-variable-map)))))
              term)))

(defun import-term (machine pattern map)
  "PATTERN with its ?symbols replaced by logic variables of MACHINE: a
symbol of MAP by its variable, any other by a new variable (the same one for
all its occurrences, which MAP then remembers), ?_ by a new one each time.
Parts without ?symbols are shared."
  (labels ((walk (pattern)
             (cond ((is-unnamed-var pattern) (fresh-variable machine))
                   ((is-var pattern)
                    (or (car (rassoc pattern (variable-map-pairs map)))
                        (let ((fresh (fresh-variable machine pattern)))
                          (push (cons fresh pattern) (variable-map-pairs map))
                          fresh)))
                   ((consp pattern) (map-pattern-spine #'walk pattern))
                   (t pattern))))
    (walk pattern)))

;;; The standard order of terms, for setof and sorting: unbound variables
;;; (oldest first), then numbers (by value), characters, symbols (by name,
;;; then package name), strings, conses (by car, then cdr), and last any
;;; other object, all of which rank the same (sorting keeps them in the
;;; order they came).

(defun term-class (term)
  "The rank of TERM's kind in the standard order."
  (typecase term
    (logic-variable 0)
    (real 1)
    (character 2)
    (symbol 3)
    (string 4)
    (cons 5)
    (t 6)))

(defun compare-terms (lhs rhs)
  "-1, 0 or 1 as LHS comes before, ranks the same as, or comes after RHS in
the standard order of terms."
  (let ((lhs (deref lhs)) (rhs (deref rhs)))
    (if (eq lhs rhs)
        0
        (let ((lhs-class (term-class lhs)) (rhs-class (term-class rhs)))
          (cond ((< lhs-class rhs-class) -1)
                ((> lhs-class rhs-class) 1)
                (t
                 (flet ((by (less-p)
                          (cond ((funcall less-p lhs rhs) -1)
                                ((funcall less-p rhs lhs) 1)
                                (t 0))))
                   (case lhs-class
                     (0 (by (lambda (a b) (< (lvar-serial a) (lvar-serial b)))))
                     (1 (by #'<))
                     (2 (by #'char<))
                     (3 (let ((by-name (by (lambda (a b) (string< (symbol-name a) (symbol-name b))))))
                          (if (/= by-name 0)
                              by-name
                              (by (lambda (a b)
                                    (string< (let ((package (symbol-package a)))
                                               (if package (package-name package) ""))
                                             (let ((package (symbol-package b)))
                                               (if package (package-name package) ""))))))))
                     (4 (by #'string<))
                     (5 (loop
                          (let ((by-car (compare-terms (car lhs) (car rhs))))
                            (unless (= by-car 0)
                              (return by-car)))
                          (setf lhs (deref (term-cdr lhs)) rhs (deref (term-cdr rhs)))
                          (unless (and (consp lhs) (consp rhs))
                            (return (compare-terms lhs rhs)))))
                     (t 0)))))))))

(defun term-equal-p (lhs rhs)
  "True when the terms LHS and RHS are identical: the same unbound variables
where they have variables, EQUAL atoms elsewhere."
  (loop
    (setf lhs (deref lhs) rhs (deref rhs))
    (cond ((eq lhs rhs) (return t))
          ((and (consp lhs) (consp rhs))
           (unless (term-equal-p (car lhs) (car rhs))
             (return nil))
           (setf lhs (term-cdr lhs) rhs (term-cdr rhs)))
          ((or (consp lhs) (consp rhs) (logic-variable-p lhs) (logic-variable-p rhs)) (return nil))
          (t (return (equal lhs rhs))))))

(defun term-variant-p (lhs rhs)
  "True when LHS and RHS are the same term up to a one-to-one renaming of
their unbound variables."
  (let ((renaming '()))
    (labels ((walk (lhs rhs)
               (loop
                 (setf lhs (deref lhs) rhs (deref rhs))
                 (cond ((and (logic-variable-p lhs) (logic-variable-p rhs))
                        (let ((left (assoc lhs renaming)) (right (rassoc rhs renaming)))
                          (cond ((or left right) (return (eq left right)))
                                (t (push (cons lhs rhs) renaming) (return t)))))
                       ((and (consp lhs) (consp rhs))
                        (unless (walk (car lhs) (car rhs))
                          (return nil))
                        (setf lhs (term-cdr lhs) rhs (term-cdr rhs)))
                       ((or (consp lhs) (consp rhs) (logic-variable-p lhs) (logic-variable-p rhs))
                        (return nil))
                       (t (return (equal lhs rhs)))))))
      (walk lhs rhs))))

(defun sort-terms (terms)
  "TERMS in the standard order, duplicates (identical terms) removed, the
first of equal-ranking terms kept first."
  (let ((sorted (stable-sort (copy-list terms) (lambda (a b) (minusp (compare-terms a b)))))
        (result '()))
    ;; Terms that rank the same are adjacent; among them, drop the ones
    ;; identical to one already kept.
    (loop with run = '()
          for (term . more) on sorted
          do (unless (member term run :test #'term-equal-p)
               (push term run)
               (push term result))
             (when (or (null more) (/= 0 (compare-terms term (first more))))
               (setf run '())))
    (nreverse result)))
