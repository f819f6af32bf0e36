;;;; Tests of scenarios/thesis-scenarios.lisp: the thesis' scenarios 1 to 3 succeed, with the task trees of Figures 3.4 to 3.6.

(in-package #:cram-xform.scenarios.tests)

(def-suite thesis-scenarios :in scenarios :description "The thesis' scenarios.")

(in-suite thesis-scenarios)

(defun run-passes (run)
  "Check that RUN ended without a failure and passed its goal check."
  (is (null (cram-xform.scenarios:scenario-run-failure run))
      "~a failed: ~a" run (cram-xform.scenarios:scenario-run-failure run))
  (is (cram-xform.scenarios:goal-check-passed-p (cram-xform.scenarios:scenario-run-goal-check run))
      "~a: ~a" run (cram-xform.scenarios:scenario-run-goal-check run)))

(test scenario-1-transports-four-objects-with-fetching-and-delivering-below-each
  (let ((run (cram-xform.scenarios:run-scenario 1 :seed 1)))
    (run-passes run)
    (is (equal '((:transporting (:fetching) (:delivering))
                 (:transporting (:fetching) (:delivering))
                 (:transporting (:fetching) (:delivering))
                 (:transporting (:fetching) (:delivering)))
               (mapcar (lambda (outline)
                         (cons (first outline) (remove-duplicates (mapcar #'list (mapcar #'first (rest outline)))
                                                                  :test #'equal)))
                       (top-level-outline run))))
    (is (equal '(:spoon :breakfast-cereal :milk :cup)
               (mapcar (lambda (node)
                         (desig:desig-prop-value (desig:desig-prop-value (exe:perform-node-designator node) :object)
                                                 :type))
                       (cpl:task-tree-node-children (top-level-node run)))))))

(test scenario-1-with-two-and-three-items-succeeds
  (dolist (items '(2 3))
    (let ((run (cram-xform.scenarios:run-scenario 1 :items items :seed 4)))
      (run-passes run)
      (is (= items (length (top-level-outline run)))))))

(defun scenario-object-of-type (scenario type)
  "The object of TYPE of SCENARIO's initial world."
  (find type (cram-xform.scenarios:scenario-objects scenario) :key #'cram-xform.scenarios:scenario-object-type))

(defun planar-distance-to-footprint (pose type point)
  "How far, in the plane, POINT lies outside the box footprint of an object
of TYPE at POSE (0 inside it)."
  (let ((local (cl-tf:transform-point (cl-tf:transform-inv (cl-tf:pose->transform pose)) point))
        (size (cram-xform.robot:object-type-dimensions type)))
    (sqrt (+ (expt (max 0d0 (- (abs (cl-tf:x local)) (/ (cl-tf:x size) 2))) 2)
             (expt (max 0d0 (- (abs (cl-tf:y local)) (/ (cl-tf:y size) 2))) 2)))))

(test scenario-1-has-a-tray-on-its-base-on-the-sink-counter-clear-of-its-items-which-its-plan-leaves-be
  (dolist (items '(2 3 4))
    (let* ((scenario (cram-xform.scenarios:find-scenario 1 :items items))
           (tray (scenario-object-of-type scenario :tray))
           (base (scenario-object-of-type scenario :tray-base))
           (counter (cram-xform.robot:surface-top-height cram-xform.robot:*sink-counter-top*)))
      (is-true (and tray base) "~d items: no tray on its base" items)
      (let ((tray-pose (cram-xform.scenarios:scenario-object-pose tray)))
        (is (< (abs (- (cl-tf:z (cl-tf:origin tray-pose))
                       (+ counter (cl-tf:z (cram-xform.robot:object-type-dimensions :tray-base))
                          (cram-xform.robot:object-type-bottom-height :tray))))
               1d-9)
            "the tray stands on its base on the counter")
        (is (< (cl-tf:v-dist (cl-tf:origin (cram-xform.scenarios:scenario-object-pose base))
                             (cl-tf:make-3d-vector (cl-tf:x (cl-tf:origin tray-pose)) (cl-tf:y (cl-tf:origin tray-pose))
                                                   (+ counter (cram-xform.robot:object-type-bottom-height :tray-base))))
               1d-9))
        (dolist (object (cram-xform.scenarios:scenario-objects scenario))
          (unless (member (cram-xform.scenarios:scenario-object-type object) '(:tray :tray-base))
            (is (< 0.1d0 (planar-distance-to-footprint
                          tray-pose :tray (cl-tf:origin (cram-xform.scenarios:scenario-object-pose object))))
                "~d items: the tray is in the way of ~a" items (cram-xform.scenarios:scenario-object-name object)))))
      (is (null (find :tray-1 (cram-xform.scenarios:scenario-goals scenario)
                      :key #'cram-xform.scenarios:goal-object)))))
  (let ((run (cram-xform.scenarios:run-scenario 1 :seed 1)))
    (run-passes run)
    (is (notany (lambda (node)
                  (and (node-action-type node)
                       (let ((object (desig:desig-prop-value (exe:perform-node-designator node) :object)))
                         (and object (eq :tray (desig:desig-prop-value object :type))))))
                (cpl:flatten-task-tree (top-level-node run)))
        "the plan acts on the tray")))

(test scenario-2-accesses-fetches-closes-and-delivers-each-object-from-the-fridge
  (let ((run (cram-xform.scenarios:run-scenario 2 :seed 1)))
    (run-passes run)
    (is (equal (make-list 3 :initial-element
                          '(:transporting-from-container :accessing-container :fetching :closing-container
                            :delivering))
               (mapcar (lambda (outline) (cons (first outline) (mapcar #'first (rest outline))))
                       (top-level-outline run))))))

(test scenario-3-transports-from-the-counter-then-from-the-fridge
  (let ((run (cram-xform.scenarios:run-scenario 3 :seed 1)))
    (run-passes run)
    (is (equal '(:transporting :transporting :transporting-from-container :transporting-from-container)
               (mapcar #'first (top-level-outline run))))
    ;; A tray stands by on its base, for the tray rule; the plan leaves it be.
    (is (equal '(:tray-base :tray)
               (mapcar #'cram-xform.scenarios:scenario-object-type
                       (last (cram-xform.scenarios:scenario-objects (cram-xform.scenarios:find-scenario 3)) 2))))
    (is (null (find :tray-1 (cram-xform.scenarios:scenario-goals (cram-xform.scenarios:find-scenario 3))
                    :key #'cram-xform.scenarios:goal-object)))))

(test fifty-seeds-of-scenario-1-mostly-succeed-and-sample-different-paths
  (let* ((runs (loop for seed from 1 to 50 collect (cram-xform.scenarios:run-scenario 1 :seed seed)))
         (succeeded (count-if #'cram-xform.scenarios:scenario-run-succeeded-p runs))
         (distances (mapcar #'cram-xform.scenarios:scenario-run-navigation-distance runs)))
    (is (>= succeeded 45) "only ~d of 50 runs succeeded" succeeded)
    (is (> (length (remove-duplicates distances :test #'=)) 40))
    (is (> (- (reduce #'max distances) (reduce #'min distances)) 1))))
