;;;; The evaluation layer's test package and suite.

(defpackage #:cram-xform.evaluation.tests
  (:use #:cl #:fiveam))

(in-package #:cram-xform.evaluation.tests)

(def-suite evaluation :in cram-xform.tests:cram-xform
  :description "Tests of the evaluation layer.")

(defun close-p (expected actual &optional (tolerance 1d-12))
  "True when the real ACTUAL is within TOLERANCE of EXPECTED."
  (and (realp actual) (<= (abs (- expected actual)) tolerance)))

(defun read-lines (path)
  "The lines of the text file PATH."
  (with-open-file (stream path) (loop for line = (read-line stream nil) while line collect line)))

(defun csv-without-wall-time (path)
  "The lines of the samples.csv at PATH without their last field, the wall
time, which no two runs share."
  (mapcar (lambda (line) (subseq line 0 (position #\, line :from-end t))) (read-lines path)))

(defun parse-numbers (text)
  "The numbers in TEXT, separated by spaces, read as double floats."
  (with-standard-io-syntax
    (let ((*read-default-float-format* 'double-float) (*read-eval* nil))
      (mapcar #'read-from-string (cl-ppcre:split " +" (string-trim " " text))))))

(defun read-reference-csv (name)
  "The rows of the reference CSV file NAME in tests/fixtures/, each a list of
strings, without the header."
  (rest (cl-csv:read-csv (cram-xform.tests:fixture-file name))))
