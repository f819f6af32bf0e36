;;;; The evaluation layer's test package and suite.

(defpackage #:cram-xform.evaluation.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.evaluation.tests)

(def-suite evaluation :in cram-xform.tests:cram-xform
  :description "Tests of the evaluation layer.")
