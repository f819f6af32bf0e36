;;;; Tests of src/transformation/tray-rule.lisp: transports from one place to nearby targets put their objects on a tray, which is carried to the targets.

(in-package #:cram-xform.transformation.tests)

(def-suite tray-rule :in transformation
  :description "The tray-rule.")

(in-suite tray-rule)

(defun transports-in-a-row (spacing count)
  "COUNT fixture transports from the sink to targets SPACING metres apart in a row."
  (loop for type in '(:spoon :breakfast-cereal :milk :cup :bowl)
        for index below count
        collect (list type :sink -0.9d0 (+ 1d0 (* index spacing)))))

(defun tray-transports (plan)
  "The transports the tray-rule would put on the tray in PLAN."
  (plt:with-top-level-plan (plan)
    (plt::carrier-transports (plt:rule-input-schema 'plt:tray-rule plan) plan)))

(test the-anchor-with-the-most-nearby-transports-takes-them-up-to-the-tray-s-capacity
  (with-fixture-plan (fixture-transports (transports-in-a-row 0.4d0 4))
    (let ((transports (cpl:task-tree-node-children (plan-node 'fixture-transports))))
      (is (= 6 (length (cut:force-ll (plt:rule-input-schema 'plt:tray-rule 'fixture-transports))))
          "a solution for each ordered pair of neighbours within the threshold")
      (is (equal (subseq transports 0 3) (tray-transports 'fixture-transports))
          "the second transport's target has two others within 0.5 m, the first's one")))
  (with-fixture-plan (fixture-transports (transports-in-a-row 0.1d0 5))
    (is (= plt:*carrier-capacity* (length (tray-transports 'fixture-transports))))))

(test transports-far-apart-from-different-places-or-alone-get-no-tray
  (with-fixture-plan (fixture-transports (transports-in-a-row 0.6d0 3))
    (is (null (plt:rule-input-schema 'plt:tray-rule 'fixture-transports))))
  (with-fixture-plan (fixture-transports '((:cup :sink -0.9d0 1d0) (:milk :stove -0.9d0 1.2d0)))
    (is (null (plt:rule-input-schema 'plt:tray-rule 'fixture-transports))))
  (with-fixture-plan (fixture-transports '((:cup :sink -0.9d0 1d0)))
    (is (null (plt:rule-input-schema 'plt:tray-rule 'fixture-transports))))
  (with-fixture-plan (fixture-transports '((:cup :sink -0.9d0 1d0) (:milk :sink -0.9d0 1.2d0)
                                           (:tray :sink -0.9d0 1.4d0)))
    (is (null (plt:rule-input-schema 'plt:tray-rule 'fixture-transports))
        "the plan carries the tray already")))

(defun performed-designator (node)
  "The designator the perform node NODE performed."
  (cram-xform.reasoning:task-designator node))

(test the-tray-rule-replaces-the-deliveries-and-inserts-the-tray-s-search-and-transport
  (with-fixture-plan (fixture-transports (transports-in-a-row 0.3d0 4))
    (let ((transports (cpl:task-tree-node-children (plan-node 'fixture-transports))))
      (plt:with-rule-registry (:only '(plt:tray-rule))
        (is (eq 'plt:tray-rule (plt:apply-rules 'fixture-transports)))
        (is (null (plt:apply-rules 'fixture-transports)) "there is one tray"))
      (destructuring-bind (first second third tray fourth) (cpl:task-tree-node-children
                                                            (plan-node 'fixture-transports))
        (is (equal transports (list first second third fourth)))
        (is (equal '(:fetching :searching :delivering)
                   (mapcar #'cram-xform.reasoning:task-action-type (cpl:task-tree-node-children first))))
        (let ((search (second (cpl:task-tree-node-children first))))
          (is-true (cpl:task-tree-node-inserted-p search))
          (is (eq :tray (object-type (performed-designator search))))
          (is (equal (desig:properties (desig:desig-prop-value (performed-designator first) :location))
                     (desig:properties (desig:desig-prop-value (performed-designator search) :location)))
              "the tray is looked for where the objects are taken from"))
        (dolist (transport (list first second third))
          (is (cpl:task-tree-node-code-replacements (third-or-second-delivery transport))))
        (is (null (cpl:task-tree-node-code-replacements (second (cpl:task-tree-node-children fourth)))))
        (is-true (cpl:task-tree-node-inserted-p tray))
        (is (eq :transporting (cram-xform.reasoning:task-action-type tray)))
        (is (eq :tray (object-type (performed-designator tray))))
        (is (eq (desig:desig-prop-value (performed-designator (second (cpl:task-tree-node-children first)))
                                        :object)
                (desig:desig-prop-value (performed-designator tray) :object))
            "the tray found is the tray carried")))))

(defun third-or-second-delivery (transport)
  "The delivering child of TRANSPORT."
  (find :delivering (cpl:task-tree-node-children transport) :key #'cram-xform.reasoning:task-action-type))

(test the-tray-goes-where-its-places-come-closest-to-the-targets
  (let* ((yaw-pi (cl-tf:axis-angle->quaternion (cl-tf:make-3d-vector 0 0 1) pi))
         (types '(:spoon :breakfast-cereal :milk))
         (surface 0.84d0)
         (targets (loop for type in types
                        for y in '(1.3d0 1.55d0 1.8d0)
                        collect (cram-xform.robot:standing-pose type surface -0.9d0 y :yaw pi)))
         (pose (plt:carrier-target-pose targets types)))
    (is (< (cl-tf:angle-between-quaternions yaw-pi (cl-tf:orientation pose)) 1d-9)
        "turned like the first target")
    (is (< (abs (- (cl-tf:z (cl-tf:origin pose))
                   (+ surface (cram-xform.robot:object-type-bottom-height :tray))))
           1d-9)
        "standing on the targets' surface")
    (is (< (abs (- 1.55d0 (cl-tf:y (cl-tf:origin pose)))) 1d-9))
    (let ((places (loop for type in types
                        for index from 0
                        collect (cram-xform.robot:object-relative->map
                                 pose (cram-xform.robot:tray-slot-pose index type)))))
      (is (< (abs (reduce #'+ (mapcar (lambda (place target)
                                         (- (cl-tf:x (cl-tf:origin place)) (cl-tf:x (cl-tf:origin target))))
                                       places targets)))
             1d-9)
          "the places' offsets from the targets along the row cancel out")
      (is-true (every (lambda (place target)
                        (< (cl-tf:v-dist (cl-tf:origin place) (cl-tf:origin target))
                           cram-xform.scenarios:*goal-position-tolerance*))
                      places targets)))))

;;; Scenarios.

(test on-recorded-scenario-3-the-tray-rule-takes-the-two-counter-transports
  (let ((run (recorded-run 3)))
    (with-recorded-plan (plan run)
      (is (equal (subseq (cpl:task-tree-node-children (run-top-node run)) 0 2)
                 (tray-transports plan))))))

(test on-recorded-scenario-1-the-tray-rule-takes-three-of-the-four-transports
  (let ((run (recorded-run 1)))
    (with-recorded-plan (plan run)
      (is (equal '(:spoon :breakfast-cereal :milk)
                 (mapcar (lambda (transport) (object-type (performed-designator transport)))
                         (tray-transports plan)))))))

(test on-recorded-scenario-2-the-tray-rule-finds-nothing
  (with-recorded-plan (plan (recorded-run 2))
    (is (null (plt:rule-input-schema 'plt:tray-rule plan)))))

(test scenario-3-transformed-carries-the-counter-objects-on-the-tray-and-reaches-its-goal
  (let ((run (record-run 3)))
    (with-recorded-plan (plan run)
      (plt:with-rule-registry (:only '(plt:tray-rule))
        (is (= 1 (length (plt:apply-rules-until-none-applies plan))))))
    (let ((transformed (run-transformed run)))
      (is-true (run-passed-p transformed) "~a ~a" (cram-xform.scenarios:scenario-run-goal-check transformed)
               (cram-xform.scenarios:scenario-run-failure transformed))
      (is (equal '((:fetching :breakfast-cereal) (:searching :tray) (:delivering :breakfast-cereal)
                   (:fetching :spoon) (:delivering :spoon)
                   (:fetching :tray) (:delivering :tray))
                 (subseq (step-sequence (run-top-node transformed) '(:fetching :delivering :searching))
                         0 7))))))

(test scenario-1-transformed-carries-its-three-objects-on-the-tray-and-reaches-its-goal
  (let ((run (record-run 1 :items 3)))
    (is-true (run-passed-p run))
    (with-recorded-plan (plan run)
      (plt:with-rule-registry (:only '(plt:tray-rule))
        (is (= 1 (length (plt:apply-rules-until-none-applies plan))))))
    (let ((transformed (run-transformed run)))
      (is-true (run-passed-p transformed) "~a ~a" (cram-xform.scenarios:scenario-run-goal-check transformed)
               (cram-xform.scenarios:scenario-run-failure transformed))
      (is (equal '((:fetching :breakfast-cereal) (:searching :tray) (:delivering :breakfast-cereal)
                   (:fetching :milk) (:delivering :milk) (:fetching :cup) (:delivering :cup)
                   (:fetching :tray) (:delivering :tray))
                 (step-sequence (run-top-node transformed) '(:fetching :delivering :searching))))
      (dolist (result (cram-xform.scenarios:goal-check-results
                       (cram-xform.scenarios:scenario-run-goal-check transformed)))
        (is (< 0.005d0 (cram-xform.scenarios:object-goal-result-height-error result) 0.05d0)
            "~a stands on the tray, not on the island" (cram-xform.scenarios:object-goal-result-object result))))))

(test scenario-1-transformed-reaches-its-goal-with-2-3-and-4-items-over-several-seeds
  (dolist (items '(2 3 4))
    (loop for seed from 1 to 4
          do (let ((run (record-run 1 :items items :seed seed)))
               (with-recorded-plan (plan run)
                 (plt:with-rule-registry (:only '(plt:tray-rule))
                   (is (= 1 (length (plt:apply-rules-until-none-applies plan))))))
               (let ((transformed (run-transformed run :seed (+ 100 seed))))
                 (is-true (run-passed-p transformed) "~d items, seed ~d: ~a ~a" items seed
                          (cram-xform.scenarios:scenario-run-goal-check transformed)
                          (cram-xform.scenarios:scenario-run-failure transformed))
                 (is (= (min items plt:*carrier-capacity*)
                        (count-if (lambda (result)
                                    (< 0.005d0 (cram-xform.scenarios:object-goal-result-height-error result) 0.05d0))
                                  (cram-xform.scenarios:goal-check-results
                                   (cram-xform.scenarios:scenario-run-goal-check transformed))))
                     "~d items, seed ~d: not as many objects as the tray takes stand on it" items seed))))))
