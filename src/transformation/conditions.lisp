;;;; The conditions of the transformation framework, each naming the rule or plan that was wrong.

(in-package #:cram-xform.transformation)

(define-condition transformation-rule-error (error)
  ((rule :initarg :rule :reader transformation-rule-error-rule
         :documentation "The name of the rule concerned."))
  (:documentation "The base of the errors about a transformation rule."))

(define-condition invalid-applicability-query (transformation-rule-error)
  ((query :initarg :query :reader invalid-applicability-query-query
          :documentation "The query given.")
   (cause :initarg :cause :reader invalid-applicability-query-cause
          :documentation "The Prolog error checking the query signalled, or NIL."))
  (:report (lambda (condition stream)
             (format stream "The applicability query of the transformation rule ~s does not ~
                             compile: ~:[it must be a goal, a list (functor argument ...)~;~:*~a~]~%query: ~s"
                     (transformation-rule-error-rule condition)
                     (invalid-applicability-query-cause condition)
                     (invalid-applicability-query-query condition))))
  (:documentation "A rule was registered with a query that is no goal, does
not parse, or calls (directly or through the clauses it reaches) a predicate
that is not defined for the number of arguments it is given."))

(define-condition missing-transformation-function (transformation-rule-error)
  ((reason :initarg :reason :reader missing-transformation-function-reason
           :documentation "What is wrong with the function, a string."))
  (:report (lambda (condition stream)
             (format stream "The transformation rule ~s cannot be registered: ~a."
                     (transformation-rule-error-rule condition)
                     (missing-transformation-function-reason condition))))
  (:documentation "A rule was registered whose name is not a function that
takes the input schema and the top-level plan's name."))

(define-condition unknown-transformation-rule (transformation-rule-error)
  ((operation :initarg :operation :reader unknown-transformation-rule-operation
              :documentation "What was to be done with the rule, a verb phrase."))
  (:report (lambda (condition stream)
             (format stream "Cannot ~a the transformation rule ~s: it is not registered ~
                             (the registered rules are ~{~s~^, ~})."
                     (unknown-transformation-rule-operation condition)
                     (transformation-rule-error-rule condition)
                     (transformation-rules))))
  (:documentation "A rule that is not registered was named."))

(define-condition no-recorded-task-tree (error)
  ((top-level-name :initarg :top-level-name :reader no-recorded-task-tree-top-level-name
                   :documentation "The name of the top-level plan asked for."))
  (:report (lambda (condition stream)
             (format stream "The top-level plan ~s has no recorded task tree to transform: ~
                             run it first."
                     (no-recorded-task-tree-top-level-name condition))))
  (:documentation "Rules were to be applied to a top-level plan that has not run."))

(define-condition rule-ran-plan (transformation-rule-error)
  ((top-level-name :initarg :top-level-name :reader rule-ran-plan-top-level-name
                   :documentation "The top-level plan the rule started."))
  (:report (lambda (condition stream)
             (format stream "The transformation rule ~s started a run of the top-level plan ~s; ~
                             a rule changes the recorded task tree, it never executes the plan."
                     (transformation-rule-error-rule condition)
                     (rule-ran-plan-top-level-name condition))))
  (:documentation "A rule's transformation ran the plan it was applied to."))

(setf (documentation 'transformation-rule-error-rule 'function)
      "The name of the rule the transformation-rule-error CONDITION is about."
      (documentation 'invalid-applicability-query-query 'function)
      "The query the invalid-applicability-query CONDITION was signalled for."
      (documentation 'invalid-applicability-query-cause 'function)
      "The Prolog error checking the query signalled, or NIL when the query was no goal at all."
      (documentation 'missing-transformation-function-reason 'function)
      "What is wrong with the rule's function, a string."
      (documentation 'no-recorded-task-tree-top-level-name 'function)
      "The name of the top-level plan that has no recorded task tree.")
