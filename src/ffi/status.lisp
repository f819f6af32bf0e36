;;;; Status codes of bullet-wrapper turned into Lisp conditions.

(in-package #:cram-xform.ffi)

(cffi:defcfun ("cxb_last_error_message" %last-error-message) :string)
(cffi:defcfun ("cxb_status_name" %status-name) :string (status :int32))
(cffi:defcfun ("cxb_live_object_count" %live-object-count) :int32
  (out-count (:pointer :int64)))

(define-condition bullet-wrapper-error (error)
  ((status :initarg :status :reader bullet-wrapper-error-status
           :documentation "The status name, a keyword such as :cxb-parse-error.")
   (function :initarg :function :reader bullet-wrapper-error-function
             :documentation "The name of the C function that failed.")
   (message :initarg :message :reader bullet-wrapper-error-message
            :documentation "What bullet-wrapper said was wrong."))
  (:report (lambda (condition stream)
             (format stream "~a failed (~a): ~a"
                     (bullet-wrapper-error-function condition)
                     (bullet-wrapper-error-status condition)
                     (bullet-wrapper-error-message condition))))
  (:documentation "A call into bullet-wrapper returned a failure status."))

(define-condition invalid-handle-error (bullet-wrapper-error) ()
  (:documentation "bullet-wrapper refused a handle that was null, freed or of
the wrong kind."))

(setf (documentation 'bullet-wrapper-error-status 'function)
      "The status of the failed call, a keyword such as :cxb-parse-error."
      (documentation 'bullet-wrapper-error-function 'function)
      "The name of the C function whose call failed."
      (documentation 'bullet-wrapper-error-message 'function)
      "What bullet-wrapper said was wrong.")

(defun signal-status (status function-name)
  "Signal the condition for the failure STATUS of FUNCTION-NAME."
  (let ((name (intern (substitute #\- #\_ (%status-name status)) :keyword))
        (message (%last-error-message)))
    (error (if (= status 1) 'invalid-handle-error 'bullet-wrapper-error)
           :status name :function function-name :message message)))

(defmacro check-status (form)
  "Evaluate FORM, a call of a bullet-wrapper function returning a status, and
signal a `bullet-wrapper-error' naming that function when it failed."
  (let ((status (gensym "STATUS")))
    `(let ((,status ,form))
       (declare (type (signed-byte 32) ,status))
       (unless (zerop ,status)
         (signal-status ,status ',(first form)))
       (values))))

(defun live-object-count ()
  "How many objects of all kinds bullet-wrapper holds alive."
  (cffi:with-foreign-object (count :int64)
    (check-status (%live-object-count count))
    (cffi:mem-ref count :int64)))
