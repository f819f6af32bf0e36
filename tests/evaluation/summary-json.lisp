;;;; Tests of summary.json.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(test json-values-are-written-as-json
  (flet ((json (value) (with-output-to-string (stream)
                         (cram-xform.evaluation::write-json value stream))))
    (is (string= "null" (json nil)))
    (is (string= "true" (json :true)))
    (is (string= "1.5e-100" (json 1.5d-100)))
    (is (string= "\"a \\\"quoted\\\"\\nline\"" (json (format nil "a \"quoted\"~%line"))))
    (is (string= "[]" (json #())))
    (signals error (json :unknown))))

(test summary-json-parses-back-with-the-numbers-of-the-summary
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((path (merge-pathnames "summary.json" directory)))
      (cram-xform.evaluation:write-summary-json (list (hand-made-summary)) path)
      (let* ((json (with-open-file (stream path)
                    (let ((*read-default-float-format* 'double-float))
                      (yason:parse stream))))
             (experiment (first (gethash "experiments" json)))
             (variants (gethash "variants" experiment))
             (transformed (second variants)))
        (is (string= "walks" (gethash "experiment" experiment)))
        (is (string= "original" (gethash "baseline" experiment)))
        (is (= 2 (length variants)))
        (is (= 4 (gethash "runs" (first variants))))
        (is (= 3 (gethash "used" (first variants))))
        (is (close-p 12 (gethash "mean" (gethash "nav_dist" (gethash "metrics" (first variants))))))
        (is (null (gethash "vs_baseline" (first variants))))
        (is (close-p (cram-xform.evaluation:welch-p-value-lower '(10 12 14) '(6 9 9))
                     (gethash "p_lower" (gethash "nav_dist" (gethash "vs_baseline" transformed)))))
        (is (= 1 (gethash "failed" transformed)))))))
