;;;; The utilities layer's package: lazy lists, binding helpers and small utilities.

(defpackage #:cram-xform.utilities
  (:use #:cl)
  (:nicknames #:cut))
