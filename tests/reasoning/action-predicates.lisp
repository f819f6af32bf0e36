;;;; Tests of src/reasoning/action-predicates.lisp: actions, pairs of tasks, and the same answers from a trace.

(in-package #:cram-xform.reasoning.tests)

(def-suite action-predicates :in reasoning
  :description "task-specific-action and the pair-finding predicates.")

(in-suite action-predicates)

(prolog:def-fact-group reasoning-test-rules ()
  ;; The thesis' both-hands applicability predicate (section 3.1.4), with the
  ;; top-level name and path as arguments instead of the transformation
  ;; framework's top-level-name and top-level-path, and its goals ordered so
  ;; that the second transport comes from the index of equal locations.
  (prolog:<- (test-transporting-siblings ?top-level-name ?path
                                         (?first-path ?first-fetching-desig)
                                         (?second-path ?first-delivering-desig))
    (task-transporting-action ?top-level-name ?path ?first-task ?_)
    (without-replacement ?first-task)
    (task-location-description-equal ?first-task ?second-task)
    (task-transporting-action ?top-level-name ?path ?second-task ?_)
    (not (== ?first-task ?second-task))
    (without-replacement ?second-task)
    (task-full-path ?first-task ?first-path)
    (task-full-path ?second-task ?second-path)
    (task-fetching-action ?top-level-name ?first-path ?_ ?first-fetching-desig)
    (task-delivering-action ?top-level-name ?first-path ?_ ?first-delivering-desig)))

(defparameter *fixture-path* '((cpl:top-level three-transports))
  "The path of the fixture's top-level plan.")

(test task-specific-action-finds-the-actions-of-a-type-under-a-path
  (with-three-transports (tree)
    (let ((transports (transport-nodes tree)))
      (is (equal transports (values-of '?task '(task-specific-action three-transports ?path :transporting ?task ?_)
                                       `((?path . ,*fixture-path*)))))
      (is (equal (mapcar #'exe:perform-node-designator transports)
                 (values-of '?desig '(task-transporting-action three-transports ?path ?_ ?desig)
                            `((?path . ,*fixture-path*)))))
      (is (= 6 (length (solutions '(task-navigating-action three-transports nil ?_ ?_)))))
      (let ((cup (third transports)))
        (is (equal (remove nil (mapcar #'cram-xform.reasoning:task-action-type (cpl:flatten-task-tree cup)))
                   (values-of '?type '(task-specific-action three-transports ?path ?type ?_ ?_)
                              `((?path . ,(cpl:task-tree-node-path cup))))))
        (is (equal (list (first (cpl:task-tree-node-children cup)))
                   (values-of '?task '(task-fetching-action three-transports ?path ?task ?_)
                              `((?path . ,(cpl:task-tree-node-path cup))))))
        (is (equal '(:transporting) (values-of '?type '(task-specific-action three-transports nil ?type ?cup ?_)
                                               `((?cup . ,cup)))))
        (is (null (solutions '(task-delivering-action three-transports ?path ?task ?_)
                             `((?path . ,(cpl:task-tree-node-path (first (cpl:task-tree-node-children cup)))))))))
      (is (null (solutions '(task-transporting-action three-transports ((no such part)) ?_ ?_))))
      (is (null (solutions '(task-transporting-action no-such-plan nil ?_ ?_)))))))

(test the-thesis-path-of-the-top-level-plan-finds-its-transports
  (with-three-transports (tree)
    (is (equal (transport-nodes tree)
               (values-of '?task '(task-specific-action three-transports ((three-transports))
                                   :transporting ?task ?_))))))

(test task-type-reads-the-action-type
  (with-three-transports (tree)
    (is (equal '(:transporting) (values-of '?type '(task-type ?t ?type) `((?t . ,(first (transport-nodes tree)))))))
    (is (null (solutions '(task-type ?t ?type) `((?t . ,(top-level-node tree))))))))

(test transports-from-equal-locations-pair-up-through-the-index
  (with-three-transports (tree)
    (destructuring-bind (cereal milk cup) (transport-nodes tree)
      (is (equal (list cereal milk cup)
                 (values-of '?other '(task-location-description-equal ?t ?other) `((?t . ,milk)))))
      (is (= 6 (length (solutions '(and (task-transporting-action three-transports nil ?a ?_)
                                        (task-location-description-equal ?a ?b)
                                        (not (== ?a ?b)))))))
      (is (= 1 (length (solutions '(task-location-description-equal ?a ?b) `((?a . ,cereal) (?b . ,cup))))))
      (is (null (solutions '(task-object-description-equal ?a ?b) `((?a . ,cereal) (?b . ,cup)))))
      (is (equal (list milk) (values-of '?other '(task-object-description-equal ?t ?other) `((?t . ,milk))))))))

(test targets-within-the-threshold-are-nearby
  (with-three-transports (tree)
    (destructuring-bind (cereal milk cup) (transport-nodes tree)
      (is (equal '(0.5d0) (values-of '?d '(location-distance-threshold ?d))))
      (is (equal (list cereal milk)
                 (values-of '?other '(and (location-distance-threshold ?d) (task-targets-nearby ?t ?other ?d))
                            `((?t . ,milk)))))
      (is (equal (list cup) (values-of '?other '(task-targets-nearby ?t ?other 0.5) `((?t . ,cup)))))
      (is (= 1 (length (solutions '(task-nearby ?a ?b 0.5 :target) `((?a . ,cereal) (?b . ,milk))))))
      (is (null (solutions '(task-nearby ?a ?b 0.5 :target) `((?a . ,cereal) (?b . ,cup))))))))

(test targets-of-different-heights-near-in-the-plane-are-nearby
  ;; Cereal and milk 0.4 m apart in the plane, 0.64 m in space.
  (let ((*fixture-targets* '((:breakfast-cereal 1 1 0.9) (:milk 1 1.4 1.4) (:cup 3 1 1))))
    (with-three-transports (tree)
      (destructuring-bind (cereal milk cup) (transport-nodes tree)
        (is (equal (list cereal milk) (values-of '?other '(task-targets-nearby ?t ?other 0.5) `((?t . ,cereal)))))
        (is (= 1 (length (solutions '(task-targets-nearby ?a ?b 0.5) `((?a . ,milk) (?b . ,cereal))))))
        (is (null (solutions '(task-targets-nearby ?a ?b 0.5) `((?a . ,milk) (?b . ,cup)))))
        (is (= 1 (length (solutions '(task-nearby ?a ?b 0.5 :target) `((?a . ,cereal) (?b . ,milk))))))))))

(test the-both-hands-predicate-finds-transports-from-the-same-location
  (with-three-transports (tree)
    (let ((solutions (solutions '(test-transporting-siblings three-transports ?path ?first ?second)
                                `((?path . ,*fixture-path*)))))
      (is (= 6 (length solutions)))
      (destructuring-bind (first-path fetching) (cut:var-value '?first (first solutions))
        (is (equal (cpl:task-tree-node-path (first (transport-nodes tree))) first-path))
        (is (eq :fetching (desig:desig-prop-value fetching :type))))
      (destructuring-bind (second-path delivering) (cut:var-value '?second (first solutions))
        (is (equal (cpl:task-tree-node-path (second (transport-nodes tree))) second-path))
        (is (eq :delivering (desig:desig-prop-value delivering :type)))))))

(defun comparable (term)
  "TERM with nodes replaced by their paths and designators by their
properties, so that answers from two trees can be compared with EQUAL."
  (cond ((cpl:task-tree-node-p term) (list :node (cpl:task-tree-node-path term)))
        ((desig:designator-p term) (list :designator (comparable (desig:properties term))))
        ((cl-tf:pose-p term) (list :pose (cl-tf:pose->list term)))
        ((consp term) (cons (comparable (car term)) (comparable (cdr term))))
        (t term)))

(defparameter *trace-queries*
  '((top-level-task three-transports ?root)
    (task three-transports nil ?task)
    (and (task three-transports nil ?task) (task-full-path ?task ?path))
    (and (task three-transports nil ?task) (subtask ?task ?sub))
    (and (task three-transports nil ?task) (subtask+ ?task ?sub))
    (and (task three-transports nil ?task) (parent+ ?task ?parent))
    (and (task three-transports nil ?task) (task-sibling ?task ?sibling))
    (and (task three-transports nil ?task) (task-next-sibling ?task ?next))
    (and (task three-transports nil ?task) (task-previous-sibling ?task ?previous))
    (and (task three-transports nil ?task) (task-parameter ?task ?parameter))
    (and (task three-transports nil ?task) (task-status ?task ?status) (task-outcome ?task ?outcome))
    (and (task three-transports nil ?task) (task-created-at ?task ?created) (task-ended-at ?task ?ended))
    (and (task three-transports nil ?task) (without-replacement ?task) (task-type ?task ?type))
    (and (task three-transports nil ?task) (task-full-path ?task ?path) (task-of-path ?path ?same))
    (task-specific-action three-transports nil ?type ?task ?designator)
    (task-transporting-action three-transports ((cpl:top-level three-transports)) ?task ?designator)
    (task-fetching-action three-transports nil ?task ?designator)
    (task-delivering-action three-transports nil ?task ?designator)
    (task-navigating-action three-transports nil ?task ?designator)
    (and (task-transporting-action three-transports nil ?a ?_) (task-location-description-equal ?a ?b))
    (and (task-transporting-action three-transports nil ?a ?_) (task-object-description-equal ?a ?b))
    (and (task-transporting-action three-transports nil ?a ?_) (task-targets-nearby ?a ?b 0.5))
    (test-transporting-siblings three-transports ((cpl:top-level three-transports)) ?first ?second))
  "Queries covering every predicate, asked of the live tree and of its trace.")

(defun comparable-answers ()
  "The answers to *TRACE-QUERIES* from the current tree of the fixture plan."
  (mapcar (lambda (query) (comparable (solutions query))) *trace-queries*))

(test a-trace-saved-and-loaded-gives-the-same-answers
  (with-three-transports (tree)
    (cram-xform.tests:with-temporary-directory (directory)
      (let ((file (merge-pathnames "three-transports.trace" directory))
            (live (comparable-answers)))
        (cpl:save-task-tree tree file)
        (cpl:register-top-level-task-tree 'three-transports (cpl:load-task-tree file))
        (is (not (eq tree (cpl:get-top-level-task-tree 'three-transports))))
        (let ((loaded (comparable-answers)))
          (loop for query in *trace-queries*
                for live-answers in live
                for loaded-answers in loaded
                do (is (equal live-answers loaded-answers) "~s answers differently from the trace" query)
                   (is (consp live-answers) "~s has no answer" query)))))))
