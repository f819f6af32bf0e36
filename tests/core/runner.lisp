;;;; The runner: runs the suites and ends with the line `N passed, N failed'.

(in-package #:cram-xform.tests)

(defun result-test-name (result)
  "The name of the test RESULT, a FiveAM test result, belongs to."
  (let ((test-case (fiveam::test-case result)))
    (if test-case (fiveam::name test-case) :unknown-test)))

(defun result-failed-p (result)
  "True when RESULT records a failed check, an error or a skipped test."
  (not (typep result 'fiveam::test-passed)))

(defun count-tests (results)
  "The number of passed tests and of failed tests among RESULTS.  A test
passes when all of its checks pass; an error in a test fails it."
  (let ((failed-by-name (make-hash-table :test #'equal)))
    (dolist (result results)
      (let ((name (result-test-name result)))
        (setf (gethash name failed-by-name)
              (or (gethash name failed-by-name) (result-failed-p result)))))
    (loop for failed being the hash-values of failed-by-name
          count (not failed) into passed
          count failed into failed-count
          finally (return (values passed failed-count)))))

(defun fail-test-on-serious-condition (condition)
  "Make CONDITION, a serious condition that is not an error (such as a plan
failure no plan handled), fail the running test instead of ending the run:
FiveAM itself catches only errors."
  (unless (typep condition 'error)
    (let ((restart (find-restart 'fiveam::ignore)))
      (when restart
        (format fiveam:*test-dribble* "~&~s aborted the test: ~a~%"
                (type-of condition) condition)
        (invoke-restart restart)))))

(defun run-tests-and-report (&key (suite 'cram-xform) (stream *standard-output*))
  "Run SUITE (by default every test), explain the failures on STREAM and end
with the line `N passed, N failed'.  Returns true when nothing failed."
  (let* ((fiveam:*on-error* nil)
         (fiveam:*on-failure* nil)
         (results (handler-bind ((serious-condition #'fail-test-on-serious-condition))
                    (fiveam:run suite))))
    (fiveam:explain! results)
    (multiple-value-bind (passed failed) (count-tests results)
      (format stream "~&~d passed, ~d failed~%" passed failed)
      (zerop failed))))
