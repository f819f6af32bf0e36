;;;; The benchmark harness: defining benchmarks, timing them and printing figures.

(defpackage #:cram-xform.bench
  (:use #:cl)
  (:export #:define-benchmark
           #:run-benchmarks
           #:figure
           #:operations-per-second
           #:seconds-of
           #:resident-memory-mb
           #:heap-used-mb
           #:call-with-temporary-directory
           #:run-swi-prolog-program))

(in-package #:cram-xform.bench)

(defvar *benchmarks* '()
  "The benchmarks, as (layer name . function), in the order they were defined.")

(defmacro define-benchmark (name (&key layer) &body body)
  "Define the benchmark NAME of LAYER (a keyword); BODY prints its figures
with `figure'."
  `(progn
     (setf *benchmarks*
           (append (remove ',name *benchmarks* :key #'second)
                   (list (list ,layer ',name (lambda () ,@body)))))
     ',name))

(defun run-benchmarks (&key layer (stream *standard-output*))
  "Run every benchmark, or only those of LAYER, printing a heading for each."
  (loop for (benchmark-layer name function) in *benchmarks*
        when (or (null layer) (string-equal layer benchmark-layer))
          do (format stream "~&~%== ~(~a: ~a~) ==~%" benchmark-layer name)
             (finish-output stream)
             (funcall function)
             (finish-output stream)))

(defun figure (label value &optional (unit "") goal)
  "Print one figure: LABEL, VALUE in UNIT, and the GOAL it is measured against."
  (format t "~&  ~55a ~14@a ~a~@[   (goal: ~a)~]~%"
          label
          (typecase value
            (integer (format nil "~:d" value))
            (real (format nil "~,3f" value))
            (t (princ-to-string value)))
          unit goal)
  (finish-output))

(defun seconds-of (thunk)
  "The wall-clock seconds one call of THUNK takes."
  (let ((start (get-internal-real-time)))
    (funcall thunk)
    (/ (- (get-internal-real-time) start) internal-time-units-per-second 1d0)))

(defun operations-per-second (thunk &key (operations-per-call 1) (minimum-seconds 1d0))
  "Call THUNK repeatedly for at least MINIMUM-SECONDS and return how many
operations per second it did, each call counting OPERATIONS-PER-CALL."
  (funcall thunk)
  (loop with start = (get-internal-real-time)
        for calls from 1
        do (funcall thunk)
           (let ((elapsed (/ (- (get-internal-real-time) start)
                             internal-time-units-per-second 1d0)))
             (when (>= elapsed minimum-seconds)
               (return (/ (* calls operations-per-call) elapsed))))))

(defun resident-memory-mb ()
  "The process's resident memory in MB, from /proc/self/status."
  (with-open-file (status "/proc/self/status")
    (loop for line = (read-line status nil)
          while line
          when (and (> (length line) 6) (string= "VmRSS:" line :end2 6))
            do (return (/ (parse-integer line :start 6 :junk-allowed t) 1024d0)))))

(defun heap-used-mb ()
  "The Lisp heap in use, in MB."
  (/ (sb-kernel:dynamic-usage) 1048576d0))

(defun call-with-temporary-directory (function)
  "Call FUNCTION with a fresh directory, deleted afterwards."
  (let ((directory (uiop:ensure-directory-pathname
                    (format nil "~acram-xform-bench-~36r/" (uiop:temporary-directory)
                            (random (expt 36 8) (make-random-state t))))))
    (ensure-directories-exist directory)
    (unwind-protect (funcall function directory)
      (uiop:delete-directory-tree directory :validate t :if-does-not-exist :ignore))))

(defun run-swi-prolog-program (program arguments)
  "Run the SWI-Prolog PROGRAM (a pathname) with ARGUMENTS (strings); what it
printed, a line (label number...) each, as an alist (label . numbers), or
NIL (saying why) when swipl is missing or fails."
  (multiple-value-bind (output error-output status)
      (uiop:run-program (list* "swipl" (namestring program) arguments)
                        :output :string :error-output :string :ignore-error-status t)
    (if (zerop status)
        (with-input-from-string (in output)
          (loop for line = (read-line in nil)
                while line
                collect (let ((words (uiop:split-string line))
                              (*read-default-float-format* 'double-float))
                          (cons (first words) (mapcar #'read-from-string (rest words))))))
        (progn (format t "~&  swipl failed: ~a~%" error-output) nil))))
