;;;; Plans as task tree nodes: def-cram-function, with-tags and :tag.

(in-package #:cram-xform.language)

(eval-when (:compile-toplevel :load-toplevel :execute)
  (defun expand-tag (name body)
    "The code of (:tag NAME . BODY): BODY as the node `(tagged NAME)'."
    (check-type name symbol)
    `(call-as-task '(tagged ,name) ',body (lambda () ,@body) '())))

(defmacro with-tags (&body body)
  "Run BODY, in which (:tag name form*) runs FORMS as the task tree node
`(tagged name)'.  The bodies of cram functions are in an implicit with-tags."
  `(macrolet ((:tag (name &body tag-body)
                (expand-tag name tag-body)))
     ,@body))

(defmacro def-cram-function (name lambda-list &body body)
  "Define the plan NAME: a function of LAMBDA-LIST whose every call is a task
tree node `(NAME)' (`(NAME :call n)' for the n-th call in the same parent)
whose code is BODY, its parameters the call's arguments.  A code replacement
of the node runs instead of BODY, on the same arguments."
  (multiple-value-bind (forms declarations documentation)
      (alexandria:parse-body body :documentation t)
    (let ((arguments (gensym "ARGUMENTS")))
      (flet ((body-function ()
               `(lambda ,lambda-list
                  ,@declarations
                  (block ,name (with-tags ,@forms)))))
        `(progn
           (setf (get ',name 'plan-type) :plan
                 (get ',name 'cram-function-code)
                 (cons '(replaceable-function ,name ,lambda-list ,@forms)
                       ,(body-function)))
           (defun ,name (&rest ,arguments)
             ,@(when documentation (list documentation))
             (call-as-task '(,name)
                           '(replaceable-function ,name ,lambda-list ,@forms)
                           ,(body-function)
                           ,arguments)))))))

(defun cram-function-code (name &rest arguments)
  "The code of a call of the cram function NAME on ARGUMENTS, for
`insert-task-node'; its form is (NAME)."
  (let ((code (get name 'cram-function-code)))
    (unless code
      (error "~s is not a cram function (one defined with cpl:def-cram-function)." name))
    (make-code :sexp (car code) :function (cdr code) :parameters arguments)))
