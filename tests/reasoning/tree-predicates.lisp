;;;; Tests of src/reasoning/tree-predicates.lisp: each structural predicate on the three-transport tree.

(in-package #:cram-xform.reasoning.tests)

(def-suite tree-predicates :in reasoning
  :description "top-level-task, task, subtask, siblings, paths, status and times.")

(in-suite tree-predicates)

(defparameter *top-level-path* '((cpl:top-level three-transports))
  "The path of the fixture's top-level plan.")

(test top-level-task-relates-names-and-roots
  (with-three-transports (tree)
    (is (equal (list tree) (values-of '?root '(top-level-task three-transports ?root))))
    (is (equal '(three-transports) (values-of '?name '(top-level-task ?name ?root) `((?root . ,tree)))))
    (is (equal '(three-transports) (values-of '?name '(top-level-task ?name ?_))))
    (is (null (solutions '(top-level-task no-such-plan ?root))))
    (is (equal (list (top-level-node tree)) (values-of '?top '(and (top-level-task three-transports ?root)
                                                                   (subtask ?root ?top)))))))

(test task-full-path-and-task-of-path-are-inverse
  (with-three-transports (tree)
    (let* ((milk (second (transport-nodes tree)))
           (path (cpl:task-tree-node-path milk)))
      (is (equal (list path) (values-of '?path '(task-full-path ?task ?path) `((?task . ,milk)))))
      (is (equal (list milk) (values-of '?task '(task-of-path ?path ?task) `((?path . ,path)))))
      (is (equal (list milk) (values-of '?task '(task-of-path three-transports ?path ?task) `((?path . ,path)))))
      (is (equal (list milk) (values-of '?task '(task-full-path ?task ?path) `((?path . ,path)))))
      (is (null (solutions '(task-of-path ((no such)) ?task)))))))

(test task-enumerates-a-subtree-in-tree-order
  (with-three-transports (tree)
    (is (equal (cpl:flatten-task-tree tree) (values-of '?task '(task three-transports nil ?task))))
    (let ((cup (third (transport-nodes tree))))
      (is (equal (cpl:flatten-task-tree cup)
                 (values-of '?task '(task three-transports ?path ?task)
                            `((?path . ,(cpl:task-tree-node-path cup))))))
      (is (= 1 (length (solutions '(task three-transports ?path ?cup)
                                  `((?path . ,*top-level-path*) (?cup . ,cup)))))))
    (is (null (solutions '(task ?unbound nil ?task))))))

(test subtasks-descendants-and-ancestors
  (with-three-transports (tree)
    (let* ((top (top-level-node tree))
           (cereal (first (transport-nodes tree)))
           (fetch (first (cpl:task-tree-node-children cereal))))
      (is (equal (transport-nodes tree) (values-of '?sub '(subtask ?top ?sub) `((?top . ,top)))))
      (is (equal (list top) (values-of '?parent '(subtask ?parent ?cereal) `((?cereal . ,cereal)))))
      (is (equal (rest (cpl:flatten-task-tree cereal))
                 (values-of '?sub '(subtask+ ?cereal ?sub) `((?cereal . ,cereal)))))
      (is (equal (list cereal top tree) (values-of '?ancestor '(subtask+ ?ancestor ?fetch) `((?fetch . ,fetch)))))
      (is (equal (list cereal top tree) (values-of '?ancestor '(parent+ ?fetch ?ancestor) `((?fetch . ,fetch)))))
      (is (= 1 (length (solutions '(parent+ ?fetch ?top) `((?fetch . ,fetch) (?top . ,top))))))
      (is (null (solutions '(subtask ?a ?b)))))))

(test siblings-next-and-previous
  (with-three-transports (tree)
    (destructuring-bind (cereal milk cup) (transport-nodes tree)
      (is (equal (list milk cup) (values-of '?s '(task-sibling ?t ?s) `((?t . ,cereal)))))
      (is (equal (list milk) (values-of '?n '(task-next-sibling ?t ?n) `((?t . ,cereal)))))
      (is (equal (list milk) (values-of '?n '(task-next-sibling three-transports ?t ?n) `((?t . ,cereal)))))
      (is (null (solutions '(task-next-sibling ?t ?n) `((?t . ,cup)))))
      (is (equal (list milk) (values-of '?p '(task-previous-sibling ?t ?p) `((?t . ,cup)))))
      (is (equal (list cereal) (values-of '?p '(task-next-sibling ?p ?t) `((?t . ,milk))))))))

(test parameters-status-results-and-times
  (with-three-transports (tree)
    (let ((cereal (first (transport-nodes tree))))
      (is (equal (list (exe:perform-node-designator cereal))
                 (values-of '?d '(task-parameter ?t ?d) `((?t . ,cereal)))))
      (is (equal '(:succeeded) (values-of '?s '(task-status ?t ?s) `((?t . ,cereal)))))
      (is (equal '(:succeeded) (values-of '?o '(task-outcome ?t ?o) `((?t . ,cereal)))))
      (is (null (solutions '(task-error ?t ?e) `((?t . ,cereal)))))
      (is (equal (list (exe:perform-node-designator cereal))
                 (values-of '?r '(task-result ?t ?r) `((?t . ,cereal)))))
      (let ((times (first (solutions '(and (task-created-at ?t ?created) (task-started-at ?t ?started)
                                          (task-ended-at three-transports ?t ?ended))
                                    `((?t . ,cereal))))))
        (is (<= (cut:var-value '?created times) (cut:var-value '?started times) (cut:var-value '?ended times)))))))

(test without-replacement-holds-until-a-task-is-replaced
  (with-three-transports (tree)
    (let ((milk (second (transport-nodes tree))))
      (is (= 3 (length (solutions '(and (task-transporting-action three-transports ?path ?t ?_)
                                        (without-replacement ?t))
                                  `((?path . ,*top-level-path*))))))
      (cpl:replace-task-code '(replaced) (lambda (designator) designator)
                             (cpl:task-tree-node-path milk) tree)
      (is (equal (list (first (transport-nodes tree)) (third (transport-nodes tree)))
                 (values-of '?t '(and (task-transporting-action three-transports ?path ?t ?_)
                                      (without-replacement ?t))
                            `((?path . ,*top-level-path*))))))))
