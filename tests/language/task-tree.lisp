;;;; Tests of task tree nodes, paths, lookups and walks.

(in-package #:cram-xform.language.tests)

(in-suite language)

(test path-parts-carry-call-numbers-after-the-first
  (is (equal '(fetch) (cpl:make-path-part '(fetch) 1)))
  (is (equal '(fetch :call 3) (cpl:make-path-part '(fetch) 3)))
  (is (equal '((fetch) 3) (multiple-value-list (cpl:parse-path-part '(fetch :call 3)))))
  (is (equal '((goal (perform ?d)) 1) (multiple-value-list (cpl:parse-path-part '(goal (perform ?d)))))))

(test paths-read-from-the-node-up-to-the-top-level
  (let ((tree (fresh-tree 'transport-all)))
    (with-performing () (transport-all '(:cup :milk)))
    (let ((node (transport-step 1 1)))
      (is (equal `(,(cpl:make-path-part exe:*perform-form* 2) (transport :call 2) (cpl:top-level transport-all))
                 (cpl:task-tree-node-path node)))
      (is (eq node (cpl:task-tree-node (cpl:task-tree-node-path node) tree)))
      (is (eq tree (cpl:task-tree-node-root node)))
      (is (cpl:task-tree-node-ancestor-p (transport-node 1) node))
      (is (not (cpl:task-tree-node-ancestor-p (transport-node 0) node))))
    (is (null (cpl:task-tree-node-path tree)))
    (is (eq tree (cpl:task-tree-node '() tree)))
    (is (null (cpl:task-tree-node '((transport :call 9) (cpl:top-level transport-all)) tree)))))

(test the-top-level-part-of-a-path-may-be-written-as-the-thesis-does
  (let ((tree (fresh-tree 'transport-all)))
    (with-performing () (transport-all '(:cup :milk)))
    (is (equal '((transport :call 2) (cpl:top-level transport-all))
               (cpl:canonical-task-path '((transport :call 2) (transport-all)))))
    (is (eq (transport-node 1) (cpl:task-tree-node '((transport :call 2) (transport-all)) tree)))
    (is (eq (cpl:task-tree-node '((cpl:top-level transport-all)) tree)
            (cpl:task-tree-node '((transport-all)) tree)))
    (is (null (cpl:task-tree-node '((no-such-plan)) tree)))))

(test walks-visit-parents-before-children-in-order
  (let ((tree (fresh-tree 'transport-all)))
    (with-performing () (transport-all '(:cup :milk)))
    (let ((nodes (cpl:flatten-task-tree tree)))
      (is (= 8 (length nodes)))
      (is (= 8 (cpl:task-tree-size tree)))
      (is (eq tree (first nodes)))
      (is (equal (list (transport-node 0) (transport-step 0 0) (transport-step 0 1)
                       (transport-node 1) (transport-step 1 0) (transport-step 1 1))
                 (cddr nodes))))))

(test nodes-print-without-their-parents
  (let ((tree (fresh-tree 'transport-all)))
    (with-performing () (transport-all '(:cup)))
    (let ((text (prin1-to-string (transport-node 0))))
      (is (search "(TRANSPORT)" text))
      (is (search "succeeded" text))
      (is (search "2 children" text)))
    (is (search "TRANSPORT-ALL run 1" (prin1-to-string tree)))))

(test a-node-and-its-codes
  (let ((tree (fresh-tree 'three-transports)))
    (with-performing () (three-transports))
    (let ((node (cpl:task-tree-node (goal-path 2) tree)))
      (is (cpl:code-p (cpl:task-tree-node-code node)))
      (is (functionp (cpl:code-function (cpl:task-tree-node-code node))))
      (is (eq (cpl:task-tree-node-code node) (cpl:task-tree-node-effective-code node)))
      (is (not (cpl:task-tree-node-inserted-p node)))
      (is (equal '(cpl-impl::goal (exe:perform exe::?designator)) (cpl:task-tree-node-form node)))
      (is (= 2 (cpl:task-tree-node-call-number node))))))
