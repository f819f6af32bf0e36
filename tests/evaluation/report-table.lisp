;;;; Tests of the report tables on stdout and in report.md.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(test the-stdout-table-has-the-thesis-columns-and-a-row-of-changes
  (let* ((text (with-output-to-string (stream)
                 (cram-xform.evaluation:print-report-table (hand-made-summary) stream)))
         (lines (remove "" (cl-ppcre:split "\\n" text) :test #'string=)))
    (is (string= "walks" (first lines)))
    (is (equal '("variant" "samples" "nav_dist_mean" "nav_dist_var" "p_nav" "grip_dist_mean"
                 "total_dist_mean" "actions_mean" "error_pct" "duration_mean")
               (cl-ppcre:split " +" (second lines))))
    (is (equal '("original" "4" "12.00" "4.00" "-" "-" "10.00" "25.0" "-")
               (cl-ppcre:split " +" (fourth lines))))
    (is (equal (list "transformed" "4" "8.00" "3.00"
                     (format nil "~,3f" (cram-xform.evaluation:welch-p-value-lower '(10 12 14)
                                                                                  '(6 9 9)))
                     "-" "-" "10.00" "25.0" "-")
               (cl-ppcre:split " +" (fifth lines))))
    (is (equal '("change" "transformed" "-33.33%" "-" "-" "+0.00%" "+0.0" "-")
               (cl-ppcre:split " +" (sixth lines))))))

(test report-md-holds-the-table-the-comparisons-and-the-runs
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((path (merge-pathnames "report.md" directory)))
      (cram-xform.evaluation:write-markdown-report (list (hand-made-summary)) path)
      (let ((text (alexandria:read-file-into-string path)))
        (is (search "## walks" text))
        (is (search "| variant | samples | nav_dist_mean | nav_dist_var | p_nav |" text))
        (is (search "| original | 4 | 12.00 | 4.00 |" text))
        (is (search "| nav_dist | transformed | 8.00 | 12.00 | -33.33% |" text))
        (is (search "- transformed: 4 runs, 1 with error (1 failed, 0 crashed)" text))))))
