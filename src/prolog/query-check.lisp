;;;; Checking a query without proving it: it parses, and everything it calls, directly or through clauses, is defined for the arguments it is given.

(in-package #:cram-xform.prolog)

;;; The compiler knows which arguments of the control constructs are goals,
;;; so the check compiles: the query, then the bodies of the clauses of each
;;; predicate it calls (those taking the number of arguments of the call),
;;; and so on, each predicate and number of arguments once, while
;;; `*call-recorder*' collects the calls compiled.  A goal called through a
;;; variable, (call ?goal), is only known when it runs.

(defun check-predicate-call (predicate arity goal)
  "Signal an error unless PREDICATE is defined for ARITY arguments, as GOAL
calls it.  Returns the clauses such a call may enter."
  (case (predicate-kind predicate)
    (:clauses
     (let ((index (predicate-index predicate arity)))
       (unless index
         (error 'undefined-predicate :name (predicate-name predicate) :arity arity :goal goal))
       (clause-index-all index)))
    (:lisp
     (destructuring-bind (minimum . maximum) (predicate-arity-range predicate)
       (unless (and (<= minimum arity) (or (null maximum) (<= arity maximum)))
         (error 'predicate-arity-error :name (predicate-name predicate) :arity arity
                                       :expected (arity-description minimum maximum))))
     '())
    (t (error 'undefined-predicate :name (predicate-name predicate) :arity arity :goal goal))))

(defun check-query (query)
  "Check, without proving anything, that the goal QUERY can run: it parses,
and every predicate it calls, and every predicate the clauses it may enter
call in turn, is defined for the number of arguments it is called with.
Signals `prolog-syntax-error', `undefined-predicate' (no clauses taking that
many arguments and no definition in Lisp: in Prolog, foo/2 and foo/3 are two
predicates) or `predicate-arity-error' (a predicate defined in Lisp, or a
built-in, that takes another number).  Goals called through a variable are
left to run time.  Returns QUERY."
  (let ((pending '())
        (checked (make-hash-table :test 'equal)))
    (let ((*call-recorder* (lambda (predicate arity goal)
                             (push (list predicate arity goal) pending))))
      (compile-goal-term query :query)
      (loop while pending
            do (destructuring-bind (predicate arity goal) (pop pending)
                 (let ((key (cons (predicate-name predicate) arity)))
                   (unless (gethash key checked)
                     (setf (gethash key checked) t)
                     (dolist (clause (check-predicate-call predicate arity goal))
                       (compile-goal-term (cons 'and (clause-body clause)) :call)))))))
    query))
