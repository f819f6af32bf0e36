;;;; Applying rules (thesis Figure 3.11): prove each enabled rule's query in priority order, apply the first that holds, record it.

(in-package #:cram-xform.transformation)

(defun rule-input-schema (rule-name top-level-name)
  "The input schema the registered rule RULE-NAME would get for the recorded
task tree of the top-level plan TOP-LEVEL-NAME: the lazy list of the
solutions of its query, NIL when it does not apply.  Whether it is enabled
does not matter."
  (let ((query (transformation-rule-query rule-name)))
    (recorded-task-tree top-level-name)
    (solutions-for-top-level-plan top-level-name query)))

(defun applicable-rules (top-level-name)
  "The names of the enabled rules whose queries hold for the recorded task
tree of the top-level plan TOP-LEVEL-NAME, highest priority first."
  (remove-if-not (lambda (name) (rule-input-schema name top-level-name))
                 (enabled-transformation-rules)))

(defun apply-rule (name input-schema top-level-name tree)
  "Call the transformation NAME on INPUT-SCHEMA for TOP-LEVEL-NAME, whose
task tree is TREE, and record what it changed.  Returns the record."
  (let ((changed (call-recording-changes
                  tree name top-level-name
                  (lambda ()
                    (with-top-level-plan (top-level-name)
                      (funcall name input-schema top-level-name))))))
    (record-rule-application tree name top-level-name input-schema changed)))

(defun apply-rules (top-level-name)
  "Apply one transformation rule to the recorded task tree of the top-level
plan TOP-LEVEL-NAME (or to the task tree TOP-LEVEL-NAME itself, such as a
scenario run's, which need not be registered): prove the query of each enabled rule in priority order
against it, and call the transformation of the first that has a solution on
the lazy list of its solutions (the input schema).  The rule changes the tree
by code replacements and structural edits; the plan is not run: its next run
follows them.  Call it again to apply the next rule, until it returns NIL.
Returns the name of the rule applied and its `rule-application' record, or
NIL when no rule applies.  Signals `no-recorded-task-tree' when the plan has
not run."
  (let ((tree (recorded-task-tree top-level-name)))
    (dolist (name (enabled-transformation-rules) nil)
      (let ((input-schema (solutions-for-top-level-plan top-level-name
                                                        (transformation-rule-query name))))
        (when input-schema
          (return (values name (apply-rule name input-schema top-level-name tree))))))))

(defun apply-rules-until-none-applies (top-level-name &key (limit 100))
  "Call `apply-rules' on TOP-LEVEL-NAME until no rule applies.  Returns the
records of the applications, oldest first.  Signals an error when a rule
still applies after LIMIT applications, which means a rule takes what it
transformed again."
  (let ((applications '()))
    (loop
      (multiple-value-bind (name application) (apply-rules top-level-name)
        (unless name
          (return (nreverse applications)))
        (push application applications)
        (when (> (length applications) limit)
          (error "Transformation rules still apply to ~s after ~d applications ~
                  (the last: ~s); does a rule take what it transformed again?"
                 top-level-name limit name))))))
