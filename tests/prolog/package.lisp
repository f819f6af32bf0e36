;;;; The prolog layer's test package and suite.

(defpackage #:cram-xform.prolog.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.prolog.tests)

(def-suite prolog :in cram-xform.tests:cram-xform
  :description "Tests of the prolog layer.")

(defun solutions (query &optional bindings)
  "Every solution of QUERY under BINDINGS, as a list of binding sets."
  (cut:force-ll (prolog:prolog query bindings)))

(defun values-of (variable query &optional bindings)
  "The value of VARIABLE in each solution of QUERY, in order."
  (mapcar (lambda (solution) (cut:var-value variable solution))
          (solutions query bindings)))

(defun provable-p (query &optional bindings)
  "True when QUERY has a solution."
  (not (null (prolog:prolog query bindings))))
