;;;; The test core's package: the root suite and the paths tests need.

(defpackage #:cram-xform.tests
  (:use #:cl)
  (:export #:cram-xform
           #:project-file
           #:fixture-file
           #:with-temporary-directory
           #:run-tests-and-report))

(in-package #:cram-xform.tests)

(fiveam:def-suite cram-xform
  :description "Every test of cram-xform; each layer adds a suite of its own.")

(defun project-file (relative-path)
  "The absolute pathname of RELATIVE-PATH inside the project's directory."
  (asdf:system-relative-pathname "cram-xform/tests/core" relative-path))

(defun fixture-file (relative-path)
  "The absolute pathname of RELATIVE-PATH inside tests/fixtures/."
  (project-file (concatenate 'string "tests/fixtures/" relative-path)))

(defun call-with-temporary-directory (function)
  "Call FUNCTION with a fresh directory that is deleted afterwards."
  (let ((directory (uiop:ensure-directory-pathname
                    (format nil "~acram-xform-test-~36r-~36r/"
                            (uiop:temporary-directory)
                            (get-universal-time) (random (expt 36 8))))))
    (ensure-directories-exist directory)
    (unwind-protect (funcall function directory)
      (uiop:delete-directory-tree directory :validate t :if-does-not-exist :ignore))))

(defmacro with-temporary-directory ((directory) &body body)
  "Run BODY with DIRECTORY bound to a fresh directory that is deleted afterwards."
  `(call-with-temporary-directory (lambda (,directory) ,@body)))
