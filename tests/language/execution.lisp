;;;; Tests of running code as task tree nodes: statuses, results, failures, clocks and motions.

(in-package #:cram-xform.language.tests)

(in-suite language)

(cpl:def-top-level-cram-function fetch-then-fail ()
  (exe:perform (action :fetching :cup))
  (cpl:with-failure-handling ((common-fail:object-unstable () (return :given-up)))
    (exe:perform (action :placing :cup))))

(test nodes-record-status-result-and-failure
  (fresh-tree 'fetch-then-fail)
  (with-performing (:failing (failing-on :cup nil))
    (is (eq :cup (fetch-then-fail))))
  (with-performing (:failing (lambda (action)
                               (and (eq (test-action-type action) :placing)
                                    'common-fail:object-unstable)))
    (is (eq :given-up (fetch-then-fail))))
  (destructuring-bind (fetching placing) (cpl:task-tree-node-children (top-level-node 'fetch-then-fail))
    (is (eq :succeeded (cpl:task-tree-node-status fetching)))
    (is (eq :cup (cpl:task-tree-node-result fetching)))
    (is (null (cpl:task-tree-node-failure fetching)))
    (is (eq :failed (cpl:task-tree-node-status placing)))
    (is (null (cpl:task-tree-node-result placing)))
    (is (typep (cpl:task-tree-node-failure placing) 'common-fail:object-unstable))
    (is (eq :given-up (cpl:task-tree-node-result (top-level-node 'fetch-then-fail))))))

(test a-node-left-without-a-failure-evaporates
  (let ((tree nil))
    (catch :away
      (cpl:top-level
        (setf tree cpl:*task-tree*)
        (exe:perform (action :leaving (lambda () (throw :away nil))))))
    (is (eq :evaporated (cpl:task-tree-node-status (first (cpl:task-tree-node-children tree)))))
    (is (eq :evaporated (cpl:task-tree-node-status tree)))))

(test nodes-are-stamped-on-the-projection-clock
  (fresh-tree 'three-transports)
  (let ((ticks 0d0))
    (let ((cpl:*projection-clock* (lambda () (incf ticks 1d0))))
      (with-performing () (three-transports))))
  (let ((nodes (perform-nodes (cpl:get-top-level-task-tree 'three-transports))))
    (loop for node in nodes
          do (is (< (cpl:task-tree-node-created-time node)
                    (cpl:task-tree-node-started-time node)
                    (cpl:task-tree-node-ended-time node)))
             (is (<= (cpl:task-tree-node-started-wall-time node)
                     (cpl:task-tree-node-ended-wall-time node))))
    (is (< (cpl:task-tree-node-ended-time (first nodes))
           (cpl:task-tree-node-started-time (second nodes))))))

(test a-node-not-started-has-no-start-or-end
  (let* ((tree (fresh-tree 'three-transports))
         (node (cpl:ensure-task-tree-node '((later) (cpl:top-level three-transports)) tree)))
    (is (eq :created (cpl:task-tree-node-status node)))
    (is (null (cpl:task-tree-node-started-time node)))
    (is (null (cpl:task-tree-node-ended-wall-time node)))
    (is (realp (cpl:task-tree-node-created-wall-time node)))))

(test motions-attach-to-the-running-node
  (fresh-tree 'three-transports)
  (let ((motions '()))
    (with-performing (:failing (lambda (action)
                                 (cpl:attach-motion (list :moving (test-action-object action)))
                                 (push (cpl:current-task-path) motions)
                                 nil))
      (three-transports))
    (is (equal (list (goal-path 3) (goal-path 2) (goal-path 1)) motions)))
  (is (equal '(((:moving :breakfast-cereal)) ((:moving :milk)) ((:moving :cup)))
             (mapcar #'cpl:task-tree-node-motions
                     (perform-nodes (cpl:get-top-level-task-tree 'three-transports)))))
  (with-performing () (three-transports))
  (is (every #'null (mapcar #'cpl:task-tree-node-motions
                            (perform-nodes (cpl:get-top-level-task-tree 'three-transports)))))
  (is (equal '(:outside) (cpl:attach-motion '(:outside))))
  (is (null (cpl:current-task-tree-node))))

(test nodes-not-reached-by-the-latest-run-are-stale
  (let ((tree (fresh-tree 'transport-all)))
    (with-performing () (transport-all '(:cup :milk)))
    (with-performing () (transport-all '(:cup)))
    (is (not (cpl:stale-task-tree-node-p (transport-node 0))))
    (is (cpl:stale-task-tree-node-p (transport-node 1)))
    (is (eq :succeeded (cpl:task-tree-node-status (transport-node 1))))
    (is (= 2 (cpl:task-tree-node-run (transport-node 0))))
    (is (= 1 (cpl:task-tree-node-run (transport-node 1))))
    (is (not (cpl:stale-task-tree-node-p tree)))))

(test call-as-task-makes-nodes-of-any-form
  (let ((tree nil))
    (is (= 7 (cpl:top-level
               (setf tree cpl:*task-tree*)
               (cpl:call-as-task '(adding) '(+ a b) #'+ '(3 4)))))
    (let ((node (first (cpl:task-tree-node-children tree))))
      (is (equal '((adding)) (cpl:task-tree-node-path node)))
      (is (equal '(3 4) (cpl:task-tree-node-parameters node)))
      (is (equal '(+ a b) (cpl:code-sexp (cpl:task-tree-node-code node)))))))
