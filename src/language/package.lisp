;;;; The language layer's package: plans, failures, the task tree and the execution trace.

(defpackage #:cram-xform.language
  (:use #:cl)
  (:nicknames #:cpl #:cpl-impl))
