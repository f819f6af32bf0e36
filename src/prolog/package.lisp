;;;; The prolog layer's package: the embedded Prolog.

(defpackage #:cram-xform.prolog
  (:use #:cl #:cram-xform.utilities)
  (:nicknames #:prolog #:cram-prolog)
  (:export
   ;; queries
   #:prolog #:map-solutions #:do-solutions #:check-query
   ;; rules and facts
   #:def-fact-group #:<- #:remove-fact-group
   ;; predicates written in Lisp
   #:def-prolog-handler #:def-prolog-primitive
   #:unify-terms #:unify-value #:unbound-variable-p #:resolved-term #:term-pattern #:ground-term-p
   #:list-solutions #:vector-solutions #:candidate-solutions #:running-query
   ;; unification of patterns under binding sets, for handlers
   #:unify #:unify-p
   ;; conditions
   #:prolog-error #:prolog-syntax-error #:prolog-error-form #:prolog-error-context
   #:prolog-error-reason
   #:undefined-predicate #:undefined-predicate-name #:undefined-predicate-arity
   #:predicate-arity-error #:predicate-arity-error-name #:predicate-arity-error-arity
   #:fact-group-conflict #:fact-group-conflict-functor #:fact-group-conflict-group
   #:fact-group-conflict-owners
   #:prolog-instantiation-error #:query-aborted))
