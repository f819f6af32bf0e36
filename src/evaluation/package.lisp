;;;; The evaluation layer's package: metrics, statistics, the batch runner and its reports.

(defpackage #:cram-xform.evaluation
  (:use #:cl)
  (:nicknames)
  (:export
   ;; metrics
   #:*error-action-types* #:navigation-distance #:arm-gripper-distance #:gripper-distance
   #:performed-actions #:action-count #:failed-actions #:error-task-tree-p
   #:projected-duration #:container-work #:task-tree-metrics
   ;; statistics
   #:statistics-error #:mean #:variance #:standard-deviation #:percent-change
   #:log-gamma #:regularized-incomplete-beta #:student-t-cdf
   #:welch-test #:welch-test-t-statistic #:welch-test-degrees-of-freedom
   #:welch-test-p-value #:welch-t-statistic #:welch-degrees-of-freedom #:welch-t-test
   #:welch-p-value-lower #:sample-summary
   ;; experiment
   #:experiment-error #:experiment #:experiment-p #:make-experiment #:define-experiment
   #:experiment-name #:experiment-variants #:experiment-seeds #:experiment-sample-function
   #:experiment-setup-function #:experiment-setup-seed #:experiment-systems
   #:experiment-figures-function
   #:experiment-recipe #:experiment-description
   #:parse-shard #:shard-seeds #:experiment-samples
   ;; run
   #:run #:run-p #:make-run #:run-experiment-name #:run-variant #:run-seed #:run-status
   #:run-failure #:run-wall-seconds #:run-metrics #:run-worker #:run-metric
   #:error-run-p #:run-sample #:run-setup
   ;; run store
   #:run-store #:open-run-store #:close-run-store #:with-run-store #:record-run
   #:completed-seeds #:count-runs #:stored-runs #:merge-run-stores #:run-store-path #:run-store-file
   ;; workers and runner
   #:worker-main #:worker-died #:worker-start-error #:runner-error
   #:*worker-attempts* #:run-missing-samples #:run-experiment #:run-experiments
   #:worker-memory-profile #:run-options-from-environment
   ;; summary and reports
   #:*report-metrics* #:experiment-summary #:experiment-summary-name
   #:experiment-summary-variants #:experiment-summary-baseline #:variant-summary
   #:variant-summary-variant #:variant-summary-runs #:variant-summary-errors
   #:variant-summary-error-percent #:variant-statistic #:variant-comparison
   #:summarize-experiment #:write-samples-csv #:write-summary-json #:write-markdown-report
   #:print-report-table #:plot-error #:write-box-plots #:write-reports
   #:write-experiments-reports #:write-experiments-samples-csv
   #:stored-experiment-names #:stored-variants
   ;; thesis comparison
   #:*thesis-results* #:thesis-table #:thesis-comparison-rows #:write-thesis-comparison
   ;; scenario experiments
   #:*recording-attempts* #:*rule-application-limit* #:*original-variant*
   #:find-rule #:parse-rules #:variant-name #:variant-rules #:scenario-experiment-name
   #:default-samples #:scenario-run-metrics #:scenario-run-note #:record-original-run #:transform-recorded-run
   #:transformed-plan #:scenario-experiment
   ;; the thesis' experiments
   #:*thesis-experiments* #:*thesis-tables-by-variant* #:thesis-experiments
   #:thesis-comparisons #:write-thesis-comparison-reports #:evaluate
   #:run-thesis-experiments #:stored-scenario-experiments #:merge-evaluations
   #:scenario-options-from-environment #:merge-sources-from-environment))
