;;;; Tests of the worker protocol: messages, and a worker process answering them.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(test messages-are-prefixed-lines-that-read-back
  (let ((line (with-output-to-string (stream)
                (cram-xform.evaluation::write-message '(:run "both hands" 3) stream))))
    (is (string= (format nil "cram-xform-worker (:RUN \"both hands\" 3)~%") line))
    (is (equal '(:run "both hands" 3)
               (cram-xform.evaluation::parse-message (string-right-trim '(#\Newline) line)))))
  (is (null (cram-xform.evaluation::parse-message "; compiling file ...")))
  (is (null (cram-xform.evaluation::parse-message "cram-xform-worker #.(error \"no\")")))
  (is (null (cram-xform.evaluation::parse-message "cram-xform-worker 42"))))

(test read-message-skips-lines-that-are-no-messages
  (with-input-from-string (stream (format nil "WARNING: noise~%cram-xform-worker (:ready \"h:1\")~%"))
    (is (equal '(:ready "h:1") (cram-xform.evaluation::read-message stream)))
    (is (null (cram-xform.evaluation::read-message stream)))))

(test a-run-survives-the-trip-through-a-message
  (let* ((run (cram-xform.evaluation:make-run :experiment-name "walks" :variant "original"
                                              :seed 4 :status :failed :failure "it \"fell\""
                                              :wall-seconds 0.1d0 :metrics '(:actions 3)
                                              :worker "h:2"))
         (copy (cram-xform.evaluation::plist->run
                (second (cram-xform.evaluation::parse-message
                         (string-right-trim
                          '(#\Newline)
                          (with-output-to-string (stream)
                            (cram-xform.evaluation::write-message
                             (list :result (cram-xform.evaluation::run->plist run)) stream))))))))
    (is (equalp run copy))))

(test worker-main-answers-runs-in-this-process
  ;; The worker's loop, fed by a string: the same code a worker process runs.
  (let* ((recipe (cram-xform.evaluation:experiment-recipe (random-walk-experiment :samples 2)))
         (input (with-output-to-string (stream)
                  (cram-xform.evaluation::write-message '(:load "cram-xform/tests/evaluation") stream)
                  (cram-xform.evaluation::write-message (list :experiment recipe) stream)
                  (cram-xform.evaluation::write-message '(:run "transformed" 2) stream)
                  (cram-xform.evaluation::write-message '(:quit) stream)))
         (output (with-output-to-string (stream)
                   (let ((*step-scale* nil))
                     (with-input-from-string (input input)
                       (cram-xform.evaluation:worker-main :input input :output stream)))))
         (messages (with-input-from-string (stream output)
                     (loop for message = (cram-xform.evaluation::read-message stream)
                           while message collect message))))
    (is (= 2 (length messages)))
    (is (eq :ready (first (first messages))))
    (let ((run (cram-xform.evaluation::plist->run (second (second messages)))))
      (is (string= "transformed" (cram-xform.evaluation:run-variant run)))
      (is (= 2 (cram-xform.evaluation:run-seed run)))
      (is (eq :succeeded (cram-xform.evaluation:run-status run)))
      (is (equal (cram-xform.evaluation:run-metrics
                  (let ((*step-scale* nil))
                    (let ((experiment (random-walk-experiment :samples 2)))
                      (cram-xform.evaluation:run-setup experiment)
                      (cram-xform.evaluation:run-sample experiment "transformed" 2))))
                 (cram-xform.evaluation:run-metrics run))))))

(test worker-main-reports-an-experiment-it-cannot-build
  (let ((output (with-output-to-string (stream)
                  (with-input-from-string
                      (input (with-output-to-string (messages)
                               (cram-xform.evaluation::write-message
                                '(:experiment (no-such-experiment-constructor)) messages)))
                    (let ((*error-output* (make-broadcast-stream)))
                      (cram-xform.evaluation:worker-main :input input :output stream))))))
    (with-input-from-string (stream output)
      (let ((message (cram-xform.evaluation::read-message stream)))
        (is (eq :error (first message)))
        (is (search "NO-SUCH-EXPERIMENT-CONSTRUCTOR" (second message)))))))

(test a-worker-reports-its-runs-and-memory
  (let* ((recipe (cram-xform.evaluation:experiment-recipe (random-walk-experiment :samples 1)))
         (output (with-output-to-string (stream)
                   (with-input-from-string
                       (input (with-output-to-string (messages)
                                (dolist (message (list (list :experiment recipe)
                                                       '(:run "original" 1) '(:status)))
                                  (cram-xform.evaluation::write-message message messages))))
                     (let ((*step-scale* nil))
                       (cram-xform.evaluation:worker-main :input input :output stream)))))
         (status (with-input-from-string (stream output)
                   (loop for message = (cram-xform.evaluation::read-message stream)
                         while message
                         when (eq :status (first message)) return (rest message)))))
    (is (= 1 (getf status :runs)))
    (is (< 10 (getf status :resident-mb)))
    (is (< 1 (getf status :heap-mb) (getf status :resident-mb)))))
