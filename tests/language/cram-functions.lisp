;;;; Tests of def-cram-function, with-tags and :tag.

(in-package #:cram-xform.language.tests)

(in-suite language)

(cpl:def-cram-function fetch-and-count (object)
  "Fetch OBJECT, in a tagged part."
  (:tag grasping
    (exe:perform (action :fetching object)))
  (when (eq object :early)
    (return-from fetch-and-count :returned-early))
  object)

(cpl:def-top-level-cram-function fetch-three ()
  (list (fetch-and-count :cup) (fetch-and-count :milk) (fetch-and-count :early)))

(test cram-function-calls-are-nodes-with-their-arguments
  (fresh-tree 'fetch-three)
  (with-performing ()
    (is (equal '(:cup :milk :returned-early) (fetch-three))))
  (let ((calls (cpl:task-tree-node-children (top-level-node 'fetch-three))))
    (is (equal '((fetch-and-count) (fetch-and-count :call 2) (fetch-and-count :call 3))
               (mapcar #'cpl:task-tree-node-path-part calls)))
    (is (equal '((:cup) (:milk) (:early)) (mapcar #'cpl:task-tree-node-parameters calls)))
    (is (eq 'fetch-and-count (second (cpl:code-sexp (cpl:task-tree-node-code (first calls))))))
    (is (equal "Fetch OBJECT, in a tagged part." (documentation 'fetch-and-count 'function)))))

(test tags-are-nodes-below-their-function
  (fresh-tree 'fetch-three)
  (with-performing () (fetch-three))
  (let* ((call (first (cpl:task-tree-node-children (top-level-node 'fetch-three))))
         (tag (first (cpl:task-tree-node-children call))))
    (is (equal '(cpl-impl::tagged grasping) (cpl:task-tree-node-path-part tag)))
    (is (equal `(,(cpl:make-path-part exe:*perform-form* 1) (cpl-impl::tagged grasping)
                 (fetch-and-count) (cpl:top-level fetch-three))
               (cpl:task-tree-node-path (first (cpl:task-tree-node-children tag)))))))

(test cram-function-code-makes-the-code-of-a-call
  (let ((code (cpl:cram-function-code 'fetch-and-count :spoon)))
    (is (equal '(:spoon) (cpl:code-parameters code)))
    (with-performing ()
      (is (eq :spoon (apply (cpl:code-function code) (cpl:code-parameters code)))))
    (signals error (cpl:cram-function-code 'car 1))))

(test cram-functions-outside-a-top-level-are-plain-functions
  (with-performing ()
    (is (eq :cup (fetch-and-count :cup)))
    (is (equal '((:fetching :cup)) (performed)))))
