;;;; The transformation layer's test package and suite.

(defpackage #:cram-xform.transformation.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.transformation.tests)

(def-suite transformation :in cram-xform.tests:cram-xform
  :description "Tests of the transformation layer.")
