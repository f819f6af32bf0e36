;;;; Finding and loading bullet-wrapper's shared library.

(in-package #:cram-xform.ffi)

(defparameter *library-pathname*
  (asdf:system-relative-pathname "cram-xform/ffi" "build/libcram-xform-bullet.so")
  "Where `make build' puts bullet-wrapper's shared library.")

(defun load-bullet-wrapper ()
  "Load bullet-wrapper's shared library from `*library-pathname*', once.  Signals
an error that says to run `make build' when the library has not been built."
  (unless (probe-file *library-pathname*)
    (error "bullet-wrapper's library ~a does not exist; run `make build' first."
           (namestring *library-pathname*)))
  (cffi:load-foreign-library *library-pathname*))

(load-bullet-wrapper)
