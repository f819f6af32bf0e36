;;;; Worker processes: a fresh SBCL that runs samples on request, and the parent's handle on one.
;;;;
;;;; The protocol.  A worker is `sbcl' started with tools/setup.lisp, the
;;;; libraries and this system loaded, running `worker-main'.  Every message is
;;;; one line: the prefix "cram-xform-worker " and one Lisp form printed with
;;;; standard syntax (read back with *read-eval* off).  Other lines on the
;;;; worker's stdout are not messages and are ignored, so a library that prints
;;;; while loading cannot confuse the parent.
;;;;
;;;;   parent -> worker                        worker -> parent
;;;;   (:load "system" ...)
;;;;   (:experiment (constructor . args))      (:ready "host:pid")  or  (:error "why")
;;;;   (:run "variant" seed)                   (:result (:variant ... :metrics ...))
;;;;   (:run ...) ...                          ...
;;;;   (:status)                               (:status :runs n :resident-mb r :heap-mb h)
;;;;   (:quit) or end of file                  (exits)
;;;;
;;;; The worker loads the systems before it reads the experiment message, so
;;;; that the constructor's symbol can be read; it rebuilds the experiment from
;;;; its recipe and runs its setup once, then answers each :run with a :result
;;;; carrying the whole `run'.  It writes nothing to the store: the parent
;;;; alone does, the moment a result arrives.  So a worker that is killed or
;;;; crashes loses only the run it was doing, which the parent runs again;
;;;; everything the sample function prints goes to the worker's log
;;;; (OUT/logs/worker-N.log), which is its stderr.  When the parent dies, the
;;;; worker reads end of file (or fails to write) and exits.

(in-package #:cram-xform.evaluation)

(defparameter *message-prefix* "cram-xform-worker "
  "The prefix that marks a line between the runner and a worker as a message.")

(defun write-message (message stream)
  "Write MESSAGE, a list, to STREAM as one protocol line, and flush it."
  (with-standard-io-syntax
    (let ((*print-readably* t)
          (*print-pretty* nil))
      (write-string *message-prefix* stream)
      (prin1 message stream)))
  (terpri stream)
  (finish-output stream))

(defun parse-message (line)
  "The message of LINE, a protocol line, or NIL when LINE is not one."
  (let ((prefix-length (length *message-prefix*)))
    (when (and (> (length line) prefix-length)
               (string= *message-prefix* line :end2 prefix-length))
      (with-standard-io-syntax
        (let ((*read-eval* nil))
          (handler-case (let ((message (read-from-string line t nil :start prefix-length)))
                          (when (consp message) message))
            (error () nil)))))))

(defun read-message (stream)
  "The next message on STREAM, skipping lines that are not messages; NIL at end of file."
  (loop for line = (read-line stream nil)
        while line
        do (alexandria:when-let ((message (parse-message line)))
             (return message))))

(defun run->plist (run)
  "RUN as a property list of readable values, for a :result message."
  (list :experiment (run-experiment-name run) :variant (run-variant run) :seed (run-seed run)
        :status (run-status run) :failure (run-failure run)
        :wall-seconds (run-wall-seconds run) :metrics (run-metrics run)
        :worker (run-worker run)))

(defun plist->run (plist)
  "The run a :result message's PLIST describes."
  (destructuring-bind (&key (experiment "") (variant "") (seed 0) (status :crashed) failure
                         (wall-seconds 0) metrics (worker ""))
      plist
    (make-run :experiment-name experiment :variant variant :seed seed :status status
              :failure failure :wall-seconds (float wall-seconds 1d0) :metrics metrics
              :worker worker)))

;;; The worker's side.

(defun rebuild-experiment (recipe)
  "The experiment RECIPE, (constructor . arguments), builds."
  (unless (and (consp recipe) (symbolp (first recipe)) (fboundp (first recipe)))
    (error "The experiment recipe ~s does not start with a defined function." recipe))
  (let ((experiment (apply (first recipe) (rest recipe))))
    (unless (experiment-p experiment)
      (error "The experiment recipe ~s built ~s, no experiment." recipe experiment))
    experiment))

(defun process-memory ()
  "This process's memory after a full garbage collection, as two values in MB:
resident (VmRSS of /proc/self/status) and the Lisp heap in use."
  (sb-ext:gc :full t)
  (values (with-open-file (status "/proc/self/status")
            (loop for line = (read-line status nil)
                  while line
                  when (alexandria:starts-with-subseq "VmRSS:" line)
                    do (return (/ (parse-integer line :start 6 :junk-allowed t) 1024d0))))
          (/ (sb-kernel:dynamic-usage) 1048576d0)))

(defun worker-main (&key (input *standard-input*) (output *standard-output*))
  "The body of a worker process: answer the runner's messages on INPUT with
messages on OUTPUT until (:quit) or end of file (see the protocol above).
Everything else the process prints goes to `*error-output*'."
  (let ((*standard-output* *error-output*)
        ;; A sample that reads its standard input must not eat the runner's messages.
        (*standard-input* (make-concatenated-stream))
        (experiment nil)
        (runs 0))
    (handler-case
        (loop for message = (read-message input)
              do (case (first message)
                   ((nil :quit) (return))
                   (:load
                    (let ((*compile-verbose* nil) (*compile-print* nil))
                      (asdf:load-systems* (rest message))))
                   (:experiment
                    (setf experiment (rebuild-experiment (second message)))
                    (run-setup experiment)
                    (write-message (list :ready (process-name)) output))
                   (:run
                    (destructuring-bind (variant seed) (rest message)
                      (unless experiment
                        (error "Asked to run ~a ~d before an experiment was given." variant seed))
                      (write-message (list :result (run->plist (run-sample experiment variant seed)))
                                     output)
                      (incf runs)))
                   (:status
                    (multiple-value-bind (resident heap) (process-memory)
                      (write-message (list :status :runs runs :resident-mb resident :heap-mb heap)
                                     output)))
                   (t (error "The message ~s is none the worker knows." message))))
      (stream-error ()
        ;; The parent is gone: nobody is left to tell.
        nil)
      (error (condition)
        (format *error-output* "~&Worker error: ~a~%" (condition-message condition))
        (handler-case (write-message (list :error (condition-message condition)) output)
          (stream-error () nil))))
    (finish-output *error-output*)))

;;; The parent's side.

(define-condition worker-died (error)
  ((worker :initarg :worker :reader worker-died-worker)
   (reason :initarg :reason :reader worker-died-reason))
  (:report (lambda (condition stream)
             (format stream "The worker process ~a died: ~a"
                     (worker-died-worker condition) (worker-died-reason condition))))
  (:documentation "Signalled on the runner's side when a worker process stops
answering: it exited, was killed, or its pipe broke."))

(define-condition worker-start-error (error)
  ((log :initarg :log :reader worker-start-error-log)
   (reason :initarg :reason :reader worker-start-error-reason))
  (:report (lambda (condition stream)
             (format stream "A worker process could not start the experiment: ~a~%~
                             (its log is ~a)"
                     (worker-start-error-reason condition)
                     (worker-start-error-log condition))))
  (:documentation "Signalled when a worker process fails to load the
experiment's systems, rebuild the experiment or run its setup."))

(defstruct (worker (:constructor %make-worker (process log-path))
                   (:copier nil))
  "The runner's handle on one worker process: its PROCESS (uiop process info),
its LOG-PATH, and its NAME (host:pid) once it is ready."
  (process nil :read-only t)
  (log-path nil :read-only t)
  (name nil))

(defmethod print-object ((worker worker) stream)
  (print-unreadable-object (worker stream :type t)
    (format stream "~a" (or (worker-name worker) "starting"))))

(defun worker-pid (worker)
  "The process id of WORKER's process."
  (uiop:process-info-pid (worker-process worker)))

(defun worker-command ()
  "The command line of a worker process: this SBCL, with this heap size, loading
tools/setup.lisp, the libraries and this system, then running `worker-main'."
  (list (uiop:native-namestring sb-ext:*runtime-pathname*)
        "--core" (uiop:native-namestring sb-ext:*core-pathname*)
        "--dynamic-space-size"
        (princ-to-string (floor (sb-ext:dynamic-space-size) (* 1024 1024)))
        "--noinform" "--non-interactive" "--no-sysinit" "--no-userinit"
        "--load" (uiop:native-namestring
                  (asdf:system-relative-pathname "cram-xform/evaluation" "tools/setup.lisp"))
        "--eval" "(cl-user::load-dependencies)"
        "--eval" "(let ((*compile-verbose* nil)) (asdf:load-system \"cram-xform/evaluation\"))"
        "--eval" "(cram-xform.evaluation::worker-main)"))

(defun send-to-worker (worker message)
  "Send MESSAGE to WORKER; `worker-died' when its pipe is broken."
  (handler-case (write-message message (uiop:process-info-input (worker-process worker)))
    (error (condition)
      (error 'worker-died :worker worker :reason (condition-message condition)))))

(defun receive-from-worker (worker)
  "The next message from WORKER; `worker-died' when it has exited or its pipe broke."
  (let ((message (handler-case (read-message (uiop:process-info-output (worker-process worker)))
                   (error (condition)
                     (error 'worker-died :worker worker :reason (condition-message condition))))))
    (or message
        (error 'worker-died :worker worker
                            :reason (format nil "its output ended~@[ (exit code ~a)~]"
                                            (ignore-errors
                                             (uiop:wait-process (worker-process worker))))))))

(defun start-worker (experiment log-path)
  "Start a worker process for EXPERIMENT, whose stderr is appended to LOG-PATH,
and return it once it has rebuilt the experiment and run its setup; a
`worker-start-error' when it cannot."
  (unless (experiment-recipe experiment)
    (experiment-error "The experiment ~a has no recipe, so worker processes cannot rebuild ~
                       it: define it with define-experiment, or run it with 0 workers."
                      (experiment-name experiment)))
  (ensure-directories-exist log-path)
  ;; A heading in the log, which also creates it: the process appends to it.
  (with-open-file (log log-path :direction :output :if-exists :append
                                :if-does-not-exist :create)
    (multiple-value-bind (second minute hour day month year) (get-decoded-time)
      (format log "~&;;;; ~d-~2,'0d-~2,'0d ~2,'0d:~2,'0d:~2,'0d: a worker for ~a starts~%"
              year month day hour minute second (experiment-name experiment))))
  (let* ((process (uiop:launch-program (worker-command)
                                       :input :stream :output :stream
                                       :error-output log-path :if-error-output-exists :append
                                       :external-format :utf-8))
         (worker (%make-worker process log-path)))
    (handler-case
        (progn
          (send-to-worker worker (cons :load (experiment-systems experiment)))
          (send-to-worker worker (list :experiment (experiment-recipe experiment)))
          (let ((answer (receive-from-worker worker)))
            (case (first answer)
              (:ready (setf (worker-name worker) (second answer)) worker)
              (:error (error (second answer)))
              (t (error "The worker answered ~s instead of being ready." answer)))))
      (error (condition)
        (stop-worker worker)
        (error 'worker-start-error :log log-path :reason (condition-message condition))))))

(defun worker-run (worker variant seed)
  "Have WORKER run the sample of VARIANT for SEED and return the `run';
`worker-died' when it dies first."
  (send-to-worker worker (list :run variant seed))
  (let ((answer (receive-from-worker worker)))
    (case (first answer)
      (:result (plist->run (second answer)))
      (:error (error 'worker-died :worker worker :reason (second answer)))
      (t (error 'worker-died :worker worker
                             :reason (format nil "it answered ~s to a run" answer))))))

(defun worker-status (worker)
  "The property list (:runs :resident-mb :heap-mb) WORKER reports: how many
samples it ran and its memory after a full garbage collection."
  (send-to-worker worker '(:status))
  (let ((answer (receive-from-worker worker)))
    (unless (eq (first answer) :status)
      (error 'worker-died :worker worker
                          :reason (format nil "it answered ~s to a status request" answer)))
    (rest answer)))

(defun stop-worker (worker)
  "Tell WORKER to quit and wait for its process to end; kill it when it cannot be told."
  (let ((process (worker-process worker)))
    (handler-case
        (progn (write-message '(:quit) (uiop:process-info-input process))
               (close (uiop:process-info-input process)))
      (error ()
        (when (uiop:process-alive-p process)
          (uiop:terminate-process process :urgent t))))
    (ignore-errors (uiop:wait-process process))
    (ignore-errors (close (uiop:process-info-output process)))
    (ignore-errors (uiop:close-streams process))
    nil))
