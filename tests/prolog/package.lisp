;;;; The prolog layer's test package and suite.

(defpackage #:cram-xform.prolog.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.prolog.tests)

(def-suite prolog :in cram-xform.tests:cram-xform
  :description "Tests of the prolog layer.")
