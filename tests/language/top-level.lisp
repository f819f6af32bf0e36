;;;; Tests of top-level plans: named trees kept across runs, anonymous top-levels, nesting, threads.

(in-package #:cram-xform.language.tests)

(in-suite language)

(test a-named-top-level-keeps-its-tree-until-it-is-removed
  (let ((tree (fresh-tree 'three-transports)))
    (with-performing () (three-transports))
    (is (eq tree (cpl:get-top-level-task-tree 'three-transports)))
    (is (member 'three-transports (cpl:top-level-task-tree-names)))
    (is (cpl:remove-top-level-task-tree 'three-transports))
    (is (not (cpl:remove-top-level-task-tree 'three-transports)))
    (with-performing () (three-transports))
    (let ((new-tree (cpl:get-top-level-task-tree 'three-transports)))
      (is (not (eq tree new-tree)))
      (is (= 1 (cpl:task-tree-run-count new-tree))))))

(test the-root-records-the-run
  (let ((tree (fresh-tree 'detect-with-retries)))
    (with-performing ()
      (detect-with-retries 0))
    (is (eq :succeeded (cpl:task-tree-node-status tree)))
    (with-performing (:failing (failing-on :cup 'common-fail:object-not-found))
      (signals common-fail:object-not-found (detect-with-retries 0)))
    (is (eq :failed (cpl:task-tree-node-status tree)))
    (is (typep (cpl:task-tree-node-failure tree) 'common-fail:object-not-found))
    (is (eq 'detect-with-retries (cpl:task-tree-name tree)))))

(test an-anonymous-top-level-records-its-own-tree
  (let ((tree nil))
    (with-performing ()
      (is (eq :milk (cpl:top-level
                      (setf tree cpl:*task-tree*)
                      (exe:perform (action :fetching :cup))
                      (exe:perform (action :fetching :milk))))))
    (is (cpl:task-tree-p tree))
    (is (null (cpl:task-tree-name tree)))
    (is (equal '(:cup :milk) (node-objects (perform-nodes tree))))
    (is (null cpl:*task-tree*))))

(cpl:def-top-level-cram-function call-another-top-level ()
  (three-transports))

(test top-level-plans-cannot-be-nested
  (fresh-tree 'call-another-top-level)
  (signals cpl:nested-top-level (call-another-top-level)))

(cpl:def-top-level-cram-function rendezvous (name signal-first wait-for signal-then)
  (exe:perform (action :step (list name 1)))
  (when signal-first (sb-thread:signal-semaphore signal-first))
  (sb-thread:wait-on-semaphore wait-for :timeout 10)
  (exe:perform (action :step (list name 2)))
  (when signal-then (sb-thread:signal-semaphore signal-then)))

(cpl:def-top-level-cram-function rendezvous-partner (name wait-for signal)
  (sb-thread:wait-on-semaphore wait-for :timeout 10)
  (exe:perform (action :step (list name 1)))
  (sb-thread:signal-semaphore signal)
  (exe:perform (action :step (list name 2))))

(test two-top-level-plans-in-two-threads-build-independent-trees
  (fresh-tree 'rendezvous)
  (fresh-tree 'rendezvous-partner)
  (let* ((first-stepped (sb-thread:make-semaphore))
         (partner-stepped (sb-thread:make-semaphore))
         (threads (list (sb-thread:make-thread
                         (lambda ()
                           (with-performing ()
                             (rendezvous :a first-stepped partner-stepped nil)
                             (performed-objects))))
                        (sb-thread:make-thread
                         (lambda ()
                           (with-performing ()
                             (rendezvous-partner :b first-stepped partner-stepped)
                             (performed-objects))))))
         (results (mapcar #'sb-thread:join-thread threads)))
    (is (equal '(((:a 1) (:a 2)) ((:b 1) (:b 2))) results))
    (is (equal '((:a 1) (:a 2)) (node-objects (perform-nodes (cpl:get-top-level-task-tree 'rendezvous)))))
    (is (equal '((:b 1) (:b 2))
               (node-objects (perform-nodes (cpl:get-top-level-task-tree 'rendezvous-partner)))))))

(test one-plan-run-in-two-threads-runs-one-after-the-other
  (let ((tree (fresh-tree 'three-transports)))
    (mapc #'sb-thread:join-thread
          (loop repeat 2
                collect (sb-thread:make-thread
                         (lambda () (with-performing () (three-transports))))))
    (is (= 2 (cpl:task-tree-run-count tree)))
    (is (= 3 (length (perform-nodes tree))))))

(test fresh-task-trees-let-two-threads-run-the-same-plan-at-once
  (let* ((shared-tree (fresh-tree 'rendezvous))
         (first-stepped (sb-thread:make-semaphore))
         (second-stepped (sb-thread:make-semaphore))
         (threads
           (loop for (name signal-first wait-for signal-then)
                   in (list (list :a first-stepped second-stepped nil)
                            (list :b nil first-stepped second-stepped))
                 collect (let ((name name) (signal-first signal-first)
                               (wait-for wait-for) (signal-then signal-then))
                           (sb-thread:make-thread
                            (lambda ()
                              (cpl:with-fresh-task-trees ()
                                (with-performing ()
                                  (rendezvous name signal-first wait-for signal-then))
                                (cpl:get-top-level-task-tree 'rendezvous)))))))
         (trees (mapcar #'sb-thread:join-thread threads)))
    (is (not (eq (first trees) (second trees))))
    (is (notany (lambda (tree) (eq tree shared-tree)) trees))
    (is (equal '((:a 1) (:a 2)) (node-objects (perform-nodes (first trees)))))
    (is (equal '((:b 1) (:b 2)) (node-objects (perform-nodes (second trees)))))
    (is (= 0 (cpl:task-tree-run-count shared-tree)))))
