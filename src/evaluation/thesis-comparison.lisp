;;;; The thesis' published results (Tables 4.1 to 4.6, and scenario 2's figures) and how ours compare.
;;;;
;;;; For each table of the thesis, `thesis-comparison-rows' sets our summary of
;;;; the same comparison beside it: per metric the thesis' change and ours,
;;;; whether they go the same way, and for the navigation distance (the only
;;;; metric the thesis tested) whether each is significant at 5%.  Which of our
;;;; experiments matches which table is the scenarios' knowledge: they pass
;;;; (table summary variant) triples to `write-thesis-comparison'.

(in-package #:cram-xform.evaluation)

(defparameter *significance-level* 0.05d0
  "The p-value below which the thesis counts an improvement as significant.")

(defparameter *thesis-results*
  '((:table "4.1" :title "Scenario 1, 4 items, both-hands-rule applied twice" :samples 200
     :original (:navigation-distance 37.96 :gripper-distance 84.66 :total-distance 122.62
                :actions 191.39 :error-percent 6)
     :transformed (:navigation-distance 26.30 :gripper-distance 80.20 :total-distance 106.50
                   :actions 193.48 :error-percent 10.5)
     :navigation-variance 5.76 :navigation-significance "< 0.001"
     :changes (:navigation-distance -30.72 :gripper-distance -5.27 :total-distance -13.15
               :actions 1.09 :error-percent 4.5))
    (:table "4.2" :title "Scenario 1, 4 items, tray-rule" :samples 200
     :original (:navigation-distance 37.96 :gripper-distance 84.66 :total-distance 122.62
                :actions 191.39 :error-percent 6)
     :transformed (:navigation-distance 36.85 :gripper-distance 113.79 :total-distance 150.64
                   :actions 248.60 :error-percent 12)
     :navigation-variance 8.39 :navigation-significance "< 0.001"
     :changes (:navigation-distance -2.92 :gripper-distance 34.41 :total-distance 22.85
               :actions 29.89 :error-percent 6))
    (:table "4.3" :title "Scenario 1, 3 items, both-hands-rule" :samples 50
     :original (:navigation-distance 31.93 :gripper-distance 45.49 :total-distance 77.42
                :actions 164.52 :error-percent 60)
     :transformed (:navigation-distance 28.52 :gripper-distance 48.64 :total-distance 66.16
                   :actions 157.43 :error-percent 70)
     :navigation-variance 19.07 :navigation-significance "0.01"
     :changes (:navigation-distance -10.68 :gripper-distance 6.92 :total-distance -14.22
               :actions -4.31 :error-percent 10))
    (:table "4.4" :title "Scenario 1, 3 items, tray-rule" :samples 50
     :original (:navigation-distance 31.93 :gripper-distance 45.49 :total-distance 77.42
                :actions 164.52 :error-percent 60)
     :transformed (:navigation-distance 31.20 :gripper-distance 79.36 :total-distance 110.55
                   :actions 267.46 :error-percent 54)
     :navigation-variance 5.04 :navigation-significance "0.4"
     :changes (:navigation-distance -2.29 :gripper-distance 74.46 :total-distance 25.70
               :actions 62.57 :error-percent -6))
    (:table "4.5" :title "Scenario 1, 2 items, both-hands-rule" :samples 50
     :original (:navigation-distance 19.88 :gripper-distance 35.19 :total-distance 55.07
                :actions 103.94 :error-percent 2)
     :transformed (:navigation-distance 13.04 :gripper-distance 35.15 :total-distance 48.19
                   :actions 101.61 :error-percent 12)
     :navigation-variance 2.27 :navigation-significance "< 0.001"
     :changes (:navigation-distance -34.41 :gripper-distance -0.11 :total-distance -12.49
               :actions -2.24 :error-percent 10))
    (:table "4.6" :title "Scenario 1, 2 items, tray-rule" :samples 50
     :original (:navigation-distance 19.88 :gripper-distance 35.19 :total-distance 55.07
                :actions 103.94 :error-percent 2)
     :transformed (:navigation-distance 27.28 :gripper-distance 68.38 :total-distance 95.66
                   :actions 173.15 :error-percent 8)
     :navigation-variance 4.00 :navigation-significance "< 0.001"
     :changes (:navigation-distance 37.22 :gripper-distance 94.32 :total-distance 80.97
               :actions 66.59 :error-percent 6))
    (:table "scenario 2" :title "Scenario 2, environment-rule (section 4.1's text)" :samples 50
     :original (:navigation-distance 36.34 :gripper-distance 42.68 :actions 125.47)
     :transformed (:navigation-distance 37.67 :gripper-distance 41.68 :actions 122.44)
     :changes (:navigation-distance 3.66 :gripper-distance -2.34 :actions -2.41)))
  "The thesis' published figures, as printed (its own rounding and
inconsistencies included: Table 4.3's total is not the sum of its parts).
Changes are percent changes, the error share's in points; the thesis tested
only the navigation distance, one-tailed at 5%.")

(defparameter *compared-metrics*
  '(:navigation-distance :gripper-distance :total-distance :actions :error-percent)
  "The metrics of the thesis' tables, in their order.")

(defun thesis-table (table)
  "The published results of the thesis' table TABLE (\"4.1\" ... \"4.6\" or
\"scenario 2\"); an `experiment-error' for another name."
  (or (find table *thesis-results* :key (lambda (entry) (getf entry :table)) :test #'string=)
      (experiment-error "The thesis has no table ~s; it has ~{~s~^, ~}." table
                        (mapcar (lambda (entry) (getf entry :table)) *thesis-results*))))

(defun direction-text (change)
  "The direction of the change CHANGE: `lower', `higher', `same' or `-' when unknown."
  (cond ((null change) "-")
        ((minusp change) "lower")
        ((plusp change) "higher")
        (t "same")))

(defun our-change (variant-summary metric)
  "Our change of METRIC for VARIANT-SUMMARY against the baseline: percent for a
metric, points for :error-percent."
  (if (eq metric :error-percent)
      (variant-summary-error-percent-change variant-summary)
      (variant-comparison variant-summary metric :percent-change)))

(defun thesis-comparison-rows (table summary variant)
  "The rows comparing the thesis' table TABLE with VARIANT of our
`experiment-summary' SUMMARY: metric, thesis change, our change, whether both
go the same way, and the significance of each for the navigation distance."
  (let* ((published (thesis-table table))
         (ours (or (find variant (experiment-summary-variants summary)
                         :key #'variant-summary-variant :test #'string=)
                   (experiment-error "The summary of ~a has no variant ~s."
                                     (experiment-summary-name summary) variant))))
    (loop for metric in *compared-metrics*
          for theirs = (getf (getf published :changes) metric)
          for our = (our-change ours metric)
          when theirs
            collect (list (if (eq metric :error-percent) "error_pct" (metric-column metric))
                          (if (eq metric :error-percent)
                              (format nil "~:[~;+~]~,1f" (>= theirs 0) theirs)
                              (percent-change-text theirs))
                          (if (eq metric :error-percent)
                              (if our (format nil "~:[~;+~]~,1f" (>= our 0) our) "-")
                              (percent-change-text our))
                          (cond ((null our) "-")
                                ((string= (direction-text theirs) (direction-text our)) "yes")
                                (t "no"))
                          (if (eq metric :navigation-distance)
                              (or (getf published :navigation-significance) "-")
                              "")
                          (if (eq metric :navigation-distance)
                              (let ((p (variant-comparison ours metric :p-value)))
                                (cond ((null p) "-")
                                      ((< p *significance-level*)
                                       (format nil "~a (significant)" (p-value-text p)))
                                      (t (format nil "~a (not significant)" (p-value-text p)))))
                              "")))))

(defun write-thesis-comparison (comparisons path)
  "Write PATH, a Markdown file setting each of COMPARISONS, lists (table summary
variant), beside the thesis: for the thesis' table TABLE, VARIANT of our
`experiment-summary' SUMMARY.  Returns PATH."
  (with-open-file (stream path :direction :output :if-exists :supersede
                               :external-format :utf-8)
    (format stream "# cram-xform against the thesis~%~%~
                    Changes of the transformed plan against the original: the thesis' ~
                    published figure and ours, whether they go the same way, and for the ~
                    navigation distance the one-tailed significance of each (~,2f).~%"
            *significance-level*)
    (loop for (table summary variant) in comparisons
          for published = (thesis-table table)
          for rows = (thesis-comparison-rows table summary variant)
          do (format stream "~%## Table ~a: ~a~%~%Ours: ~a, ~a against ~a, ~d run~:p of ~a ~
                             (the thesis: ~d samples).~%~%"
                     table (getf published :title) (experiment-summary-name summary) variant
                     (experiment-summary-baseline summary)
                     (variant-summary-runs
                      (find variant (experiment-summary-variants summary)
                            :key #'variant-summary-variant :test #'string=))
                     variant (getf published :samples))
             (print-markdown-table '("metric" "thesis" "ours" "same direction"
                                     "thesis significance" "our p")
                                   rows stream)))
  path)
