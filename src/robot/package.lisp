;;;; The robot layer's package: the PR2's knowledge and the process modules.

(defpackage #:cram-xform.robot
  (:use #:cl)
  (:nicknames))
