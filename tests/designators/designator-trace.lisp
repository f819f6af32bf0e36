;;;; Tests of designators in execution traces: a saved task tree loads back with equal designators and exact poses.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(defun same-value-p (value other)
  "True when the designator property values VALUE and OTHER are the same:
designators alike (see `same-designator-p'), poses exactly equal, lists
element by element, anything else EQUAL."
  (cond ((desig:designator-p value) (and (desig:designator-p other) (same-designator-p value other)))
        ((typep value 'cl-tf:pose) (and (typep other 'cl-tf:pose) (equalp value other)))
        ((consp value) (and (consp other) (same-value-p (car value) (car other))
                            (same-value-p (cdr value) (cdr other))))
        (t (equal value other))))

(defun same-designator-p (designator other)
  "True when DESIGNATOR and OTHER have the same type, quantifier, properties,
timestamp, reference and effectiveness."
  (and (eq (desig:designator-type designator) (desig:designator-type other))
       (eq (desig:quantifier designator) (desig:quantifier other))
       (eql (desig:timestamp designator) (desig:timestamp other))
       (eq (desig:effective designator) (desig:effective other))
       (same-value-p (desig:properties designator) (desig:properties other))
       (or (eq (desig:designator-data designator) (desig:designator-data other))
           (same-value-p (desig:designator-data designator) (desig:designator-data other))
           (and (typep (desig:designator-data designator) 'desig:object-designator-data)
                (typep (desig:designator-data other) 'desig:object-designator-data)
                (eq (desig:object-identifier (desig:designator-data designator))
                    (desig:object-identifier (desig:designator-data other)))
                (equalp (desig:object-pose (desig:designator-data designator))
                        (desig:object-pose (desig:designator-data other)))))))

(cpl:def-top-level-cram-function traced-wiping (object target)
  (let ((?object object)
        (?target target))
    (exe:perform (desig:an action (type test-wiping) (object ?object)
                           (target (desig:a location (pose ?target)))))))

(test a-designator-survives-a-trace-save-and-load
  (let ((*tested-plan-calls* '())
        (object (desig:an object (type cup))))
    (desig:resolve-object-designator object :name :cup-1 :timestamp 2.5d0
                                            :pose (map-pose (/ 1d0 3) 0.7d0 0.9000000000000001d0))
    (with-temporary-directory (directory)
      (cpl:with-fresh-task-trees ()
        (traced-wiping (desig:current-desig object)
                       (cl-tf:make-pose-stamped "map" 1d0 (cl-tf:make-3d-vector 1 1 1)
                                                (cl-tf:euler->quaternion :az 0.3d0)))
        (let* ((tree (cpl:get-top-level-task-tree 'traced-wiping))
               (file (cpl:save-task-tree tree (merge-pathnames "trace.lisp" directory)))
               (loaded (cpl:load-task-tree file)))
          (flet ((goal-designator (tree)
                   (exe:perform-node-designator
                    (find-if #'exe:perform-node-p (cpl:flatten-task-tree tree)))))
            (let ((saved (goal-designator tree))
                  (restored (goal-designator loaded)))
              (is (typep restored 'desig:action-designator))
              (is (not (eq saved restored)))
              (is (same-designator-p saved restored))
              (let ((restored-object (desig:desig-prop-value restored :object)))
                (is (typep restored-object 'desig:object-designator))
                (is (desig:desig-equal restored-object (desig:parent restored-object)))
                (is (same-designator-p object (desig:parent restored-object)))
                (is (equalp (desig:object-pose (desig:reference object))
                            (desig:object-pose (desig:reference restored-object)))))
              (is (equal (desig:reference saved) (list 'test-wiping-plan
                                                       (desig:current-desig object))))
              (is (cpl:task-trees-equal tree loaded)))))))))

(defun test-self-plan (designator)
  "A plan that takes its own action designator."
  (desig:desig-prop-value designator :type))

(prolog:def-fact-group test-self-groundings (desig:action-grounding)
  (prolog:<- (desig:action-grounding ?designator (test-self-plan ?designator))
    (desig:desig-prop ?designator (:type :test-self))))

(cpl:def-top-level-cram-function traced-self ()
  (exe:perform (desig:an action (type test-self))))

(test a-grounding-holding-its-own-designator-survives-a-trace
  (with-temporary-directory (directory)
    (cpl:with-fresh-task-trees ()
      (is (eq :test-self (traced-self)))
      (let* ((tree (cpl:get-top-level-task-tree 'traced-self))
             (loaded (cpl:load-task-tree (cpl:save-task-tree tree (merge-pathnames "self.lisp" directory))))
             (designator (exe:perform-node-designator
                          (find-if #'exe:perform-node-p (cpl:flatten-task-tree loaded)))))
        (is (equal (list 'test-self-plan designator) (desig:reference designator)))))))
