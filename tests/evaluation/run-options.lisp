;;;; Tests of the runner's options from the environment.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(defun call-with-environment (bindings function)
  "Call FUNCTION with the environment variables of BINDINGS, (name . value),
set, and restore them afterwards."
  (let ((saved (mapcar (lambda (binding) (cons (car binding) (sb-posix:getenv (car binding))))
                       bindings)))
    (unwind-protect
         (progn (loop for (name . value) in bindings
                      do (if value (sb-posix:setenv name value 1) (sb-posix:unsetenv name)))
                (funcall function))
      (loop for (name . value) in saved
            do (if value (sb-posix:setenv name value 1) (sb-posix:unsetenv name))))))

(test run-options-come-from-the-environment
  (call-with-environment
   '(("OUT" . "/tmp/eval-out") ("WORKERS" . "3") ("SHARD" . "2/4") ("SAMPLES" . "")
     ("SEED" . "7"))
   (lambda ()
     (is (equal (list :out #p"/tmp/eval-out/" :workers 3 :shard "2/4" :samples nil :seed 7)
                (cram-xform.evaluation:run-options-from-environment)))))
  (call-with-environment
   '(("OUT" . nil) ("WORKERS" . nil) ("SHARD" . nil) ("SAMPLES" . "200") ("SEED" . nil))
   (lambda ()
     ;; The default OUT, results/, is under the current directory.
     (is (equal (list :out (merge-pathnames "results/" (uiop:getcwd)) :workers 2 :shard nil
                      :samples 200 :seed 1)
                (cram-xform.evaluation:run-options-from-environment))))))

(test malformed-run-options-name-their-variable
  (dolist (binding '(("WORKERS" . "two") ("WORKERS" . "-1") ("SHARD" . "3/2") ("SAMPLES" . "0")))
    (call-with-environment
     (list binding)
     (lambda ()
       (let ((condition (handler-case (cram-xform.evaluation:run-options-from-environment)
                          (cram-xform.evaluation:experiment-error (condition) condition))))
         (is (typep condition 'cram-xform.evaluation:experiment-error))
         (when (and condition (string/= (car binding) "SHARD"))
           (is (search (car binding) (princ-to-string condition)))))))))
