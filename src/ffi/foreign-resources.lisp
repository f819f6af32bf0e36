;;;; Foreign resources: bullet-wrapper objects held from Lisp, freed explicitly or, failing that, by a finalizer.

(in-package #:cram-xform.ffi)

(defstruct (foreign-resource (:constructor nil))
  "A bullet-wrapper object that Lisp owns through its handle.  Its handle is 0
once it has been destroyed."
  (handle 0 :type (unsigned-byte 64)))

(setf (documentation 'foreign-resource-handle 'function)
      "The bullet-wrapper handle of the foreign resource, 0 once destroyed.")

(defun own-foreign-resource (resource destroy-function)
  "Make RESOURCE's handle freed by DESTROY-FUNCTION (a function of the handle
returning a status) when RESOURCE becomes garbage without having been
destroyed.  Returns RESOURCE."
  (let ((handle (foreign-resource-handle resource)))
    ;; The finalizer must not refer to RESOURCE, or it would never be garbage.
    (trivial-garbage:finalize resource (lambda () (funcall destroy-function handle))))
  resource)

(defun release-foreign-resource (resource destroy-function function-name)
  "Free RESOURCE now with DESTROY-FUNCTION, once: later calls do nothing.  A
failure signals a `bullet-wrapper-error' naming FUNCTION-NAME."
  (let ((handle (foreign-resource-handle resource)))
    (unless (zerop handle)
      (trivial-garbage:cancel-finalization resource)
      (setf (foreign-resource-handle resource) 0)
      (let ((status (funcall destroy-function handle)))
        (unless (zerop status)
          (signal-status status function-name)))))
  (values))

(defun foreign-resource-alive-p (resource)
  "True while RESOURCE has not been destroyed from Lisp."
  (/= 0 (foreign-resource-handle resource)))

(defmacro with-out-handle ((variable) form)
  "Evaluate FORM, a checked call writing a new handle through the pointer
VARIABLE, and return that handle."
  `(cffi:with-foreign-object (,variable :uint64)
     ,form
     (cffi:mem-ref ,variable :uint64)))
