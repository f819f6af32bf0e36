;;;; The transforms layer's test package and suite.

(defpackage #:cram-xform.transforms.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.transforms.tests)

(def-suite transforms :in cram-xform.tests:cram-xform
  :description "Tests of the transforms layer.")
