;;;; Tests of numbers as text.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(test exact-number-text-reads-back-as-the-same-number
  (is (string= "191" (cram-xform.evaluation::exact-number-text 191)))
  (is (string= "1.5" (cram-xform.evaluation::exact-number-text 1.5d0)))
  (is (string= "0.5" (cram-xform.evaluation::exact-number-text 1/2)))
  (is (string= "8.167877823488541e-184"
               (cram-xform.evaluation::exact-number-text 8.167877823488541d-184)))
  (let ((value (/ 1d0 3)))
    (is (= value (let ((*read-default-float-format* 'double-float))
                   (read-from-string (cram-xform.evaluation::exact-number-text value)))))))

(test rounded-texts-for-tables
  (is (string= "37.96" (cram-xform.evaluation::rounded-number-text 37.9612d0)))
  (is (string= "-" (cram-xform.evaluation::rounded-number-text nil)))
  (is (string= "-30.72%" (cram-xform.evaluation::percent-change-text -30.7213d0)))
  (is (string= "+6.92%" (cram-xform.evaluation::percent-change-text 6.92d0)))
  (is (string= "< 0.001" (cram-xform.evaluation::p-value-text 1d-9)))
  (is (string= "0.400" (cram-xform.evaluation::p-value-text 0.4d0)))
  (is (string= "-" (cram-xform.evaluation::p-value-text nil))))
