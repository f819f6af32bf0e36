;;;; The scenarios' package: the thesis' scenarios 1 to 3 and their experiments.

(defpackage #:cram-xform.scenarios
  (:use #:cl))
