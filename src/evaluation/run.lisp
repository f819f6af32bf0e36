;;;; Runs: the record of one sample of one variant for one seed, and how a sample is run.

(in-package #:cram-xform.evaluation)

(defstruct (run (:constructor make-run (&key experiment-name variant seed status failure
                                             wall-seconds metrics worker))
                (:copier nil))
  "One finished sample: EXPERIMENT-NAME, VARIANT (strings) and SEED identify it;
STATUS is :succeeded, :failed (the sample function signalled FAILURE, a
message) or :crashed (the worker process died while running it, FAILURE says
how); a :succeeded run may have a FAILURE too, the note its sample function
gave on what went wrong in it (why it is an error run); METRICS is a property
list of keywords and reals; WALL-SECONDS the wall time it took; WORKER names
the process (host:pid)."
  (experiment-name "" :type string :read-only t)
  (variant "" :type string :read-only t)
  (seed 0 :type (integer 0) :read-only t)
  (status :succeeded :type (member :succeeded :failed :crashed) :read-only t)
  (failure nil :type (or null string) :read-only t)
  (wall-seconds 0d0 :type double-float :read-only t)
  (metrics '() :type list :read-only t)
  (worker "" :type string :read-only t))

;; The functions defstruct made, documented like every exported function.
(setf (documentation 'make-run 'function)
      "A run from the keywords EXPERIMENT-NAME, VARIANT, SEED, STATUS, FAILURE,
WALL-SECONDS, METRICS and WORKER (see the structure run)."
      (documentation 'run-p 'function)
      "True when OBJECT is a run."
      (documentation 'run-experiment-name 'function)
      "The name of the experiment RUN belongs to."
      (documentation 'run-variant 'function)
      "The variant RUN ran."
      (documentation 'run-seed 'function)
      "The seed RUN ran with."
      (documentation 'run-status 'function)
      "How RUN ended: :succeeded, :failed or :crashed."
      (documentation 'run-failure 'function)
      "The message of what went wrong in RUN, or NIL."
      (documentation 'run-wall-seconds 'function)
      "The wall-clock seconds RUN took."
      (documentation 'run-metrics 'function)
      "The metrics of RUN, a property list of keywords and reals."
      (documentation 'run-worker 'function)
      "The process (host:pid) that ran RUN.")

(defmethod print-object ((run run) stream)
  (print-unreadable-object (run stream :type t)
    (format stream "~a ~a seed ~d ~(~a~)" (run-experiment-name run) (run-variant run)
            (run-seed run) (run-status run))))

(defun run-metric (run metric)
  "The value of the metric METRIC (a keyword) of RUN, or NIL when it has none."
  (getf (run-metrics run) metric))

(defun error-run-p (run)
  "True when RUN is one the thesis leaves out of the statistics: it did not
finish normally, or its :error metric is set."
  (or (not (eq (run-status run) :succeeded))
      (let ((error (run-metric run :error)))
        (and error (/= error 0)))))

(defun process-name ()
  "This process, as host:pid."
  (format nil "~a:~d" (machine-instance) (sb-posix:getpid)))

(defun normalize-metrics (metrics)
  "METRICS, a property list from a sample function, with booleans as 1 and 0 and
the reals as they are; a `simple-error' saying what is wrong otherwise."
  (unless (and (alexandria:proper-list-p metrics) (evenp (length metrics)))
    (error "The sample function returned ~s, not a property list of metrics." metrics))
  (loop for (key value) on metrics by #'cddr
        unless (keywordp key)
          do (error "The metric name ~s is not a keyword (in ~s)." key metrics)
        when (member key seen)
          do (error "The metric ~s appears twice (in ~s)." key metrics)
        collect key into seen
        collect key
        collect (cond ((eq value t) 1)
                      ((null value) 0)
                      ((realp value) (if (integerp value) value (float value 1d0)))
                      (t (error "The metric ~s has the value ~s, not a real or a boolean."
                                key value)))))

(defun condition-message (condition)
  "The message of CONDITION as a string, or a note that it could not be printed."
  (handler-case (princ-to-string condition)
    (error () (format nil "a condition of type ~s that cannot be printed"
                      (type-of condition)))))

(defun call-with-seeded-random-state (seed function)
  "Call FUNCTION with `*random-state*' bound to a fresh state made from SEED alone."
  (let ((*random-state* (sb-ext:seed-random-state seed)))
    (funcall function)))

(defun run-setup (experiment)
  "Run the setup function of EXPERIMENT, if it has one, with the random state of
its setup seed."
  (alexandria:when-let ((setup (experiment-setup-function experiment)))
    (call-with-seeded-random-state (experiment-setup-seed experiment) setup)))

(defun wall-clock-seconds ()
  "The wall-clock time in seconds, to the microsecond (the internal real time
of SBCL advances in steps of milliseconds)."
  (multiple-value-bind (seconds microseconds) (sb-ext:get-time-of-day)
    (+ seconds (/ microseconds 1000000d0))))

(defun run-sample (experiment variant seed)
  "Run the sample of VARIANT for SEED of EXPERIMENT in this process and return
its `run'.  The sample function runs with `*random-state*' made from SEED; an
error it signals, or metrics that are not a property list of reals and
booleans, make a :failed run whose failure is the message.  A string the
sample function returns as its second value is the run's failure, a note on
what went wrong in a run that finished."
  (let ((start (wall-clock-seconds))
        (status :succeeded)
        (failure nil)
        (metrics '()))
    (handler-case
        (multiple-value-bind (sample-metrics note)
            (call-with-seeded-random-state
             seed (lambda () (funcall (experiment-sample-function experiment) variant seed)))
          (setf metrics (normalize-metrics sample-metrics)
                failure (and (stringp note) note)))
      ;; Stack exhaustion is a storage-condition, not an error; an interrupt is
      ;; neither and still stops the run.
      ((or error storage-condition) (condition)
        (setf status :failed
              failure (condition-message condition)
              metrics '())))
    (make-run :experiment-name (experiment-name experiment) :variant variant :seed seed
              :status status :failure failure :metrics metrics :worker (process-name)
              :wall-seconds (- (wall-clock-seconds) start))))
