;;;; Tests of the comparison with the thesis' published tables.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(test the-thesis-tables-are-all-there
  (is (equal '("4.1" "4.2" "4.3" "4.4" "4.5" "4.6" "scenario 2")
             (mapcar (lambda (entry) (getf entry :table)) cram-xform.evaluation:*thesis-results*)))
  (is (= -30.72 (getf (getf (cram-xform.evaluation:thesis-table "4.1") :changes)
                      :navigation-distance)))
  (signals cram-xform.evaluation:experiment-error (cram-xform.evaluation:thesis-table "4.7")))

(test our-changes-stand-beside-the-thesis
  ;; Ours: navigation -33.33% (p about 0.04), actions unchanged, errors +0 points.
  (let ((rows (cram-xform.evaluation:thesis-comparison-rows "4.1" (hand-made-summary)
                                                            "transformed")))
    (is (equal '("nav_dist" "grip_dist" "total_dist" "actions" "error_pct")
               (mapcar #'first rows)))
    (destructuring-bind (metric thesis ours same thesis-significance our-p) (first rows)
      (declare (ignore metric))
      (is (string= "-30.72%" thesis))
      (is (string= "-33.33%" ours))
      (is (string= "yes" same))
      (is (string= "< 0.001" thesis-significance))
      (is (search "(significant)" our-p)))
    (is (equal '("actions" "+1.09%" "+0.00%" "no" "" "") (fourth rows)))
    (is (equal '("error_pct" "+4.5" "+0.0" "no" "" "") (fifth rows)))
    (is (equal '("grip_dist" "-5.27%" "-" "-" "" "") (second rows))))
  (signals cram-xform.evaluation:experiment-error
    (cram-xform.evaluation:thesis-comparison-rows "4.1" (hand-made-summary) "no-such-variant")))

(test the-comparison-file-has-a-section-per-table
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((path (merge-pathnames "thesis-comparison.md" directory)))
      (cram-xform.evaluation:write-thesis-comparison
       (list (list "4.1" (hand-made-summary) "transformed")
             (list "4.5" (hand-made-summary) "transformed"))
       path)
      (let ((text (alexandria:read-file-into-string path)))
        (is (search "## Table 4.1: Scenario 1, 4 items, both-hands-rule applied twice" text))
        (is (search "## Table 4.5" text))
        (is (search "| nav_dist | -34.41% | -33.33% | yes |" text))))))
