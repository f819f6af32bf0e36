;;;; Plan failures: the base conditions of the plan language and `fail'.

(in-package #:cram-xform.language)

(define-condition plan-failure (serious-condition) ()
  (:documentation "A plan failed.  Plans catch plan failures with
`with-failure-handling'; one that no plan handles ends the top-level plan and
reaches its caller."))

(define-condition simple-plan-failure (simple-condition plan-failure) ()
  (:documentation "A plan failure described by a format control and its
arguments."))

(define-condition composite-failure (plan-failure)
  ((failures :initform '() :initarg :failures :reader composite-failures))
  (:documentation "Several alternatives failed (`try-in-order', `try-all');
`composite-failures' lists their failures in the order they happened.")
  (:report (lambda (condition stream)
             (format stream "All ~d alternative~:p failed:~{~%  ~a~}"
                     (length (composite-failures condition))
                     (composite-failures condition)))))

(setf (documentation 'composite-failures 'function)
      "The failures, in order, that make up the composite failure CONDITION.")

(defun coerce-to-condition (datum arguments)
  "The condition `fail' signals for DATUM and ARGUMENTS."
  (etypecase datum
    (condition
     (when arguments
       (error "fail: arguments ~s given with the condition ~s." arguments datum))
     datum)
    (symbol (apply #'make-condition datum arguments))
    (string (make-condition 'simple-plan-failure
                            :format-control datum :format-arguments arguments))))

(defun fail (&rest arguments)
  "Signal a plan failure and do not return.  With no ARGUMENTS, a
`simple-plan-failure'; with a condition, that condition; with a symbol and
initargs, a new condition of that type, as in (fail 'common-fail:object-not-found
:object ?object); with a format control and its arguments, a
`simple-plan-failure' of that message."
  (let ((condition (if arguments
                       (coerce-to-condition (first arguments) (rest arguments))
                       (make-condition 'simple-plan-failure
                                       :format-control "Plan failure."
                                       :format-arguments '()))))
    (error condition)))
