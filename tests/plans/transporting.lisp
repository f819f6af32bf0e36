;;;; Tests of src/plans/transporting.lisp: fetching then delivering, and the top-level plan of thesis section 2.2.6.

(in-package #:cram-xform.plans.tests)

(def-suite transporting :in plans :description "The transporting plan.")

(in-suite transporting)

(defun thesis-target (object-type)
  "The distinct place on the kitchen island of each object of the thesis' example."
  (ecase object-type
    (:breakfast-cereal (cl-tf:make-3d-vector -0.9d0 1.4d0 (+ (island-height) 0.15d0)))
    (:milk (cl-tf:make-3d-vector -0.9d0 1.7d0 (+ (island-height) 0.1d0)))
    (:cup (cl-tf:make-3d-vector -0.9d0 2.0d0 (+ (island-height) 0.05d0)))))

;;; Thesis section 2.2.6, as written but for the package prefixes and a
;;; target pose of each object's own.
(cpl:def-top-level-cram-function my-top-level ()
  (dolist (?object-type '(:breakfast-cereal :milk :cup))
    (exe:perform (desig:an action
                           (type transporting)
                           (object
                            (desig:an object
                                      (type ?object-type)))
                           (location
                            (desig:a location
                                     (on "CounterTop")
                                     (name "iai_kitchen_sink_area_counter_top")))
                           (target
                            (desig:a location
                                     (pose (cl-tf:make-pose-stamped
                                            "map" 0.0
                                            (thesis-target ?object-type)
                                            (cl-tf:make-quaternion 0 0 0 1)))))))))

(test the-thesis-top-level-plan-transports-three-objects-to-their-places
  (with-plan-world (:counter)
    (my-top-level)
    (loop for (name type) in '((:breakfast-cereal-1 :breakfast-cereal) (:milk-1 :milk) (:cup-1 :cup))
          do (is (< (planar-distance-to name (cl-tf:make-pose (thesis-target type) (cl-tf:make-identity-rotation)))
                    0.005d0)
                 "~a is not at its place" name)
             (is (btr:stable-p btr:*current-bullet-world* name)))))

(test the-thesis-query-finds-the-top-level-task-and-its-subtask
  (with-plan-world (:counter)
    (my-top-level)
    (let* ((solutions (cut:force-ll (prolog:prolog '(and (top-level-task my-top-level ?root)
                                                        (subtask ?root ?sub)))))
           (root (cut:var-value '?root (first solutions)))
           (top-level (cut:var-value '?sub (first solutions))))
      ;; The root has but one child, the top-level plan.
      (is (= 1 (length solutions)))
      (is (eq (cpl:get-top-level-task-tree 'my-top-level) root))
      (is (equal '(cpl:top-level my-top-level) (cpl:task-tree-node-path-part top-level)))
      ;; Its subtasks are the three transports, each with its object's type.
      (let ((transports (mapcar (lambda (bindings) (cut:var-value '?transport bindings))
                                (cut:force-ll (prolog:prolog `(subtask ,top-level ?transport))))))
        (is (equal '(:transporting :transporting :transporting) (mapcar #'node-action-type transports)))
        (is (equal '(:breakfast-cereal :milk :cup)
                   (mapcar (lambda (node)
                             (desig:desig-prop-value
                              (desig:desig-prop-value (exe:perform-node-designator node) :object) :type))
                           transports)))))))

(test transporting-is-fetching-then-delivering
  (with-plan-world (:counter)
    (let ((?target (island-pose :milk -0.9d0 1.7d0))
          (?milk (desig:an object (type milk))))
      (with-plan-run (value tree failure)
          (exe:perform (desig:an action (type transporting) (object ?milk) (location (counter-location))
                                 (target (desig:a location (pose ?target)))))
        (is (null failure))
        (is-true (eq ?milk value))
        (let ((outline (action-outline tree)))
          (is (equal '(:transporting) (mapcar #'first outline)))
          (is (equal '(:fetching :delivering) (mapcar #'first (rest (first outline))))))))))
