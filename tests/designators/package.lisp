;;;; The designators layer's test package and suite.

(defpackage #:cram-xform.designators.tests
  (:use #:cl #:fiveam)
  (:local-nicknames (#:ffi #:cram-xform.ffi))
  (:import-from #:cram-xform.tests #:project-file #:with-temporary-directory))

(in-package #:cram-xform.designators.tests)

(def-suite designators :in cram-xform.tests:cram-xform
  :description "Tests of the designators layer.")
