;;;; Tests of src/plans/atomic-actions.lisp: navigating, looking, detecting and parking.

(in-package #:cram-xform.plans.tests)

(def-suite atomic-actions :in plans :description "The atomic actions' plans.")

(in-suite atomic-actions)

(defun base-pose-at (x y &optional (yaw 0d0))
  "The pose-stamped of a base standing at X Y turned by YAW."
  (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:make-3d-vector x y 0d0) (cl-tf:euler->quaternion :az yaw)))

(test navigating-drives-the-base-to-the-location
  (with-plan-world (:counter)
    (let ((?goal (base-pose-at 0.4d0 0.2d0)))
      (with-plan-run (value tree failure)
          (exe:perform (desig:an action (type navigating) (location (desig:a location (pose ?goal)))))
        (is (null failure))
        (is-true (cl-tf:v= (cl-tf:origin ?goal) (cl-tf:origin (btr:pose (the-robot))) 1d-9))
        (is (equal '((:navigating (:going))) (action-outline tree)))))))

(test a-blocked-navigation-target-makes-navigating-retry-another-pose
  ;; Base poses sampled for reaching the cup; a box stands where the first
  ;; sample lies, so going there collides and navigating takes the next one.
  (let ((first-pose (with-plan-world (:counter :seed 3)
                      (let ((?cup (desig:an object (type cup) (name :cup-1))))
                        (desig:reference (desig:a location (reachable-for pr2) (object ?cup)))))))
    (with-plan-world (:counter :seed 3)
      (let* ((world btr:*current-bullet-world*)
             (origin (cl-tf:origin first-pose))
             (?cup (desig:an object (type cup) (name :cup-1)))
             (?location (desig:a location (reachable-for pr2) (object ?cup))))
        ;; The location is resolved before the box appears, as a plan resolves it once.
        (is-true (cl-tf:v= origin (cl-tf:origin (desig:reference ?location)) 1d-9))
        (btr:add-object world :box :obstacle
                        (cl-tf:make-pose (cl-tf:make-3d-vector (cl-tf:x origin) (cl-tf:y origin) 0.3d0)
                                         (cl-tf:make-identity-rotation))
                        :size '(0.3 0.3 0.6))
        (unwind-protect
             (with-plan-run (value tree failure)
                 (exe:perform (desig:an action (type navigating) (location ?location)))
               (is (null failure))
               (let ((goings (find-nodes tree :going)))
                 (is (= 2 (length goings)))
                 (is (eq :failed (cpl:task-tree-node-status (first goings))))
                 (is (eq :succeeded (cpl:task-tree-node-status (second goings)))))
               (is (> (cl-tf:v-dist origin (cl-tf:origin (btr:pose (the-robot)))) 0.05d0)))
          (btr:remove-object world :obstacle))))))

(test navigating-to-a-single-blocked-pose-fails-with-the-navigation-failure
  (with-plan-world (:counter)
    (let ((?inside-the-island (base-pose-at -1.0d0 1.7d0)))
      (with-plan-run (value tree failure)
          (exe:perform (desig:an action (type navigating)
                                 (location (desig:a location (pose ?inside-the-island)))))
        (is (typep failure 'common-fail:navigation-pose-unreachable))
        (is (cl-tf:v= (cl-tf:origin *robot-start*) (cl-tf:origin (btr:pose (the-robot))) 1d-9))))))

(defun hold-tray-low ()
  "Make the robot hold the tray of the :tray world by its rim in its parked
right gripper, the torso all the way down; returns the tray."
  (let ((robot (the-robot))
        (tray (world-object :tray-1)))
    (setf (btr:joint-state robot cram-xform.robot:*torso-joint*) 0d0)
    (setf (btr:pose tray)
          (cl-tf:transform->pose
           (cl-tf:transform* (cl-tf:pose->transform (cram-xform.robot:tool-frame-pose robot :right))
                             (cl-tf:transform-inv
                              (cl-tf:pose->transform (cram-xform.robot:grasp-pose :tray :rim))))))
    (cram-xform.robot:hold-object robot :right tray :type :tray :grasp :rim)
    tray))

(defun lowest-point (object)
  "The height of the lowest point of the world OBJECT."
  (cl-tf:z (btr:aabb object)))

(test a-tray-held-low-is-lifted-when-it-keeps-the-robot-from-the-island
  ;; Parked with the torso down, the tray held by its rim reaches out in
  ;; front of the base below the island's top: at every pose from which the
  ;; robot could put it down there, the tray is in the island.
  (with-plan-world (:tray)
    (let ((tray (hold-tray-low))
          (?goal (base-pose-at -0.2d0 1.7d0 pi)))
      (unwind-protect
           (progn
             (is (pp-plans:arms-parked-p))
             (is (< (lowest-point tray) (island-height)))
             (with-plan-run (value tree failure)
                 (exe:perform (desig:an action (type navigating) (location (desig:a location (pose ?goal)))))
               (is (null failure))
               (is-true (cl-tf:v= (cl-tf:origin ?goal) (cl-tf:origin (btr:pose (the-robot))) 1d-9))
               (is (= 1 (length (find-nodes tree :moving-torso :status :succeeded))))
               (is (>= (lowest-point tray) (+ (island-height) pp-plans:*carrying-clearance* -1d-6)))))
        (cram-xform.robot:release-object (the-robot) :right)))))

(test navigating-lifts-nothing-when-what-is-held-is-not-in-the-way
  ;; Backed into the island the base itself collides, the tray held out
  ;; away from it: lifting the tray would not help.
  (with-plan-world (:tray)
    (let ((?inside-the-island (base-pose-at -0.45d0 1.7d0)))
      (hold-tray-low)
      (unwind-protect
           (with-plan-run (value tree failure)
               (exe:perform (desig:an action (type navigating)
                                      (location (desig:a location (pose ?inside-the-island)))))
             (is (typep failure 'common-fail:navigation-pose-unreachable))
             (is (null (find-nodes tree :moving-torso)))
             (is (= 0d0 (btr:joint-state (the-robot) cram-xform.robot:*torso-joint*))))
        (cram-xform.robot:release-object (the-robot) :right)))))

(test the-carrying-torso-height-clears-the-counters-and-is-nil-for-empty-grippers
  (with-plan-world (:tray)
    (is (null (pp-plans:carrying-torso-height (the-robot))))
    (let ((tray (hold-tray-low)))
      (unwind-protect
           (let ((height (pp-plans:carrying-torso-height (the-robot)))
                 (wanted (+ (max (sink-height) (island-height)) pp-plans:*carrying-clearance*)))
             (is (< 0d0 height (nth-value 1 (cram-xform.robot:torso-limits))))
             (is (< (abs (- (+ (lowest-point tray) height) wanted)) 1d-6)))
        (cram-xform.robot:release-object (the-robot) :right)))))

(test looking-and-detecting-find-the-cup-on-the-counter
  (with-plan-world (:counter)
    (let ((?cup-place (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:make-3d-vector 1.4d0 0.9d0 0.9d0)
                                               (cl-tf:make-identity-rotation)))
          (?cup (desig:an object (type cup))))
      (with-plan-run (value tree failure)
          (progn
            (exe:perform (desig:an action (type looking) (target (desig:a location (pose ?cup-place)))))
            (exe:perform (desig:an action (type detecting) (object ?cup))))
        (is (null failure))
        (is (eq :cup-1 (desig:object-designator-name value)))
        (is (equal '((:looking (:looking)) (:detecting (:detecting))) (action-outline tree)))))))

(test detecting-what-is-not-there-looks-again-then-fails-with-object-not-found
  (with-plan-world (:counter)
    (let ((?bowl (desig:an object (type bowl))))
      (with-plan-run (value tree failure)
          (exe:perform (desig:an action (type detecting) (object ?bowl)))
        (is (typep failure 'common-fail:object-not-found))
        (is (= (1+ pp-plans:*detection-retries*) (length (find-nodes tree :detecting :kind :motion))))))))

(test looking-by-an-unknown-kind-of-target-is-a-designator-error
  (with-plan-world (:counter)
    (signals common-fail:designator-error (pp-plans:look :sideways nil))))

(test parking-arms-parks-moved-arms-and-leaves-parked-ones
  (with-plan-world (:counter)
    (btr:set-robot-state-from-joints '(("r_shoulder_pan_joint" . -0.5d0) ("r_elbow_flex_joint" . -1.0d0))
                                     (the-robot))
    (is (not (pp-plans:arms-parked-p)))
    (with-plan-run (value tree failure)
        (exe:perform (desig:an action (type parking-arms)))
      (is (null failure))
      (is (equal '(:right) value))
      (is (pp-plans:arms-parked-p)))))

(test parking-an-arm-whose-object-would-hit-a-wall-backs-the-base-off
  (with-plan-world (:counter)
    (let ((robot (the-robot))
          (box (btr:add-object btr:*current-bullet-world* :box :held-box
                               (cl-tf:make-pose (cl-tf:make-3d-vector 0 0 2) (cl-tf:make-identity-rotation))
                               :size '(0.05 0.05 0.05) :types '(:box))))
      (unwind-protect
           (progn
             ;; Beside the wall at y -2, the parked right hand (0.4 m to the
             ;; right of the base) holds a box into it.
             (setf (btr:pose robot) (cl-tf:make-pose (cl-tf:make-3d-vector 0.0d0 -1.62d0 0d0)
                                                     (cl-tf:make-identity-rotation)))
             (btr:set-robot-state-from-joints '(("r_shoulder_pan_joint" . -0.3d0)) robot)
             (setf (btr:pose box) (cram-xform.robot:tool-frame-pose robot :right))
             (cram-xform.robot:hold-object robot :right box)
             (with-plan-run (value tree failure)
                 (pp-plans:park-arms-backing-off)
               (is (null failure))
               (is (pp-plans:arms-parked-p))
               (is (find-nodes tree :going :status :succeeded))
               (is (> (cl-tf:y (cl-tf:origin (btr:pose robot))) -1.6d0))))
        (cram-xform.robot:release-object robot :right)
        (btr:remove-object btr:*current-bullet-world* :held-box)))))
