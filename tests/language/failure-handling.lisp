;;;; Tests of with-failure-handling, retry, with-retry-counters and do-retry.

(in-package #:cram-xform.language.tests)

(in-suite language)

(cpl:def-top-level-cram-function detect-with-retries (retries)
  (cpl:with-retry-counters ((attempts retries))
    (cpl:with-failure-handling
        ((common-fail:object-not-found (failure)
           (declare (ignore failure))
           (cpl:do-retry attempts
             (cpl:retry))))
      (exe:perform (action :detecting :cup)))))

(test retry-counters-stop-after-n-retries-and-the-failure-propagates
  (fresh-tree 'detect-with-retries)
  (with-performing (:failing (failing-on :cup 'common-fail:object-not-found))
    (signals common-fail:object-not-found (detect-with-retries 2))
    (is (= 3 (length (performed)))))
  (let* ((top (top-level-node 'detect-with-retries))
         (goals (cpl:task-tree-node-children top)))
    (is (equal '(1 2 3) (mapcar #'cpl:task-tree-node-call-number goals)))
    (is (every (lambda (goal) (eq :failed (cpl:task-tree-node-status goal))) goals))
    (is (eq :failed (cpl:task-tree-node-status top)))
    (is (typep (cpl:task-tree-node-failure top) 'common-fail:object-not-found))
    (is (eq :failed (cpl:task-tree-node-status (cpl:get-top-level-task-tree 'detect-with-retries))))))

(test a-retry-that-succeeds-ends-the-handling
  (fresh-tree 'detect-with-retries)
  (let ((tries 0))
    (with-performing (:failing (lambda (action)
                                 (declare (ignore action))
                                 (and (< (incf tries) 3) 'common-fail:object-not-found)))
      (is (eq :cup (detect-with-retries 5)))
      (is (= 3 (length (performed))))))
  (is (equal '(:failed :failed :succeeded)
             (mapcar #'cpl:task-tree-node-status
                     (cpl:task-tree-node-children (top-level-node 'detect-with-retries))))))

(test get-counter-and-reset-counter-read-and-restore-the-retries-left
  (let ((seen '()))
    (cpl:with-retry-counters ((attempts 2))
      (push (cpl:get-counter attempts) seen)
      (cpl:do-retry attempts (push :retried seen))
      (push (cpl:get-counter attempts) seen)
      (cpl:do-retry attempts (push :retried seen))
      (is (null (cpl:do-retry attempts (push :not-retried seen))))
      (cpl:reset-counter attempts)
      (push (cpl:get-counter attempts) seen))
    (is (equal '(2 :retried 1 :retried 2) (reverse seen)))))

(cpl:def-top-level-cram-function nested-handlers (log)
  (cpl:with-failure-handling
      ((cpl:plan-failure (failure)
         (push (list :outer (type-of failure)) (car log))
         (return :handled-outside)))
    (cpl:with-failure-handling
        ((common-fail:perception-failure (failure)
           (push (list :inner (type-of failure)) (car log))))
      (exe:perform (action :detecting :cup)))))

(test nested-failure-handling-sees-the-inner-failure-first
  (fresh-tree 'nested-handlers)
  (let ((log (list '())))
    (with-performing (:failing (failing-on :cup 'common-fail:object-not-found))
      (is (eq :handled-outside (nested-handlers log))))
    (is (equal '((:inner common-fail:object-not-found) (:outer common-fail:object-not-found))
               (reverse (car log))))))

(cpl:def-top-level-cram-function recover-by-looking-elsewhere ()
  (cpl:with-failure-handling
      ((common-fail:object-not-found (failure)
         (declare (ignore failure))
         (exe:perform (action :looking :elsewhere))
         (return :recovered)))
    (exe:perform (action :detecting :cup))))

(test recovery-actions-become-children-of-the-handling-task
  (fresh-tree 'recover-by-looking-elsewhere)
  (with-performing (:failing (failing-on :cup 'common-fail:object-not-found))
    (is (eq :recovered (recover-by-looking-elsewhere)))
    (is (equal '((:detecting :cup) (:looking :elsewhere)) (performed))))
  (let ((children (cpl:task-tree-node-children (top-level-node 'recover-by-looking-elsewhere))))
    (is (equal '(:failed :succeeded) (mapcar #'cpl:task-tree-node-status children)))
    (is (equal '(1 2) (mapcar #'cpl:task-tree-node-call-number children)))
    (is (typep (cpl:task-tree-node-failure (first children)) 'common-fail:object-not-found))
    (is (eq :succeeded (cpl:task-tree-node-status (top-level-node 'recover-by-looking-elsewhere))))))

(test or-clauses-handle-each-of-their-types
  (let ((handled '()))
    (dolist (type '(common-fail:ik-failure common-fail:navigation-pose-unreachable))
      (cpl:with-failure-handling
          (((or common-fail:ik-failure common-fail:navigation-pose-unreachable) (failure)
             (push (type-of failure) handled)
             (return)))
        (cpl:fail type)))
    (is (equal '(common-fail:navigation-pose-unreachable common-fail:ik-failure) handled))))

(test lisp-errors-are-handled-like-failures
  (is (eq :caught
          (cpl:with-failure-handling ((error () (return :caught)))
            (error "not a plan failure")))))

(test retry-and-do-retry-outside-their-macros-say-so
  (signals error (cpl:retry))
  (signals error (macroexpand '(cpl:do-retry attempts (print 1)))))
