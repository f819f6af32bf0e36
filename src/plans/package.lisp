;;;; The plans layer's package: action groundings and the pick-and-place plans.

(defpackage #:cram-xform.plans
  (:use #:cl)
  (:nicknames #:pp-plans))
