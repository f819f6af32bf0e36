;;;; The transforms layer's package: 3D vectors, quaternions, transforms and poses.

(defpackage #:cram-xform.transforms
  (:use #:cl)
  (:nicknames #:cl-tf #:cl-transforms))
