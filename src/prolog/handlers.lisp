;;;; Predicates written in Lisp: CRAM's handlers (binding sets in, lazy lists of binding sets out) and primitives.

(in-package #:cram-xform.prolog)

;;; Two ways to write a predicate in Lisp.
;;;
;;; A handler (def-prolog-handler), as in CRAM, sees its arguments as
;;; patterns, with ?symbols for unbound variables, and an empty binding set;
;;; it returns a (lazy) list of binding sets, one per solution, each binding
;;; some of those ?symbols.  The prover asks the lazy list for its solutions
;;; one at a time, on backtracking.
;;;
;;; A primitive (def-prolog-primitive) works on the prover's own terms: its
;;; arguments are the terms themselves (logic variables followed), it binds
;;; with UNIFY-TERMS, and it returns NIL (no solution), true (one solution,
;;; the bindings it made), or a generator for several: a function of no
;;; arguments that makes the next solution's bindings and returns T, or
;;; :LAST when that solution is the last, or NIL when there are no more
;;; (LIST-SOLUTIONS makes one over a list).  Nothing is copied, so this is
;;; the way for predicates that must be fast.

(defun lambda-list-arity (lambda-list)
  "The least and the most (NIL: no limit) arguments LAMBDA-LIST takes."
  (multiple-value-bind (required optional rest keywords allow-other-keys auxiliary keys-p)
      (alexandria:parse-ordinary-lambda-list lambda-list)
    (declare (ignore keywords allow-other-keys auxiliary))
    (values (length required)
            (if (or rest keys-p) nil (+ (length required) (length optional))))))

(defun lambda-list-variables (lambda-list)
  "The variables LAMBDA-LIST binds."
  (multiple-value-bind (required optional rest keywords allow-other-keys auxiliary)
      (alexandria:parse-ordinary-lambda-list lambda-list)
    (declare (ignore allow-other-keys))
    (remove nil (append required
                        (loop for (variable nil supplied) in optional collect variable collect supplied)
                        (list rest)
                        (loop for ((nil variable) nil supplied) in keywords
                              collect variable collect supplied)
                        (mapcar #'first auxiliary)))))

(defun define-lisp-predicate (functor function minimum maximum definer documentation)
  "Make FUNCTION, of a call's argument vector, the definition of the
predicate named like FUNCTOR, taking MINIMUM to MAXIMUM arguments; DEFINER
says how it was defined."
  (when (control-construct-p functor)
    (error 'fact-group-conflict :functor functor :group (format nil "The ~(~a~) ~s" definer functor)
                                :owners "a built-in control construct"))
  (let ((predicate (ensure-predicate functor)))
    (when (eq (predicate-kind predicate) :clauses)
      (error 'fact-group-conflict :functor functor
                                  :group (format nil "The ~(~a~) ~s" definer functor)
                                  :owners (mapcar #'car (predicate-groups predicate))))
    (let ((name (predicate-name predicate)))
      (setf (predicate-function predicate)
            (lambda (arguments)
              (declare (simple-vector arguments))
              (let ((arity (length arguments)))
                (unless (and (<= minimum arity) (or (null maximum) (<= arity maximum)))
                  (error 'predicate-arity-error :name name :arity arity
                                                :expected (arity-description minimum maximum))))
              (funcall (the function function) arguments))
            (predicate-arity-range predicate) (cons minimum maximum)
            (predicate-definer predicate) (list definer documentation)
            (predicate-kind predicate) :lisp))
    functor))

(defun running-query ()
  "Inside a primitive: an object standing for the running query, the same
for all its goals and different for any other query, for caches that must
not outlive a query."
  *machine*)

(defun unify-terms (lhs rhs)
  "Inside a primitive: unify the terms LHS and RHS in the running query; true
when they unify.  The bindings are undone when the prover backtracks."
  (machine-unify *machine* lhs rhs))

(defun unify-value (term value)
  "Inside a primitive: unify the term TERM with VALUE, Lisp data that holds no
logic variable (a task path, a designator, a number), as `unify-terms' does;
when TERM is an unbound variable, the binding is marked so that reading a
solution returns VALUE as it is instead of walking it."
  (let ((term (deref term)))
    (if (logic-variable-p term)
        (bind *machine* term value t)
        (machine-unify *machine* term value))))

(defun list-solutions (list function)
  "Inside a primitive: a generator with one solution per element of LIST
(a lazy list is forced only as far as it is used) for which FUNCTION,
called on the element, returns true after making that solution's bindings
with UNIFY-TERMS."
  (let ((machine *machine*)
        (cell list)
        (advance nil))
    (lambda ()
      (loop
        (when advance
          (setf cell (lazy-cdr cell)))
        (setf advance t)
        (unless cell
          (return nil))
        (let ((mark (machine-trail-top machine)))
          (if (funcall function (car cell))
              (return (if (null (cdr cell)) :last t))
              (undo-trail machine mark)))))))

(defun vector-solutions (vector function &key (start 0) (end (length vector)))
  "Inside a primitive: a generator with one solution per element of VECTOR
between START and END for which FUNCTION, called on the element, returns
true after making that solution's bindings with UNIFY-TERMS."
  (let ((machine *machine*)
        (index start))
    (declare (fixnum index end))
    (lambda ()
      (loop
        (when (>= index end)
          (return nil))
        (let ((element (aref vector index))
              (mark (machine-trail-top machine)))
          (incf index)
          (if (funcall function element)
              (return (if (>= index end) :last t))
              (undo-trail machine mark)))))))

(defun candidate-solutions (next-candidate function)
  "Inside a primitive: a generator with one solution per candidate for which
FUNCTION, called on the candidate, returns true after making that
solution's bindings with UNIFY-TERMS.  NEXT-CANDIDATE, a function of no
arguments, returns the next candidate and true, or NIL and NIL when there
are no more; it is called only as solutions are asked for."
  (let ((machine *machine*))
    (lambda ()
      (loop
        (multiple-value-bind (candidate present) (funcall next-candidate)
          (unless present
            (return nil))
          (let ((mark (machine-trail-top machine)))
            (if (funcall function candidate)
                (return t)
                (undo-trail machine mark))))))))

(defun split-documentation (body)
  "BODY's documentation string (or NIL) and the rest of BODY."
  (if (and (stringp (first body)) (rest body))
      (values (first body) (rest body))
      (values nil body)))

(defmacro def-prolog-primitive (name lambda-list &body body)
  "Define the predicate NAME in Lisp, working on the prover's terms.  BODY
runs with the variables of LAMBDA-LIST (an ordinary lambda list) bound to
the call's arguments, logic variables followed, and returns NIL for no
solution, true for one (the bindings made with UNIFY-TERMS), or a generator
of several (see LIST-SOLUTIONS)."
  (multiple-value-bind (documentation body) (split-documentation body)
    (multiple-value-bind (minimum maximum) (lambda-list-arity lambda-list)
      (let ((arguments (gensym "ARGUMENTS")))
        `(define-lisp-predicate
          ',name
          (lambda (,arguments)
            (declare (simple-vector ,arguments))
            ,(if (and maximum (= minimum maximum))
                 `(let ,(loop for variable in lambda-list
                              for index from 0
                              collect `(,variable (deref (svref ,arguments ,index))))
                    (declare (ignorable ,@lambda-list))
                    ,@body)
                 `(apply (lambda ,lambda-list ,@body) (map 'list #'deref ,arguments))))
          ,minimum ,maximum :primitive ,documentation)))))

(defun import-solution (machine bindings exported map)
  "Make in MACHINE the bindings of the binding set BINDINGS for EXPORTED,
the (variable . ?symbol) pairs handed to a handler; true unless they clash."
  (loop for (variable . symbol) in exported
        for value = (var-value symbol bindings)
        always (or (eq value symbol)
                   (machine-unify machine variable (import-term machine value map)))))

(defun define-prolog-handler (functor handler minimum maximum documentation)
  "Make HANDLER, a function of a binding set and the call's arguments as
patterns returning a lazy list of binding sets, the definition of the
predicate named like FUNCTOR."
  (define-lisp-predicate
   functor
   (lambda (arguments)
     (let* ((machine *machine*)
            (map (make-variable-map))
            (patterns (map 'list (lambda (argument) (export-term argument map)) arguments))
            (exported (variable-map-pairs map))
            (solutions (apply handler '() patterns)))
       (when solutions
         (list-solutions solutions
                         (lambda (solution) (import-solution machine solution exported map))))))
   minimum maximum :handler documentation))

(defmacro def-prolog-handler (name (bindings &rest lambda-list) &body body)
  "Define the predicate NAME in Lisp, as in CRAM.  BODY runs with BINDINGS
bound to a binding set and the variables of LAMBDA-LIST to the call's
arguments as patterns (unbound variables appear as ?symbols, which
VAR-VALUE under BINDINGS leaves as they are), and returns a list or lazy
list of binding sets, BINDINGS extended by each solution's bindings of
those ?symbols; NIL when there is no solution."
  (multiple-value-bind (documentation body) (split-documentation body)
    (multiple-value-bind (minimum maximum) (lambda-list-arity lambda-list)
      `(define-prolog-handler ',name
                              (lambda (,bindings ,@lambda-list)
                                (declare (ignorable ,bindings ,@(lambda-list-variables lambda-list)))
                                ,@body)
                              ,minimum ,maximum ,documentation))))
