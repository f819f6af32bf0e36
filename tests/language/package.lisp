;;;; The language layer's test package and suite.

(defpackage #:cram-xform.language.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.language.tests)

(def-suite language :in cram-xform.tests:cram-xform
  :description "Tests of the language layer.")
