;;;; Tests of src/reasoning/task-designators.lisp: what a node did, read off its designator.

(in-package #:cram-xform.reasoning.tests)

(def-suite task-designators :in reasoning
  :description "Action types, descriptions and poses of recorded tasks.")

(in-suite task-designators)

(test a-perform-node-tells-its-action-type
  (with-three-transports (tree)
    (let ((cereal (first (transport-nodes tree))))
      (is (eq :transporting (cram-xform.reasoning:task-action-type cereal)))
      (is (equal '(:fetching :delivering)
                 (mapcar #'cram-xform.reasoning:task-action-type (cpl:task-tree-node-children cereal))))
      (is (null (cram-xform.reasoning:task-action-type (top-level-node tree))))
      (is (null (cram-xform.reasoning:task-designator tree))))))

(test a-transport-tells-its-location-object-and-target
  (with-three-transports (tree)
    (let ((cereal (first (transport-nodes tree))))
      (is (equal '((:on "CounterTop") (:name "iai_kitchen_sink_area_counter_top"))
                 (cram-xform.reasoning:task-location-description cereal)))
      (is (equal '((:type :breakfast-cereal))
                 (cram-xform.reasoning:task-object-description cereal)))
      (is (equal '(1d0 1d0 1d0 0d0 0d0 0d0 1d0)
                 (cl-tf:pose->list (cram-xform.reasoning:task-target-pose cereal))))
      (is (null (cram-xform.reasoning:task-target-pose (first (cpl:task-tree-node-children cereal))))
          "the fetch has no target"))))
