;;;; How transforms objects print: unreadably as CRAM does, readably as constructor calls.

(in-package #:cram-xform.transforms)

(defun print-transforms-object (object stream constructor arguments)
  "Print OBJECT on STREAM.  Readably (with `*read-eval*'), as `#.(CONSTRUCTOR
ARGUMENTS...)', which reads back as an equal object; otherwise the CRAM way, as
`#<TYPE (1.0d0 2.0d0 3.0d0)>' when the ARGUMENTS are numbers and as
`#<TYPE argument...>' when they are objects."
  (cond ((and *print-readably* *read-eval*)
         (format stream "#.(~s~{ ~s~})" constructor arguments))
        (*print-readably*
         (error 'print-not-readable :object object))
        (t
         (print-unreadable-object (object stream :type t)
           (format stream (if (every #'realp arguments) "(~{~s~^ ~})" "~{~s~^ ~}")
                   arguments)))))
