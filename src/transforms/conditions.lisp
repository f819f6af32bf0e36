;;;; The condition the transforms layer signals when an input makes no geometric sense.

(in-package #:cram-xform.transforms)

(define-condition transforms-error (simple-error)
  ()
  (:documentation "Signalled when a transforms function gets an input it cannot
work with, such as the zero vector where a direction is needed or a list of the
wrong length where a pose is expected.  The message names the function and the
offending value."))

(defun transforms-error (control &rest arguments)
  "Signal a `transforms-error' whose message is CONTROL formatted with ARGUMENTS."
  (error 'transforms-error :format-control control :format-arguments arguments))
