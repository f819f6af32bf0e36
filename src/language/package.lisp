;;;; The language layer's packages: the plan language (cpl), the executive (exe) and the common failures (common-fail).

(defpackage #:cram-xform.language
  (:use #:cl)
  (:nicknames #:cpl #:cpl-impl)
  (:export
   ;; clocks
   #:*projection-clock*
   #:projection-time
   #:wall-time
   ;; the task tree
   #:code #:make-code #:code-p #:code-sexp #:code-function #:code-parameters
   #:task-tree-node #:task-tree-node-p
   #:task-tree-node-form
   #:task-tree-node-call-number
   #:task-tree-node-code
   #:task-tree-node-code-replacements
   #:task-tree-node-effective-code
   #:task-tree-node-parameters
   #:task-tree-node-parent
   #:task-tree-node-children
   #:task-tree-node-tombstones
   #:task-tree-node-path
   #:task-tree-node-path-part
   #:task-tree-node-status
   #:task-tree-node-result
   #:task-tree-node-failure
   #:task-tree-node-run
   #:task-tree-node-created-time
   #:task-tree-node-started-time
   #:task-tree-node-ended-time
   #:task-tree-node-created-wall-time
   #:task-tree-node-started-wall-time
   #:task-tree-node-ended-wall-time
   #:task-tree-node-motions
   #:task-tree-node-derived-data
   #:task-tree-node-inserted-p
   #:task-tree-node-root
   #:task-tree-node-ancestor-p
   #:stale-task-tree-node-p
   #:task-tree #:task-tree-p #:make-task-tree #:task-tree-name #:task-tree-run-count
   #:*task-tree*
   #:make-path-part
   #:canonical-task-path
   #:parse-path-part
   #:map-task-tree
   #:flatten-task-tree
   #:task-tree-size
   ;; observers
   #:add-task-tree-observer
   #:remove-task-tree-observer
   #:with-task-tree-observer
   #:*task-tree-observers*
   ;; failures
   #:plan-failure
   #:simple-plan-failure
   #:composite-failure
   #:composite-failures
   #:fail
   #:with-failure-handling
   #:retry
   #:with-retry-counters
   #:do-retry
   #:get-counter
   #:reset-counter
   ;; running code as tasks
   #:call-as-task
   #:current-task-tree-node
   #:current-task-path
   #:attach-motion
   #:task-not-executable
   #:task-tree-busy
   #:nested-top-level
   ;; plans
   #:def-cram-function
   #:with-tags
   #:cram-function-code
   #:top-level
   #:def-top-level-cram-function
   #:get-top-level-task-tree
   #:remove-top-level-task-tree
   #:register-top-level-task-tree
   #:top-level-task-tree-names
   #:with-fresh-task-trees
   #:seq
   #:par
   #:pursue
   #:try-all
   #:try-in-order
   ;; code replacement
   #:replace-task-code
   #:remove-task-code-replacement
   #:remove-task-code-replacements
   #:remove-all-code-replacements
   #:without-replacement-p
   #:ensure-task-tree-node
   ;; structural edits
   #:insert-task-node
   #:insert-cram-function-node
   #:remove-task-node
   #:move-task-node
   #:execute-task-tree-node
   #:execute-task-tree
   ;; the execution trace
   #:save-task-tree
   #:load-task-tree
   #:task-tree-trace-forms
   #:task-trees-equal
   #:encode-trace-object
   #:decode-trace-object
   #:unknown-trace-object
   #:unknown-trace-object-p
   #:unknown-trace-object-type
   #:unknown-trace-object-data
   #:trace-file-error
   #:+trace-format-version+
   ;; pictures and outlines
   #:parameter-label
   #:task-tree-node-label
   #:write-task-tree-dot
   #:task-tree-dot-string
   #:save-task-tree-dot
   #:save-task-tree-svg
   #:print-task-tree
   #:task-tree-outline))

(defpackage #:cram-xform.common-failures
  (:use #:cl)
  (:nicknames #:common-fail)
  (:export
   #:common-failure #:error-description #:failure-object #:failure-pose
   #:low-level-failure
   #:perception-failure
   #:object-not-found #:object-not-found-object
   #:navigation-failure
   #:navigation-pose-unreachable #:navigation-failure-pose-stamped
   #:navigation-pose-in-collision
   #:manipulation-failure
   #:ik-failure #:ik-failure-pose
   #:manipulation-goal-not-reached
   #:gripping-failed #:gripping-failed-object
   #:gripper-closed-completely
   #:object-unstable #:object-unstable-object
   #:looking-failure
   #:ptu-goal-unreachable #:ptu-goal-unreachable-pose
   #:high-level-failure
   #:object-nowhere-to-be-found #:object-nowhere-to-be-found-object
   #:object-unreachable #:object-unreachable-object
   #:object-unfetchable #:object-unfetchable-object
   #:object-undeliverable #:object-undeliverable-object
   #:environment-unreachable
   #:environment-manipulation-impossible
   #:searching-failed #:searching-failed-object
   #:fetching-failed #:fetching-failed-object
   #:delivering-failed #:delivering-failed-object
   #:designator-error #:designator-error-designator
   #:perception-low-level-failure
   #:perception-object-not-found
   #:navigation-low-level-failure
   #:manipulation-low-level-failure
   #:manipulation-pose-unreachable
   #:ptu-low-level-failure))

(defpackage #:cram-xform.executive
  (:use #:cl)
  (:nicknames #:exe)
  (:export
   #:perform
   #:generic-perform
   #:perform-code
   #:insert-perform-node
   #:perform-node-p
   #:perform-node-designator
   #:*perform-form*))
