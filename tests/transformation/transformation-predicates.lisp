;;;; Tests of src/transformation/transformation-predicates.lisp: untransformed tasks, execution order and equal properties.

(in-package #:cram-xform.transformation.tests)

(def-suite transformation-predicates :in transformation
  :description "The predicates the rules' queries use.")

(in-suite transformation-predicates)

(defun holds-p (query &rest bindings)
  "True when QUERY has a solution with BINDINGS, a plist of ?variables and values."
  (and (prolog:prolog query (loop for (variable value) on bindings by #'cddr
                                  collect (cons variable value)))
       t))

(defun fixture-transport-nodes ()
  "The transport nodes of the fixture-transports plan, in order."
  (cpl:task-tree-node-children (plan-node 'fixture-transports)))

(test without-transformation-holds-until-a-task-or-something-below-it-is-changed
  (with-fixture-plan (fixture-transports *four-transports*)
    (destructuring-bind (first second third fourth) (fixture-transport-nodes)
      (is-true (every (lambda (node) (holds-p '(without-transformation ?t) '?t node))
                      (list first second third fourth)))
      (cpl:replace-task-code '(nothing) (lambda (designator) designator)
                             (second (cpl:task-tree-node-children first)))
      (is-false (holds-p '(without-transformation ?t) '?t first) "a replacement below it")
      (cpl:insert-task-node second exe:*perform-form*
                            (exe:perform-code (fixture-action :type :noting :note :x)))
      (is-false (holds-p '(without-transformation ?t) '?t second) "a node inserted below it")
      (is-true (holds-p '(without-transformation ?t) '?t third))
      (is-false (holds-p '(without-transformation ?t) '?t :not-a-node))
      (is-false (holds-p '(without-transformation ?t) '?t (tree-of 'fixture-transports)))
      (performed 'fixture-transports (subseq *four-transports* 0 3))
      (is-false (holds-p '(without-transformation ?t) '?t fourth) "not reached by the latest run"))))

(test without-transformation-sees-what-an-applied-rule-moved-out
  (with-fixture-plan (fixture-transports *four-transports*)
    (destructuring-bind (first second &rest others) (fixture-transport-nodes)
      (declare (ignore others))
      (plt:with-rule-registry (:only '(plt:both-hands-rule))
        (plt:apply-rules 'fixture-transports))
      (is (equal '(:fetching) (mapcar #'cram-xform.reasoning:task-action-type
                                      (cpl:task-tree-node-children first))))
      (is-false (holds-p '(without-transformation ?t) '?t first)
                "the transport its delivery left has no replacement and nothing inserted below")
      (is-false (holds-p '(without-transformation ?t) '?t second)))))

(test without-transformation-sees-edits-made-outside-apply-rules
  (with-fixture-plan (fixture-transports *four-transports*)
    (destructuring-bind (first second third &rest others) (fixture-transport-nodes)
      (declare (ignore others))
      (cpl:remove-task-node (second (cpl:task-tree-node-children first)))
      (is-false (holds-p '(without-transformation ?t) '?t first) "its delivery was removed")
      (cpl:move-task-node (first (cpl:task-tree-node-children second)) third)
      (is-false (holds-p '(without-transformation ?t) '?t second) "its fetch was moved away")
      (is-false (holds-p '(without-transformation ?t) '?t third) "a node was moved in")
      (is-true (holds-p '(without-transformation ?t) '?t (fourth (fixture-transport-nodes)))))))

(test task-precedes-follows-the-order-tasks-run-in
  (with-fixture-plan (fixture-transports *four-transports*)
    (destructuring-bind (first second &rest others) (fixture-transport-nodes)
      (declare (ignore others))
      (let ((first-delivery (second (cpl:task-tree-node-children first)))
            (second-fetch (first (cpl:task-tree-node-children second))))
        (is-true (holds-p '(task-precedes ?a ?b) '?a first '?b second))
        (is-false (holds-p '(task-precedes ?a ?b) '?a second '?b first))
        (is-true (holds-p '(task-precedes ?a ?b) '?a first-delivery '?b second-fetch))
        (is-false (holds-p '(task-precedes ?a ?b) '?a first '?b first-delivery) "it holds it")
        (is-false (holds-p '(task-precedes ?a ?b) '?a first '?b first))
        (is-false (holds-p '(task-precedes ?a ?b) '?a first))
        (cpl:move-task-node first-delivery second)
        (is-true (holds-p '(task-precedes ?a ?b) '?a second-fetch '?b first-delivery)
                 "a moved node runs at its new place")))))

(defun next-action (task type)
  "The value of ?next in (task-next-action TASK TYPE ?next), or NIL."
  (let ((solution (cut:lazy-car (prolog:prolog '(task-next-action ?task ?type ?next)
                                               `((?task . ,task) (?type . ,type))))))
    (and solution (cut:var-value '?next solution))))

(test task-next-action-is-the-first-action-of-a-type-after-a-task-s-subtree
  (with-fixture-plan (fixture-transports *four-transports*)
    (destructuring-bind (first second third fourth) (fixture-transport-nodes)
      (is (eq second (next-action first :transporting)))
      (is (eq (first (cpl:task-tree-node-children second)) (next-action first :fetching))
          "not the fetch below the task itself")
      (is (null (next-action (plan-node 'fixture-transports) :fetching))
          "the plan's node holds every action: none comes after it")
      (is (eq fourth (next-action third :transporting)))
      (is (null (next-action fourth :transporting)))
      (is (null (next-action (first (cpl:task-tree-node-children first)) :noting)))
      (cpl:move-task-node first (plan-node 'fixture-transports) :after third)
      (is (eq first (next-action third :transporting)) "a moved transport runs at its new place")
      (is (eq fourth (next-action first :transporting))))))

(test task-property-description-equal-compares-a-property-s-description
  (with-fixture-plan (fixture-transports '((:cup :sink 0 0) (:milk :sink 1 1) (:bowl :stove 0 0)))
    (destructuring-bind (cup milk bowl) (fixture-transport-nodes)
      (is-true (holds-p '(task-property-description-equal ?a ?b :location) '?a cup '?b milk))
      (is-false (holds-p '(task-property-description-equal ?a ?b :location) '?a cup '?b bowl))
      (is-false (holds-p '(task-property-description-equal ?a ?b :object) '?a cup '?b milk))
      (is-false (holds-p '(task-property-description-equal ?a ?b :container) '?a cup '?b milk)
                "neither has the property"))))
