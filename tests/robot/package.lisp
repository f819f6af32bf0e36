;;;; The robot layer's test package and suite.

(defpackage #:cram-xform.robot.tests
  (:use #:cl #:fiveam)
  (:local-nicknames (#:robot #:cram-xform.robot)))

(in-package #:cram-xform.robot.tests)

(def-suite robot :in cram-xform.tests:cram-xform
  :description "Tests of the robot layer.")
