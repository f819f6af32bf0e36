;;;; Tests of src/reasoning/task-tree-index.lisp: the index follows the tree as it grows and changes.

(in-package #:cram-xform.reasoning.tests)

(def-suite task-tree-index :in reasoning
  :description "The Lisp-side index of a task tree.")

(in-suite task-tree-index)

(defun index-valid-p (tree)
  "True when TREE has an index that is current, without rebuilding it."
  (let ((index (gethash tree cram-xform.reasoning::*task-tree-indexes*)))
    (and index (cram-xform.reasoning::task-tree-index-valid index))))

(defun nodes-of-type (tree type)
  "The nodes the index of TREE lists for TYPE, as a list."
  (coerce (cram-xform.reasoning:tasks-of-type tree type) 'list))

(defun all-nodes-of-type (tree type)
  "The nodes of TREE of action type TYPE, by walking the tree."
  (remove-if-not (lambda (node) (eq type (cram-xform.reasoning:task-action-type node)))
                 (cpl:flatten-task-tree tree)))

(cpl:def-top-level-cram-function many-navigations (count)
  (dotimes (index count)
    (perform-recorded (desig:an action (type navigating)))))

(test a-tree-is-indexed-as-its-first-run-grows-it
  (with-three-transports (tree)
    (is-true (index-valid-p tree) "nothing had to be rebuilt")
    (is (equal (transport-nodes tree) (nodes-of-type tree :transporting)))
    (is (equal (all-nodes-of-type tree :navigating) (nodes-of-type tree :navigating)))
    (is (= 6 (length (nodes-of-type tree :navigating))))
    (is (equal (transport-nodes tree)
               (coerce (cram-xform.reasoning:tasks-with-location
                        tree :transporting
                        '((:on "CounterTop") (:name "iai_kitchen_sink_area_counter_top")))
                       'list)))
    (is (equal (list (second (transport-nodes tree)))
               (coerce (cram-xform.reasoning:tasks-with-object tree :transporting '((:type :milk)))
                       'list)))
    (is (equalp #() (cram-xform.reasoning:tasks-of-type tree :flying)))))

(test another-run-or-an-edit-makes-the-index-stale-and-it-is-rebuilt
  (with-three-transports (tree)
    (three-transports)
    (is-false (index-valid-p tree) "a second run may record new designators in old nodes")
    (is (equal (transport-nodes tree) (nodes-of-type tree :transporting)))
    (is-true (index-valid-p tree))
    (cpl:remove-task-node (second (transport-nodes tree)))
    (is-false (index-valid-p tree))
    (is (= 2 (length (nodes-of-type tree :transporting))))
    (is (equal (all-nodes-of-type tree :fetching) (nodes-of-type tree :fetching)))))

(test a-node-given-another-designator-makes-the-index-stale
  (with-three-transports (tree)
    (let ((milk (second (transport-nodes tree))))
      (setf (cpl:task-tree-node-parameters milk) (cpl:task-tree-node-parameters milk))
      (is-true (index-valid-p tree) "the same designator again changes nothing")
      (setf (cpl:task-tree-node-parameters milk)
            (list (desig:an action (type transporting) (object (desig:an object (type bowl)))
                            (location (desig:a location (on "CounterTop") (name "elsewhere"))))))
      (is-false (index-valid-p tree))
      (is (equal (list milk) (coerce (cram-xform.reasoning:tasks-with-object tree :transporting '((:type :bowl)))
                                     'list)))
      (is (equalp #() (cram-xform.reasoning:tasks-with-object tree :transporting '((:type :milk))))))))

(test a-loaded-trace-is-indexed-by-its-first-query
  (with-three-transports (tree)
    (cram-xform.tests:with-temporary-directory (directory)
      (let* ((file (merge-pathnames "three-transports.trace" directory))
             (loaded (progn (cpl:save-task-tree tree file) (cpl:load-task-tree file))))
        (is-false (index-valid-p loaded))
        (is (equal (mapcar #'cpl:task-tree-node-path (nodes-of-type tree :placing))
                   (mapcar #'cpl:task-tree-node-path (nodes-of-type loaded :placing))))
        (is-true (index-valid-p loaded))))))

(test nodes-are-found-by-path-also-among-many-children
  (cpl:with-fresh-task-trees ()
    (many-navigations 40)
    (let* ((tree (cpl:get-top-level-task-tree 'many-navigations))
           (navigations (cpl:task-tree-node-children (top-level-node tree))))
      (is (= 40 (length navigations)))
      (is (every (lambda (node)
                   (eq node (cram-xform.reasoning:task-at-path tree (cpl:task-tree-node-path node))))
                 navigations))
      (is (eq tree (cram-xform.reasoning:task-at-path tree nil)))
      (is (null (cram-xform.reasoning:task-at-path
                 tree (cons '(no such part) (cpl:task-tree-node-path (first navigations))))))
      (let ((node (nth 7 navigations)))
        (is (eq (cram-xform.reasoning:indexed-task-path node)
                (cram-xform.reasoning:indexed-task-path node)))))))
