;;;; The reasoning layer's package: Prolog predicates over the task tree and the world.

(defpackage #:cram-xform.reasoning
  (:use #:cl)
  (:nicknames))
