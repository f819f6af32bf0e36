;;;; Tests of seq, par, pursue, try-all and try-in-order.

(in-package #:cram-xform.language.tests)

(in-suite language)

(cpl:def-top-level-cram-function parallel-fetches ()
  (cpl:par
    (exe:perform (action :fetching :cup))
    (exe:perform (action :fetching :milk))))

(defun branch-statuses (macro-node)
  "The statuses of the branches of the plan macro node MACRO-NODE."
  (mapcar #'cpl:task-tree-node-status (cpl:task-tree-node-children macro-node)))

(test par-records-its-branches-as-parallel-children
  (fresh-tree 'parallel-fetches)
  (with-performing ()
    (is (eq :milk (parallel-fetches)))
    (is (equal '(:cup :milk) (performed-objects))))
  (let* ((par (first (cpl:task-tree-node-children (top-level-node 'parallel-fetches))))
         (branches (cpl:task-tree-node-children par)))
    (is (equal '(cpl-impl::par) (cpl:task-tree-node-form par)))
    (is (equal '((cpl-impl::branch 1) (cpl-impl::branch 2)) (mapcar #'cpl:task-tree-node-path-part branches)))
    (is (equal '(:succeeded :succeeded) (branch-statuses par)))
    (is (equal '(:cup :milk) (node-objects (perform-nodes par))))
    (is (equal (list* (first (cpl:task-tree-node-path (first (perform-nodes par))))
                      '(cpl-impl::branch 1)
                      (cpl:task-tree-node-path par))
               (cpl:task-tree-node-path (first (perform-nodes par)))))))

(test a-failing-branch-fails-par-and-evaporates-the-rest
  (fresh-tree 'parallel-fetches)
  (with-performing (:failing (failing-on :cup 'common-fail:gripping-failed))
    (signals common-fail:gripping-failed (parallel-fetches))
    (is (equal '(:cup) (performed-objects))))
  (let ((par (first (cpl:task-tree-node-children (top-level-node 'parallel-fetches)))))
    (is (equal '(:failed :evaporated) (branch-statuses par)))
    (is (eq :failed (cpl:task-tree-node-status par)))))

(cpl:def-top-level-cram-function pursued-fetches ()
  (cpl:pursue
    (exe:perform (action :fetching :cup))
    (exe:perform (action :fetching :milk))))

(test pursue-ends-with-its-first-branch
  (fresh-tree 'pursued-fetches)
  (with-performing ()
    (is (eq :cup (pursued-fetches)))
    (is (equal '(:cup) (performed-objects))))
  (let ((pursue (first (cpl:task-tree-node-children (top-level-node 'pursued-fetches)))))
    (is (equal '(cpl-impl::pursue) (cpl:task-tree-node-form pursue)))
    (is (equal '(:succeeded :evaporated) (branch-statuses pursue)))))

(cpl:def-top-level-cram-function tried-fetches ()
  (cpl:try-all
    (exe:perform (action :fetching :cup))
    (exe:perform (action :fetching :milk))
    (exe:perform (action :fetching :spoon))))

(test try-all-succeeds-with-the-first-branch-that-succeeds
  (fresh-tree 'tried-fetches)
  (with-performing (:failing (failing-on :cup 'common-fail:object-not-found))
    (is (eq :milk (tried-fetches)))
    (is (equal '(:cup :milk) (performed-objects))))
  (let ((try-all (first (cpl:task-tree-node-children (top-level-node 'tried-fetches)))))
    (is (equal '(:failed :succeeded :evaporated) (branch-statuses try-all)))))

(test try-all-fails-with-a-composite-failure-when-all-fail
  (fresh-tree 'tried-fetches)
  (with-performing (:failing (constantly 'common-fail:object-not-found))
    (let ((failure (handler-case (tried-fetches)
                     (cpl:composite-failure (failure) failure))))
      (is (typep failure 'cpl:composite-failure))
      (is (= 3 (length (cpl:composite-failures failure))))
      (is (every (lambda (each) (typep each 'common-fail:object-not-found))
                 (cpl:composite-failures failure))))))

(test try-in-order-returns-the-first-success-or-all-failures
  (with-performing (:failing (failing-on :cup 'common-fail:object-not-found
                                         :milk 'common-fail:ik-failure))
    (is (eq :spoon (cpl:try-in-order
                     (exe:perform (action :fetching :cup))
                     (exe:perform (action :fetching :spoon))
                     (exe:perform (action :fetching :knife)))))
    (is (equal '(:cup :spoon) (performed-objects)))
    (let ((failure (handler-case (cpl:try-in-order
                                   (exe:perform (action :fetching :cup))
                                   (exe:perform (action :fetching :milk)))
                     (cpl:composite-failure (failure) failure))))
      (is (equal '(common-fail:object-not-found common-fail:ik-failure)
                 (mapcar #'type-of (cpl:composite-failures failure)))))))

(test seq-runs-its-forms-in-order-and-returns-the-last
  (with-performing ()
    (is (eq :milk (cpl:seq (exe:perform (action :fetching :cup))
                           (exe:perform (action :fetching :milk)))))
    (is (equal '(:cup :milk) (performed-objects)))))

(test plan-macros-outside-a-top-level-run-without-a-tree
  (with-performing ()
    (is (eq :milk (cpl:par (exe:perform (action :fetching :cup))
                           (exe:perform (action :fetching :milk)))))
    (is (eq :cup (cpl:pursue (exe:perform (action :fetching :cup))
                             (exe:perform (action :fetching :milk)))))
    (is (equal '(:cup :milk :cup) (performed-objects)))))
