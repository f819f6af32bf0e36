;;;; A scenario experiment: one of the thesis' scenarios, its original plan against the plans rules made of it (thesis 3.2, chapter 4).
;;;;
;;;; A variant is the original plan ("original") or the plan some
;;;; transformation rules made, named by those rules without their -rule,
;;;; joined by `+' in the order they are applied ("both-hands",
;;;; "both-hands+environment").  A transformed variant is built as thesis
;;;; section 3.2 has it: one run of the original plan is recorded, and the
;;;; rules are applied to its task tree (with the rule framework,
;;;; `plt:apply-rules', the rules in the order given as their priority) as
;;;; long as one applies; the transformed tree is the plan each sample of the
;;;; variant runs.  The recorded run is the first of the seeds from the
;;;; experiment's recording seed on whose run did its task, so that every
;;;; process builds the same plans.  Every sample runs with its own seed: the
;;;; original plan in a new task tree, a transformed plan in its transformed
;;;; tree, whose latest run is what the metrics read.

(in-package #:cram-xform.evaluation)

(defparameter *recording-attempts* 20
  "How many seeds, from the recording seed on, are tried for a run of the
original plan that did its task, to record and transform.")

(defparameter *rule-application-limit* 20
  "How many rule applications building one variant may take; more means a
rule takes what it transformed again.")

(defparameter *original-variant* "original"
  "The name of the variant that runs the scenario's plan as it is written.")

;;; Variants and rules.

(defun rule-variant-part (rule)
  "The name RULE (a registered rule's symbol) has in variant names: its name,
in lower case, without -rule."
  (let ((name (string-downcase (symbol-name rule))))
    (if (alexandria:ends-with-subseq "-rule" name)
        (subseq name 0 (- (length name) 5))
        name)))

(defun find-rule (name)
  "The registered transformation rule NAME names: a symbol, or a string such
as \"both-hands\" or \"both-hands-rule\" (case does not matter); an
`experiment-error' naming the registered rules otherwise."
  (let ((text (string-downcase (string name))))
    (or (find-if (lambda (rule)
                   (or (string= text (string-downcase (symbol-name rule)))
                       (string= text (rule-variant-part rule))))
                 (plt:transformation-rules))
        (experiment-error "There is no transformation rule ~s; the rules are ~{~a~^, ~}."
                          name (mapcar #'rule-variant-part (plt:transformation-rules))))))

(defun parse-rules (rules)
  "The rules RULES names, in order, as registered rule symbols: RULES is a
list of rule names (see `find-rule'), or a string of them separated by
commas, spaces or `+'; NIL, an empty string or \"none\" is no rule."
  (let ((names (if (listp rules)
                   rules
                   (remove "" (cl-ppcre:split "[,+\\s]+" (string-trim " " rules))
                           :test #'string=))))
    (if (and (= (length names) 1) (string-equal (string (first names)) "none"))
        '()
        (let ((found (mapcar #'find-rule names)))
          (unless (= (length found) (length (remove-duplicates found)))
            (experiment-error "The rules ~s name a rule twice." rules))
          found))))

(defun variant-name (rules)
  "The name of the variant that applies RULES (rule symbols, in order):
\"original\" for none."
  (if rules
      (format nil "~{~a~^+~}" (mapcar #'rule-variant-part rules))
      *original-variant*))

(defun variant-rules (variant)
  "The rules, in order, of the variant named VARIANT (see `variant-name')."
  (if (string= variant *original-variant*)
      '()
      (mapcar #'find-rule (cl-ppcre:split "\\+" variant))))

;;; Scenarios.

(defun scenario-experiment-name (scenario items)
  "The name of the experiment on the thesis' scenario SCENARIO (1, 2 or 3;
scenario 1 with ITEMS items): scenario-1-4, scenario-2, ..."
  (if (eql scenario 1)
      (format nil "scenario-1-~d" items)
      (format nil "scenario-~d" scenario)))

(defun experiment-scenario (scenario items)
  "The scenario SCENARIO (1, 2 or 3; scenario 1 with ITEMS items); an
`experiment-error' for another."
  (unless (and (member scenario '(1 2 3)) (or (/= scenario 1) (member items '(2 3 4))))
    (experiment-error "There is no thesis scenario ~s~@[ with ~s items~]: the scenarios are ~
                       1 (with 2, 3 or 4 items), 2 and 3."
                      scenario (and (eql scenario 1) items)))
  (cram-xform.scenarios:thesis-scenario scenario :items items))

(defun default-samples (scenario items)
  "The thesis' number of samples of SCENARIO with ITEMS items: 200 for scenario
1 with 4 items, 50 for the others."
  (if (and (eql scenario 1) (eql items 4)) 200 50))

;;; One run, its metrics.

(defun scenario-run-metrics (run)
  "The metrics of the scenario-run RUN: those of its task tree (see
`task-tree-metrics') and :goal-reached, whether its goal check passed."
  (append (task-tree-metrics (cram-xform.scenarios:scenario-run-task-tree run))
          (list :goal-reached (cram-xform.scenarios:goal-check-passed-p
                               (cram-xform.scenarios:scenario-run-goal-check run)))))

(defun action-failure-text (node)
  "What failed at the action node NODE: its action type, its object's type and
the class of its failure, as \"fetching spoon failed: object-unfetchable\"."
  (let* ((designator (action-node-designator node))
         (object (desig:desig-prop-value designator :object))
         (object-type (and (desig:designator-p object) (desig:desig-prop-value object :type))))
    (format nil "~(~a~)~@[ ~(~a~)~] failed: ~(~a~)" (action-type designator) object-type
            (type-of (cpl:task-tree-node-failure node)))))

(defun scenario-run-note (run)
  "A line saying what went wrong in the scenario-run RUN, NIL when nothing
did: the first fetching or delivering that failed, else the innermost action
the failure that ended the run came from, else the objects that missed their
goals."
  (let* ((tree (cram-xform.scenarios:scenario-run-task-tree run))
         (failure (cram-xform.scenarios:scenario-run-failure run))
         (failed (failed-actions tree)))
    (cond (failed (action-failure-text (first failed)))
          (failure
           (let ((origin (find failure (performed-actions tree)
                               :key #'cpl:task-tree-node-failure :from-end t)))
             (if origin
                 (action-failure-text origin)
                 (format nil "the plan failed: ~(~a~)" (type-of failure)))))
          ((not (cram-xform.scenarios:goal-check-passed-p
                 (cram-xform.scenarios:scenario-run-goal-check run)))
           (format nil "goals not reached: ~{~(~a~)~^, ~}"
                   (cram-xform.scenarios:goal-check-failed-objects
                    (cram-xform.scenarios:scenario-run-goal-check run)))))))

(defun completed-run-p (run)
  "True when the scenario-run RUN did its task: no error, and its goals reached."
  (and (not (error-task-tree-p (cram-xform.scenarios:scenario-run-task-tree run)))
       (cram-xform.scenarios:scenario-run-succeeded-p run)))

;;; Transformed plans.

(defun record-original-run (scenario recording-seed)
  "The run of SCENARIO's original plan to transform: the first of the seeds
RECORDING-SEED, RECORDING-SEED + 1, ... whose run did its task."
  (loop for seed from recording-seed
        repeat *recording-attempts*
        do (let ((run (cram-xform.scenarios:run-scenario scenario :seed seed)))
             (when (completed-run-p run)
               (return run)))
        finally (experiment-error "None of the ~d runs of ~a from the seed ~d did its task: ~
                                   there is no run to transform."
                                  *recording-attempts*
                                  (cram-xform.scenarios:scenario-name scenario) recording-seed)))

(defun transform-recorded-run (scenario run rules &key on-application)
  "Apply RULES (rule symbols; their order is their priority) to the task tree
of RUN, a recorded run of SCENARIO's original plan, one application after
the other as long as one applies, and return the tree, the transformed plan.
ON-APPLICATION, when given, is called after each application with the rule's
name, its `plt:rule-application' and the tree.  An `experiment-error' when
one of RULES never applies."
  (let ((tree (cram-xform.scenarios:scenario-run-task-tree run))
        (plan (cram-xform.scenarios:scenario-plan scenario))
        (applied '()))
    (cpl:with-fresh-task-trees ()
      (cpl:register-top-level-task-tree plan tree)
      (plt:with-rule-registry (:only rules)
        (loop
          (multiple-value-bind (rule application) (plt:apply-rules plan)
            (unless rule
              (return))
            (push rule applied)
            (when (> (length applied) *rule-application-limit*)
              (experiment-error "The rules ~{~a~^, ~} still apply to ~a after ~d applications."
                                (mapcar #'rule-variant-part rules)
                                (cram-xform.scenarios:scenario-name scenario)
                                *rule-application-limit*))
            (when on-application
              (funcall on-application rule application tree))))))
    (dolist (rule rules)
      (unless (member rule applied)
        (experiment-error "The rule ~a does not apply to the recorded run of ~a (seed ~d)."
                          (rule-variant-part rule)
                          (cram-xform.scenarios:scenario-name scenario)
                          (cram-xform.scenarios:scenario-run-seed run))))
    tree))

(defvar *transformed-plans* (make-hash-table :test 'equal :synchronized t)
  "The transformed task trees this process built, by (experiment variant).")

(defun transformed-plan (experiment-name variant)
  "The task tree of VARIANT of the experiment named EXPERIMENT-NAME, as its
setup built it in this process."
  (or (gethash (list experiment-name variant) *transformed-plans*)
      (experiment-error "The plan of ~a's variant ~a has not been built in this process ~
                         (the experiment's setup builds it)." experiment-name variant)))

(defun build-transformed-plans (experiment-name scenario variants recording-seed)
  "Build the transformed plan of each of VARIANTS but the original for the
experiment EXPERIMENT-NAME on SCENARIO, from the run of the original plan
recorded from RECORDING-SEED on, and keep them for `transformed-plan'."
  (dolist (variant (remove *original-variant* variants :test #'string=))
    (setf (gethash (list experiment-name variant) *transformed-plans*)
          (transform-recorded-run scenario (record-original-run scenario recording-seed)
                                  (variant-rules variant)))))

;;; Samples.

(defun scenario-sample (experiment-name scenario variant seed)
  "The metrics of one run of VARIANT of the experiment EXPERIMENT-NAME on
SCENARIO with SEED and, as a second value, what went wrong in it (see
`scenario-run-note')."
  (let ((run (cram-xform.scenarios:run-scenario
              scenario :seed seed
                       :task-tree (unless (string= variant *original-variant*)
                                    (transformed-plan experiment-name variant)))))
    (values (scenario-run-metrics run) (scenario-run-note run))))

;;; Figures.

(defun save-tree-figure (tree directory name caption)
  "Draw TREE as DIRECTORY/NAME.svg; returns (CAPTION . pathname)."
  (let ((path (merge-pathnames (make-pathname :name name :type "svg") directory)))
    (ensure-directories-exist path)
    (cpl:save-task-tree-svg tree path)
    (cons caption path)))

(defun variant-figures (scenario variant recording-seed seed directory)
  "The figures of VARIANT of SCENARIO, drawn into DIRECTORY: for a
transformed variant, its task tree as recorded and after each rule
application; for every variant, the kitchen at the end of its run with SEED."
  (let ((figures '())
        (tree nil))
    (unless (string= variant *original-variant*)
      (let ((run (record-original-run scenario recording-seed))
            (count 0))
        (push (save-tree-figure (cram-xform.scenarios:scenario-run-task-tree run) directory
                                "tree-0-recorded"
                                (format nil "~a: the task tree of the recorded run of the ~
                                             original plan (seed ~d)"
                                        variant (cram-xform.scenarios:scenario-run-seed run)))
              figures)
        (setf tree (transform-recorded-run
                    scenario run (variant-rules variant)
                    :on-application
                    (lambda (rule application tree)
                      (declare (ignore application))
                      (incf count)
                      (push (save-tree-figure tree directory
                                              (format nil "tree-~d-~a" count
                                                      (rule-variant-part rule))
                                              (format nil "~a: the task tree after application ~
                                                           ~d, of ~(~a~)"
                                                      variant count rule))
                            figures))))))
    (let* ((run (cram-xform.scenarios:run-scenario scenario :seed seed :task-tree tree
                                                            :pictures-directory directory))
           (end (getf (cram-xform.scenarios:scenario-run-pictures run) :end)))
      (push (cons (format nil "~a: the kitchen at the end of the run with seed ~d (~:[did not ~
                               do~;did~] its task)"
                          variant seed (completed-run-p run))
                  end)
            figures))
    (nreverse figures)))

(defun scenario-figures (scenario variants recording-seed seed directory)
  "The figures of every one of VARIANTS of SCENARIO (see `variant-figures'),
each in DIRECTORY/figures/<variant>/."
  (loop for variant in variants
        append (variant-figures scenario variant recording-seed seed
                                (merge-pathnames (format nil "figures/~a/" variant)
                                                 (output-directory directory)))))

;;; The experiment.

(define-experiment scenario-experiment (&key (scenario 1) (items 4) (variants '("original"))
                                             samples (seed 1) seeds (recording-seed 0))
  "The experiment on the thesis' scenario SCENARIO (1, 2 or 3; scenario 1 with
ITEMS items) comparing VARIANTS (variant names, see `variant-name'; the
original first when it is among them) over the seeds SEEDS, by default
SAMPLES seeds from SEED on (SAMPLES by default the thesis' number, see
`default-samples'); the transformed plans are built from the run recorded
from RECORDING-SEED on."
  (let* ((scenario-object (experiment-scenario scenario items))
         (name (scenario-experiment-name scenario items))
         (variants (let ((variants (mapcar #'string-downcase variants)))
                     (if (member *original-variant* variants :test #'string=)
                         (cons *original-variant* (remove *original-variant* variants
                                                          :test #'string=))
                         variants)))
         (seeds (or seeds (alexandria:iota (or samples (default-samples scenario items))
                                           :start seed))))
    (mapc #'variant-rules variants)
    (make-experiment
     :name name
     :description (format nil "~a: ~{~a~^ vs ~}."
                          (cram-xform.scenarios:scenario-description scenario-object) variants)
     :variants variants
     :seeds seeds
     :systems '("cram-xform/evaluation")
     :setup-seed recording-seed
     :setup-function (lambda ()
                       (build-transformed-plans name scenario-object variants recording-seed))
     :sample-function (lambda (variant seed)
                        (scenario-sample name scenario-object variant seed))
     :figures-function (lambda (directory)
                         (scenario-figures scenario-object variants recording-seed
                                           (first seeds) directory)))))
