;;;; The ffi layer's test package and suite.

(defpackage #:cram-xform.ffi.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.ffi.tests)

(def-suite ffi :in cram-xform.tests:cram-xform
  :description "Tests of the ffi layer.")
