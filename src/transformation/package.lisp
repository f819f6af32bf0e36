;;;; The transformation layer's package: the transformation rule registry and the rules.

(defpackage #:cram-xform.transformation
  (:use #:cl)
  (:nicknames #:plt))
