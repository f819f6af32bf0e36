;;;; The world layer's test package and suite.

(defpackage #:cram-xform.world.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.world.tests)

(def-suite world :in cram-xform.tests:cram-xform
  :description "Tests of the world layer.")
