;;;; The ffi layer's package: the CFFI bindings to bullet-wrapper.

(defpackage #:cram-xform.ffi
  (:use #:cl)
  (:export
   ;; library.lisp
   #:*library-pathname*
   #:load-bullet-wrapper
   ;; status.lisp
   #:bullet-wrapper-error
   #:bullet-wrapper-error-status
   #:bullet-wrapper-error-function
   #:bullet-wrapper-error-message
   #:invalid-handle-error
   #:check-status
   #:live-object-count))
