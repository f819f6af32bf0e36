;;;; Tests of exe:perform: goal nodes, their designators, and the paths of thesis Figure 2.5.

(in-package #:cram-xform.language.tests)

(in-suite language)

(cpl:def-top-level-cram-function three-transports ()
  (dolist (?object-type '(:breakfast-cereal :milk :cup))
    (exe:perform (action :transporting ?object-type))))

(defun goal-path (call)
  "The path of the CALL-th transport of three-transports."
  `(,(cpl:make-path-part exe:*perform-form* call) (cpl:top-level three-transports)))

(test three-transports-give-the-paths-of-figure-2-5
  (let ((tree (fresh-tree 'three-transports)))
    (with-performing () (three-transports))
    (is (= 1 (length (cpl:task-tree-node-children tree))))
    (is (equal '((cpl:top-level three-transports))
               (cpl:task-tree-node-path (top-level-node 'three-transports))))
    (is (equal (list (goal-path 1) (goal-path 2) (goal-path 3))
               (mapcar #'cpl:task-tree-node-path
                       (cpl:task-tree-node-children (top-level-node 'three-transports)))))
    (is (equal '(cpl-impl::goal (exe:perform exe::?designator) :call 3)
               (first (goal-path 3))))
    (is (null (member :call (first (goal-path 1)))))))

(test each-goal-node-holds-its-designator-and-is-found-by-its-path
  (let ((tree (fresh-tree 'three-transports)))
    (with-performing () (three-transports))
    (loop for call from 1
          for object in '(:breakfast-cereal :milk :cup)
          for node = (cpl:task-tree-node (goal-path call) tree)
          do (is (exe:perform-node-p node))
             (is (eq :transporting (test-action-type (exe:perform-node-designator node))))
             (is (eq object (test-action-object (exe:perform-node-designator node))))
             (is (eq :succeeded (cpl:task-tree-node-status node)))
             (is (eq object (cpl:task-tree-node-result node)))
             (is (equal exe:*perform-form* (cpl:task-tree-node-form node)))
             (is (equal '(exe:perform exe::?designator)
                        (cpl:code-sexp (cpl:task-tree-node-code node)))))
    (is (null (cpl:task-tree-node (goal-path 4) tree)))))

(test a-second-run-finds-the-same-nodes-again
  (let ((tree (fresh-tree 'three-transports)))
    (with-performing () (three-transports))
    (let ((nodes (cpl:flatten-task-tree tree)))
      (with-performing () (three-transports))
      (is (equal nodes (cpl:flatten-task-tree tree)))
      (is (= 2 (cpl:task-tree-run-count tree)))
      (is (notany #'cpl:stale-task-tree-node-p nodes)))))

(test perform-outside-a-top-level-just-performs
  (with-performing ()
    (is (eq :cup (exe:perform (action :transporting :cup))))
    (is (equal '((:transporting :cup)) (performed)))))

(cpl:def-top-level-cram-function perform-a-number ()
  (exe:perform 42))

(test performing-what-nobody-can-perform-is-a-designator-error
  (progn
    (fresh-tree 'perform-a-number)
    (signals common-fail:designator-error (perform-a-number))
    (let ((goal (first (cpl:task-tree-node-children (top-level-node 'perform-a-number)))))
      (is (eq :failed (cpl:task-tree-node-status goal)))
      (is (= 42 (common-fail:designator-error-designator (cpl:task-tree-node-failure goal)))))))

(test an-inserted-perform-node-performs-its-designator
  (let ((tree (fresh-tree 'three-transports)))
    (with-performing () (three-transports))
    (let ((node (exe:insert-perform-node (action :transporting :tray) (top-level-node 'three-transports))))
      (is (exe:perform-node-p node))
      (is (equal (goal-path 4) (cpl:task-tree-node-path node)))
      (with-performing ()
        (three-transports)
        (is (equal '(:breakfast-cereal :milk :cup :tray) (performed-objects))))
      (is (eq node (cpl:task-tree-node (goal-path 4) tree))))))

(defmethod exe:generic-perform ((designator (eql :unresolved)))
  (setf (cpl:task-tree-node-parameters (cpl:current-task-tree-node))
        (list (action :transporting :resolved-cup)))
  :done)

(cpl:def-top-level-cram-function perform-unresolved ()
  (exe:perform :unresolved))

(test a-goal-node-can-record-its-designator-as-resolved
  (fresh-tree 'perform-unresolved)
  (is (eq :done (perform-unresolved)))
  (let ((goal (first (cpl:task-tree-node-children (top-level-node 'perform-unresolved)))))
    (is (eq :resolved-cup (test-action-object (exe:perform-node-designator goal))))))
