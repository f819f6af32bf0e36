;;;; The scenarios layer's test package and suite.

(defpackage #:cram-xform.scenarios.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.scenarios.tests)

(def-suite scenarios :in cram-xform.tests:cram-xform
  :description "Tests of the scenarios layer.")
