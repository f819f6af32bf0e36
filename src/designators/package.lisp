;;;; The designators layer's package: object, location, action and motion designators.

(defpackage #:cram-xform.designators
  (:use #:cl)
  (:nicknames #:desig))
