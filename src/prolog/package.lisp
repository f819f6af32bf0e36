;;;; The prolog layer's package: the embedded Prolog.

(defpackage #:cram-xform.prolog
  (:use #:cl)
  (:nicknames #:prolog #:cram-prolog))
