;;;; The utilities layer's test package and suite.

(defpackage #:cram-xform.utilities.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.utilities.tests)

(def-suite utilities :in cram-xform.tests:cram-xform
  :description "Tests of the utilities layer.")
