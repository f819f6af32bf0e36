;;;; Tests of src/prolog/conditions.lisp: each condition says what was wrong.

(in-package #:cram-xform.prolog.tests)

(def-suite conditions :in prolog
  :description "The reports of the Prolog conditions.")

(in-suite conditions)

(test the-reports-name-what-was-wrong
  (let ((syntax (make-condition 'prolog:prolog-syntax-error :form 42 :context '(and 42)
                                                            :reason "a goal must be a list"))
        (undefined (make-condition 'prolog:undefined-predicate :name "ON-TABLE" :arity 2))
        (arity (make-condition 'prolog:predicate-arity-error :name "LENGTH" :arity 3
                                                             :expected "2"))
        (conflict (make-condition 'prolog:fact-group-conflict :functor "HOLDS" :group 'mine
                                                              :owners '(theirs))))
    (is (search "42" (princ-to-string syntax)))
    (is (search "a goal must be a list" (princ-to-string syntax)))
    (is (search "ON-TABLE/2" (princ-to-string undefined)))
    (is (search "LENGTH takes 2 argument" (princ-to-string arity)))
    (is (search "THEIRS" (princ-to-string conflict)))
    (is (search "HOLDS" (princ-to-string conflict)))))
