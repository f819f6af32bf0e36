;;;; The both-hands-rule (thesis Figure 3.7): two transports from the same place become fetch A, fetch B, deliver B, deliver A.

(in-package #:cram-xform.transformation)

;;; Applicability and input schema (thesis section 3.1.4): two transports
;;; of the plan, neither transformed yet, that take their objects from
;;; locations of equal descriptions.  Beyond the thesis' predicate, the
;;; second must be the transport that runs next after the first, and no
;;; other fetching may run between them, since that fetching would need the
;;; gripper the first object is held in.  So each transport has one
;;; candidate partner, found in the tree's index, and the query costs a
;;; few steps per transport, however long the plan.  The first solution is
;;; used; the schema holds the paths of the two transports and of their
;;; deliveries.
;;;
;;; The transformation is a structural edit: the first transport's delivery
;;; moves into the second transport, right after the second's delivery.  So
;;; the first transport only fetches its object (which stays in the gripper
;;; that took it), the second fetches its own with the other gripper, and
;;; delivers it and then the first one.  The moved node keeps its subtree
;;; and runs on its recorded designator, as the thesis' replacement ran the
;;; recorded delivering designator; but the tree now shows the order in
;;; which things happen, with no node left behind that no longer runs.

(prolog:def-fact-group both-hands-rule-predicates ()
  (prolog:<- (task-transporting-siblings (?first-path ?first-delivering-path)
                                         (?second-path ?second-delivering-path))
    (top-level-name ?top-level-name)
    (top-level-path ?path)
    (task-transporting-action ?top-level-name ?path ?first-task ?_)
    (without-transformation ?first-task)
    (task-next-action ?first-task :transporting ?second-task)
    (task-transporting-action ?top-level-name ?path ?second-task ?_)
    (task-location-description-equal ?first-task ?second-task)
    (without-transformation ?second-task)
    (task-next-action ?first-task :fetching ?next-fetching)
    (subtask+ ?second-task ?next-fetching)
    (subtask ?first-task ?first-delivering)
    (task-type ?first-delivering :delivering)
    (subtask ?second-task ?second-delivering)
    (task-type ?second-delivering :delivering)
    (task-full-path ?first-task ?first-path)
    (task-full-path ?second-task ?second-path)
    (task-full-path ?first-delivering ?first-delivering-path)
    (task-full-path ?second-delivering ?second-delivering-path)))

(defun both-hands-rule (input-schema top-level-name)
  "The both-hands-rule: with the first solution of INPUT-SCHEMA, binding the
two arguments of task-transporting-siblings to (transport-path
delivering-path) each, move the first transport's delivery into the second
transport, after its own delivery, in the task tree of TOP-LEVEL-NAME.
Returns the moved node."
  (destructuring-bind ((first-path first-delivering-path) (second-path second-delivering-path))
      (query-arguments 'both-hands-rule (cut:lazy-car input-schema))
    (declare (ignore first-path))
    (let ((first-delivering (schema-node top-level-name first-delivering-path))
          (second-transport (schema-node top-level-name second-path))
          (second-delivering (schema-node top-level-name second-delivering-path)))
      (cpl:move-task-node first-delivering second-transport :after second-delivering))))

(register-transformation-rule both-hands-rule
                              '(task-transporting-siblings ?first-transport ?second-transport))
