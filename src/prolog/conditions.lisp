;;;; The conditions the embedded Prolog signals, each naming what was wrong.

(in-package #:cram-xform.prolog)

(define-condition prolog-error (error)
  ()
  (:documentation "The base of the errors the embedded Prolog signals."))

(define-condition prolog-syntax-error (prolog-error)
  ((form :initarg :form :reader prolog-error-form
         :documentation "The malformed term, goal or clause part.")
   (context :initarg :context :initform nil :reader prolog-error-context
            :documentation "The query or clause FORM is part of.")
   (reason :initarg :reason :reader prolog-error-reason
           :documentation "Why FORM does not parse, a string."))
  (:report (lambda (condition stream)
             (format stream "Malformed Prolog: ~a: ~s~@[~%in ~s~]"
                     (prolog-error-reason condition)
                     (prolog-error-form condition)
                     (prolog-error-context condition))))
  (:documentation "A query, goal or clause that does not parse."))

(define-condition undefined-predicate (prolog-error)
  ((name :initarg :name :reader undefined-predicate-name
         :documentation "The predicate's name, a string.")
   (arity :initarg :arity :reader undefined-predicate-arity
          :documentation "The number of arguments it was called with.")
   (goal :initarg :goal :initform nil :reader undefined-predicate-goal
         :documentation "The goal that called it, when known."))
  (:report (lambda (condition stream)
             (let ((goal (undefined-predicate-goal condition)))
               (format stream "The Prolog predicate ~a/~d is not defined~@[ (called as ~a)~]."
                       (undefined-predicate-name condition)
                       (undefined-predicate-arity condition)
                       (and goal (let ((*print-gensym* nil))
                                   (prin1-to-string goal)))))))
  (:documentation "A goal calls a predicate that has neither clauses of its
arity nor a definition in Lisp."))

(define-condition predicate-arity-error (prolog-error)
  ((name :initarg :name :reader predicate-arity-error-name
         :documentation "The predicate's name, a string.")
   (arity :initarg :arity :reader predicate-arity-error-arity
          :documentation "The number of arguments it was called with.")
   (expected :initarg :expected :reader predicate-arity-error-expected
             :documentation "What it takes, a string such as \"2\" or \"1 or more\"."))
  (:report (lambda (condition stream)
             (format stream "The Prolog predicate ~a takes ~a argument~:p, not ~d."
                     (predicate-arity-error-name condition)
                     (predicate-arity-error-expected condition)
                     (predicate-arity-error-arity condition))))
  (:documentation "A predicate defined in Lisp, or a built-in, is called with
a number of arguments it does not take."))

(define-condition fact-group-conflict (prolog-error)
  ((functor :initarg :functor :reader fact-group-conflict-functor
            :documentation "The functor being defined.")
   (group :initarg :group :reader fact-group-conflict-group
          :documentation "The fact group defining it.")
   (owners :initarg :owners :reader fact-group-conflict-owners
           :documentation "What already defines it: fact group names, or a
string saying it is a built-in or defined in Lisp."))
  (:report (lambda (condition stream)
             (let ((owners (fact-group-conflict-owners condition)))
               (format stream "The fact group ~s defines ~a, which "
                       (fact-group-conflict-group condition)
                       (fact-group-conflict-functor condition))
               (if (stringp owners)
                   (format stream "is ~a." owners)
                   (format stream "is already defined in the fact group~p ~{~s~^, ~} ~
                                   and not declared extendable."
                           (length owners) owners)))))
  (:documentation "A fact group defines a functor that something else already
defines, without the functor being declared extendable."))

(define-condition prolog-instantiation-error (prolog-error)
  ((goal :initarg :goal :reader prolog-instantiation-error-goal
         :documentation "The goal whose argument was unbound.")
   (what :initarg :what :reader prolog-instantiation-error-what
         :documentation "What had to be bound, a string."))
  (:report (lambda (condition stream)
             (format stream "Prolog: ~a is unbound in ~s."
                     (prolog-instantiation-error-what condition)
                     (prolog-instantiation-error-goal condition))))
  (:documentation "A goal needs an argument bound (a goal to call, a
function to apply) and it is not."))

(define-condition query-aborted (prolog-error)
  ((query :initarg :query :reader query-aborted-query
          :documentation "The query whose solutions were asked for."))
  (:report (lambda (condition stream)
             (format stream "The Prolog query ~s was aborted by an error while computing a solution; it has no further solutions."
                     (query-aborted-query condition))))
  (:documentation "More solutions are asked of a query after an error escaped
from computing one of them."))

(setf (documentation 'prolog-error-form 'function)
      "The malformed term, goal or clause part a prolog-syntax-error is about."
      (documentation 'prolog-error-context 'function)
      "The query or clause the malformed form of a prolog-syntax-error is part of."
      (documentation 'prolog-error-reason 'function)
      "Why the form of a prolog-syntax-error does not parse, a string."
      (documentation 'undefined-predicate-name 'function)
      "The name (a string) of the predicate an undefined-predicate error is about."
      (documentation 'undefined-predicate-arity 'function)
      "The number of arguments the undefined predicate was called with."
      (documentation 'predicate-arity-error-name 'function)
      "The name (a string) of the predicate a predicate-arity-error is about."
      (documentation 'predicate-arity-error-arity 'function)
      "The number of arguments the predicate was called with."
      (documentation 'fact-group-conflict-functor 'function)
      "The functor a fact-group-conflict is about."
      (documentation 'fact-group-conflict-group 'function)
      "What tried to define the functor: a fact group's name, or a description."
      (documentation 'fact-group-conflict-owners 'function)
      "What already defines the functor: fact group names, or a description.")
