;;;; The plans layer's test package and suite.

(defpackage #:cram-xform.plans.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.plans.tests)

(def-suite plans :in cram-xform.tests:cram-xform
  :description "Tests of the plans layer.")
