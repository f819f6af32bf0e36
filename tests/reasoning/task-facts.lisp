;;;; Tests of src/reasoning/task-facts.lisp: facts kept with a node, and found anew when the node changes.

(in-package #:cram-xform.reasoning.tests)

(def-suite task-facts :in reasoning
  :description "What the reasoning layer keeps with each node it asked about.")

(in-suite task-facts)

(test a-node-s-facts-are-found-out-once-and-say-what-it-performed
  (with-three-transports (tree)
    (let* ((milk (second (transport-nodes tree)))
           (facts (cram-xform.reasoning::task-facts milk)))
      (is (eq facts (cram-xform.reasoning::task-facts milk)))
      (is (eq (exe:perform-node-designator milk) (cram-xform.reasoning::task-facts-designator facts)))
      (is (eq :transporting (cram-xform.reasoning::task-facts-action-type facts)))
      (let ((top-level-facts (cram-xform.reasoning::task-facts (top-level-node tree))))
        (is (null (cram-xform.reasoning::task-facts-designator top-level-facts)))
        (is (null (cram-xform.reasoning::task-facts-action-type top-level-facts)))))))

(test a-node-given-another-designator-answers-with-the-new-one
  (with-three-transports (tree)
    (let ((milk (second (transport-nodes tree)))
          (query '(task-type ?task ?type)))
      (is (equal '(:transporting) (values-of '?type query `((?task . ,milk)))))
      (setf (cpl:task-tree-node-parameters milk) (list (desig:an action (type fetching))))
      (is (equal '(:fetching) (values-of '?type query `((?task . ,milk)))))
      (is (equal (list milk)
                 (values-of '?task '(task-fetching-action three-transports ((three-transports)) ?task ?_)
                            `((?task . ,milk))))))))

(test a-moved-node-s-path-is-its-new-one-and-finds-it
  (with-three-transports (tree)
    (let* ((milk-fetching (first (cpl:task-tree-node-children (second (transport-nodes tree)))))
           (query '(task-full-path ?task ?path))
           (old-path (first (values-of '?path query `((?task . ,milk-fetching))))))
      (is (equal (cpl:task-tree-node-path milk-fetching) old-path))
      (cpl:move-task-node milk-fetching (third (transport-nodes tree)))
      (let ((new-path (first (values-of '?path query `((?task . ,milk-fetching))))))
        (is (equal (cpl:task-tree-node-path milk-fetching) new-path))
        (is (not (equal old-path new-path)) "it is below the cup's transport now")
        (is (equal (list milk-fetching)
                   (values-of '?task '(task-of-path ?path ?task) `((?path . ,new-path)))))))))

(test a-path-handed-out-before-the-index-was-rebuilt-still-finds-its-node
  (with-three-transports (tree)
    (let* ((cup (third (transport-nodes tree)))
           (path (cram-xform.reasoning:indexed-task-path cup)))
      (is (eq path (cram-xform.reasoning:indexed-task-path cup)) "the same list each time")
      (three-transports)
      (is (eq cup (cram-xform.reasoning:task-at-path tree path)) "after the index is rebuilt")
      (is (eq cup (cram-xform.reasoning:task-at-path tree path)) "and then by the path's identity"))))
