;;;; Tests of the projection clock hook.

(in-package #:cram-xform.language.tests)

(in-suite language)

(test the-projection-clock-reads-the-hook-as-a-double-float
  (is (eql 0d0 (cpl:projection-time)))
  (let ((cpl:*projection-clock* (constantly 3/2)))
    (is (eql 1.5d0 (cpl:projection-time)))))
