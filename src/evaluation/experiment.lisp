;;;; Experiments: what the runner runs -- variants, seeds, and the function that projects one sample.
;;;;
;;;; An experiment compares variants of a plan (the first variant is the
;;;; baseline, usually "original") over a list of seeds.  Its sample function
;;;; is called as (funcall sample-function variant seed) with `*random-state*'
;;;; bound to a state made from SEED alone, so the same seed gives the same run
;;;; whichever variant, worker or machine runs it (the variants of one seed
;;;; share their chances, which sharpens the comparison).  It returns the run's
;;;; metrics as a property list; the report knows these keys:
;;;;
;;;;   :navigation-distance  metres the base travelled      (nav_dist)
;;;;   :gripper-distance     metres the tool frames moved   (grip_dist)
;;;;   :total-distance       the two added                  (total_dist)
;;;;   :actions              action designators performed   (actions)
;;;;   :error                true when a fetch or delivery failed (error)
;;;;   :duration             projected seconds              (duration)
;;;;   :container-work       door radians plus drawer metres (container_work)
;;;;
;;;; Any other keyword is stored too.  Values are reals or booleans (stored as
;;;; 1 and 0).  A string returned as a second value is stored as the run's
;;;; failure note (what went wrong in an error run; the report counts them).
;;;; A sample function that signals an error gives a run with status
;;;; "failed" and the condition's message, which counts as an error run.
;;;;
;;;; The runner's workers are fresh SBCL processes: each rebuilds the
;;;; experiment from its recipe, (constructor-name . arguments), after loading
;;;; the experiment's systems.  `define-experiment' records the recipe, so an
;;;; experiment is defined like this:
;;;;
;;;;   (define-experiment scenario-experiment (&key (scenario 1) (samples 200) (seed 1))
;;;;     "The scenario SCENARIO, original against both-hands."
;;;;     (make-experiment :name (format nil "scenario-~d" scenario)
;;;;                      :variants '("original" "both-hands")
;;;;                      :seeds (alexandria:iota samples :start seed)
;;;;                      :systems '("cram-xform/scenarios")
;;;;                      :setup-function (lambda () (prepare-the-transformed-plan))
;;;;                      :sample-function #'project-one-sample))
;;;;
;;;; and (scenario-experiment :scenario 2 :samples 50) is an experiment that
;;;; workers can rebuild.  The setup function runs once in every process that
;;;; runs samples, before the first, with `*random-state*' seeded from the
;;;; experiment's setup seed, so that all workers prepare the same plans.

(in-package #:cram-xform.evaluation)

(define-condition experiment-error (simple-error)
  ()
  (:documentation "Signalled when an experiment description is malformed or
cannot be run as asked; the message names the experiment and the problem."))

(defun experiment-error (control &rest arguments)
  "Signal an `experiment-error' whose message is CONTROL formatted with ARGUMENTS."
  (error 'experiment-error :format-control control :format-arguments arguments))

(defstruct (experiment (:constructor %make-experiment)
                       (:copier nil))
  "An experiment: NAME (a string naming what is measured, the key of its runs
in the store), VARIANTS (strings, the first the baseline), SEEDS (distinct
non-negative integers), SAMPLE-FUNCTION (variant seed -> metrics plist),
SETUP-FUNCTION (no arguments, or NIL), SETUP-SEED, SYSTEMS (the ASDF systems a
worker loads before rebuilding it), FIGURES-FUNCTION (draws the report's extra
figures, or NIL), RECIPE (how a worker rebuilds it, set by
`define-experiment') and DESCRIPTION."
  (name "" :type string :read-only t)
  (variants '() :type list :read-only t)
  (seeds '() :type list :read-only t)
  (sample-function nil :read-only t)
  (setup-function nil :read-only t)
  (setup-seed 0 :type (integer 0) :read-only t)
  (systems '() :type list :read-only t)
  (figures-function nil :read-only t)
  (recipe nil :type list)
  (description "" :type string :read-only t))

;; The functions defstruct made, documented like every exported function.
(setf (documentation 'experiment-p 'function)
      "True when OBJECT is an experiment."
      (documentation 'experiment-name 'function)
      "The name of the experiment EXPERIMENT, the key of its runs in the store."
      (documentation 'experiment-variants 'function)
      "The variants (strings) of EXPERIMENT, the baseline first."
      (documentation 'experiment-seeds 'function)
      "The seeds of EXPERIMENT, in the order they are run."
      (documentation 'experiment-sample-function 'function)
      "The function (variant seed -> metrics plist) of EXPERIMENT."
      (documentation 'experiment-setup-function 'function)
      "The function run once per process before the samples of EXPERIMENT, or NIL."
      (documentation 'experiment-setup-seed 'function)
      "The seed of the random state EXPERIMENT's setup function runs with."
      (documentation 'experiment-systems 'function)
      "The ASDF systems a worker loads before rebuilding EXPERIMENT."
      (documentation 'experiment-figures-function 'function)
      "The function that draws the extra figures of EXPERIMENT's report, or NIL."
      (documentation 'experiment-recipe 'function)
      "(constructor . arguments) that rebuilds EXPERIMENT, or NIL (see define-experiment)."
      (documentation 'experiment-description 'function)
      "A sentence saying what EXPERIMENT compares.")

(defmethod print-object ((experiment experiment) stream)
  (print-unreadable-object (experiment stream :type t)
    (format stream "~a: ~{~a~^ vs ~}, ~d seed~:p" (experiment-name experiment)
            (experiment-variants experiment) (length (experiment-seeds experiment)))))

(defun make-experiment (&key name variants seeds sample-function setup-function
                             (setup-seed 0) systems figures-function (description ""))
  "An experiment named NAME (a non-empty string without `/') comparing
VARIANTS (distinct strings, the first the baseline) over SEEDS (distinct
non-negative integers), each sample by SAMPLE-FUNCTION, a function designator
called with a variant and a seed that returns the metrics plist.
SETUP-FUNCTION, when given, runs once per process before its first sample, with
`*random-state*' seeded from SETUP-SEED.  SYSTEMS are the ASDF systems (names)
a worker process loads so that the functions exist there.  FIGURES-FUNCTION,
when given, is called by the report, in the runner's process, with the
report's directory, and returns the figures it drew there as a list of
(caption . pathname), which report.md shows (the task trees before and after
a rule, the kitchen at the end of a run).  See the file's header for the
metrics and for `define-experiment'."
  (flet ((check (valid-p control &rest arguments)
           (unless valid-p
             (apply #'experiment-error
                    (concatenate 'string "make-experiment~@[ ~a~]: " control)
                    name arguments))))
    (check (and (stringp name) (plusp (length name)) (not (find #\/ name)))
           "the name ~s is not a non-empty string without `/'." name)
    (check (and (alexandria:proper-list-p variants) variants (every #'stringp variants)
                (= (length variants) (length (remove-duplicates variants :test #'string=))))
           "the variants ~s are not a non-empty list of distinct strings." variants)
    (check (and (alexandria:proper-list-p seeds)
                (every (lambda (seed) (typep seed '(integer 0))) seeds)
                (= (length seeds) (length (remove-duplicates seeds))))
           "the seeds ~s are not a list of distinct non-negative integers." seeds)
    (check (or (functionp sample-function)
               (and sample-function (symbolp sample-function)))
           "the sample function ~s is no function designator." sample-function)
    (check (or (null setup-function) (functionp setup-function) (symbolp setup-function))
           "the setup function ~s is no function designator." setup-function)
    (check (or (null figures-function) (functionp figures-function) (symbolp figures-function))
           "the figures function ~s is no function designator." figures-function)
    (check (typep setup-seed '(integer 0)) "the setup seed ~s is no non-negative integer."
           setup-seed)
    (check (and (alexandria:proper-list-p systems) (every #'stringp systems))
           "the systems ~s are not a list of system names." systems)
    (check (stringp description) "the description ~s is no string." description))
  (%make-experiment :name name :variants (copy-list variants) :seeds (copy-list seeds)
                    :sample-function sample-function :setup-function setup-function
                    :setup-seed setup-seed :systems (copy-list systems)
                    :figures-function figures-function
                    :description description))

(defmacro define-experiment (name lambda-list &body body)
  "Define NAME as a function of LAMBDA-LIST whose BODY returns an experiment (from
`make-experiment'), and record in that experiment the recipe (NAME . arguments)
by which a worker process rebuilds it.  The arguments must print readably
(numbers, strings, symbols and lists of them)."
  (multiple-value-bind (forms declarations documentation)
      (alexandria:parse-body body :documentation t)
    (alexandria:with-gensyms (arguments experiment)
      `(defun ,name (&rest ,arguments)
         ,@(when documentation (list documentation))
         (let ((,experiment (destructuring-bind ,lambda-list ,arguments
                              ,@declarations
                              ,@forms)))
           (unless (experiment-p ,experiment)
             (experiment-error "define-experiment ~s: the body returned ~s, no experiment."
                               ',name ,experiment))
           (setf (experiment-recipe ,experiment) (cons ',name ,arguments))
           ,experiment)))))

(defun parse-shard (shard)
  "The shard SHARD, a string `k/n' (1 <= k <= n), as the two values k and n;
NIL or an empty string is the whole experiment, 1/1."
  (if (or (null shard) (and (stringp shard) (zerop (length shard))))
      (values 1 1)
      (let* ((slash (and (stringp shard) (position #\/ shard)))
             (index (and slash (parse-integer shard :end slash :junk-allowed t)))
             (count (and slash (parse-integer shard :start (1+ slash) :junk-allowed t))))
        (unless (and index count (<= 1 index count)
                     (string= shard (format nil "~d/~d" index count)))
          (experiment-error "The shard ~s is not of the form k/n with 1 <= k <= n." shard))
        (values index count))))

(defun shard-seeds (seeds shard)
  "The seeds of the list SEEDS that the shard SHARD (`k/n', see `parse-shard')
runs: those at the positions k-1, k-1+n, k-1+2n, ..., so that the n shards
split SEEDS between them and together run each seed once."
  (multiple-value-bind (index count) (parse-shard shard)
    (loop for seed in seeds
          for position from 0
          when (= (mod position count) (1- index))
            collect seed)))

(defun experiment-samples (experiment &key shard)
  "The (variant seed) pairs of EXPERIMENT that the shard SHARD runs, seed by
seed and within a seed in the order of the variants, so that a partial run has
as many samples of each variant."
  (loop for seed in (shard-seeds (experiment-seeds experiment) shard)
        nconc (loop for variant in (experiment-variants experiment)
                    collect (list variant seed))))
