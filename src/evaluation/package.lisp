;;;; The evaluation layer's package: metrics, statistics, the batch runner and its reports.

(defpackage #:cram-xform.evaluation
  (:use #:cl)
  (:nicknames))
