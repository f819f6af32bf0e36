;;;; Tests of the transforms-error condition.

(in-package #:cram-xform.transforms.tests)

(in-suite transforms)

(test transforms-error-is-an-error-with-a-message-naming-the-value
  (let ((condition (handler-case (cl-tf:normalize-vector (v 0 0 0))
                     (cl-tf:transforms-error (condition) condition))))
    (is (typep condition 'error))
    (is (search "normalize-vector" (princ-to-string condition)))
    (is (search "(0.0d0 0.0d0 0.0d0)" (princ-to-string condition)))))
