;;;; The reasoning layer's test package and suite.

(defpackage #:cram-xform.reasoning.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.reasoning.tests)

(def-suite reasoning :in cram-xform.tests:cram-xform
  :description "Tests of the reasoning layer.")
