;;;; The transformation layer's package: the transformation rule registry and the rules.

(defpackage #:cram-xform.transformation
  (:use #:cl)
  (:nicknames #:plt)
  (:export
   ;; conditions
   #:transformation-rule-error #:transformation-rule-error-rule
   #:invalid-applicability-query #:invalid-applicability-query-query
   #:invalid-applicability-query-cause
   #:missing-transformation-function #:missing-transformation-function-reason
   #:unknown-transformation-rule
   #:no-recorded-task-tree #:no-recorded-task-tree-top-level-name
   #:rule-ran-plan
   ;; the plan the rules work on
   #:*top-level-name* #:with-top-level-plan #:top-level-plan-node
   ;; the registry
   #:register-transformation-rule #:unregister-transformation-rule #:with-rule-registry
   #:disable-transformation-rule #:enable-transformation-rule #:prioritize-rule
   #:transformation-rules #:enabled-transformation-rules #:transformation-rule-query
   #:transformation-rule-enabled-p
   ;; applying rules
   #:rule-input-schema #:applicable-rules #:apply-rules #:apply-rules-until-none-applies
   ;; what was applied
   #:rule-application #:rule-application-p #:rule-application-rule
   #:rule-application-top-level-name #:rule-application-input-schema
   #:rule-application-changed-nodes #:rule-applications #:transformed-task-p
   ;; pictures
   #:save-transformation-pictures #:*picture-depth*
   ;; the rules
   #:both-hands-rule #:environment-rule #:tray-rule
   #:*carrier-type* #:*carrier-capacity* #:*carrier-search-location* #:carrier-target-pose))
