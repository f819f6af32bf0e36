;;;; Tests of src/robot/gripper-module.lisp: gripping what is between the fingers, letting go, carrying on a tray.

(in-package #:cram-xform.robot.tests)

(def-suite gripper-module :in robot :description "The grippers process module.")

(in-suite gripper-module)

(defun move-tool (arm pose &key (collision-mode :allow-hand))
  "Perform a moving-tcp motion of ARM's tool frame to POSE."
  (let ((?pose pose) (?mode collision-mode))
    (if (eq arm :left)
        (exe:perform (desig:a motion (type moving-tcp) (left-pose ?pose) (collision-mode ?mode)))
        (exe:perform (desig:a motion (type moving-tcp) (right-pose ?pose) (collision-mode ?mode))))))

(defun gripper-motion (type arm)
  "Perform a gripper motion of TYPE (opening-gripper, closing-gripper, gripping) with ARM."
  (let ((?type type) (?arm arm))
    (exe:perform (desig:a motion (type ?type) (gripper ?arm)))))

(defun pick-up (arm type object)
  "Take OBJECT, of TYPE, with ARM by its front grasp: open, pre-grasp, grasp, grip, lift."
  (destructuring-bind (pre-grasp grasp lift) (robot:grasp-poses type :front (btr:pose object))
    (gripper-motion :opening-gripper arm)
    (move-tool arm pre-grasp :collision-mode :avoid-all)
    (move-tool arm grasp)
    (gripper-motion :gripping arm)
    (move-tool arm lift)))

(test a-cup-picked-up-by-the-right-gripper-follows-it
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0) :seed 6)
    (let ((cup (robot:spawn-object :cup :cup (counter-pose :cup 1.4d0 0.45d0)))
          (robot robot:*projected-robot*))
      (pick-up :right :cup cup)
      (is (eq cup (robot:gripper-object robot :right)))
      (is (equal `((:right . ,cup)) (robot:held-objects robot)))
      (is (< (abs (- (cl-tf:z (cl-tf:origin (btr:pose cup))) (+ 0.85d0 0.05d0 0.1d0))) 0.01d0))
      (is (< 0d0 (btr:joint-state robot (robot:gripper-joint :right)) robot:*gripper-open-position*))
      (let ((in-gripper (cl-tf:transform* (cl-tf:transform-inv (cl-tf:pose->transform
                                                                (robot:tool-frame-pose robot :right)))
                                          (cl-tf:pose->transform (btr:pose cup)))))
        (exe:perform (desig:a motion (type moving-arm-joints) (right-joint-states :park)))
        (go-to 0.3d0 0.8d0 1d0)
        (is (cl-tf:pose= (cl-tf:transform->pose in-gripper)
                         (cl-tf:transform->pose
                          (cl-tf:transform* (cl-tf:transform-inv (cl-tf:pose->transform
                                                                  (robot:tool-frame-pose robot :right)))
                                            (cl-tf:pose->transform (btr:pose cup))))
                         1d-6 1d-6)))
      (is (equal '((:right . :cup)) (robot:motion-record-property
                                    (first (robot:task-tree-motion-records (current-tree) :type :gripping))
                                    :held))))))

(test a-gripper-opens-to-the-width-asked-for
  (with-projection (world)
    (let ((robot robot:*projected-robot*))
      (exe:perform (desig:a motion (type opening-gripper) (gripper (:left :right)) (position 0.05d0)))
      (is (= 0.05d0 (btr:joint-state robot (robot:gripper-joint :left))))
      (is (= 0.05d0 (btr:joint-state robot (robot:gripper-joint :right))))
      (gripper-motion :opening-gripper :left)
      (is (= robot:*gripper-open-position* (btr:joint-state robot (robot:gripper-joint :left))) "fully by default")
      (is (equal (list 0.05d0 robot:*gripper-open-position*)
                 (mapcar (lambda (record) (robot:motion-record-property record :position))
                         (robot:task-tree-motion-records (current-tree) :type :opening-gripper)))
          "each opening is recorded with its width")
      (dolist (width '(0.5d0 -0.01d0 wide))
        (let ((?width width))
          (signals common-fail:designator-error
            (exe:perform (desig:a motion (type opening-gripper) (gripper :left) (position ?width))))))
      (signals common-fail:designator-error
        (exe:perform (desig:a motion (type closing-gripper) (gripper :left) (position 0.05d0)))))))

(test closing-on-nothing-signals-gripper-closed-completely
  (with-projection (world)
    (gripper-motion :opening-gripper :left)
    (signals common-fail:gripper-closed-completely (gripper-motion :gripping :left))
    (is (= 0d0 (btr:joint-state robot:*projected-robot* (robot:gripper-joint :left))))
    ;; Closing (not gripping) an empty gripper is no failure.
    (gripper-motion :opening-gripper :left)
    (gripper-motion :closing-gripper :left)
    (is (null (robot:held-objects robot:*projected-robot*)))))

(test an-object-let-go-on-the-counter-stays-there
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0) :seed 6)
    (let ((cup (robot:spawn-object :cup :cup (counter-pose :cup 1.4d0 0.45d0)))
          (robot robot:*projected-robot*))
      (pick-up :right :cup cup)
      (destructuring-bind (pre-grasp grasp lift) (robot:grasp-poses :cup :front (counter-pose :cup 1.4d0 0.3d0))
        (declare (ignore pre-grasp))
        (move-tool :right lift)
        (move-tool :right grasp)
        (gripper-motion :opening-gripper :right)
        (is (null (robot:gripper-object robot :right)))
        (is (cl-tf:pose= (counter-pose :cup 1.4d0 0.3d0) (btr:pose cup) 0.005d0 0.01d0))
        (is (btr:stable-p world cup))))))

(test letting-go-in-the-air-is-unstable
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0) :seed 6)
    (let ((cup (robot:spawn-object :cup :cup (counter-pose :cup 1.4d0 0.45d0))))
      (pick-up :right :cup cup)
      (signals common-fail:object-unstable (gripper-motion :opening-gripper :right))
      (is (null (robot:gripper-object robot:*projected-robot* :right))))))

(test the-robot-holds-two-objects-and-a-cup-on-a-held-tray-travels-with-it
  (with-projection (world :robot-pose (base-pose 0.3d0 0.5d0) :seed 3)
    (let* ((robot robot:*projected-robot*)
           (tray-pose (cl-tf:make-pose (cl-tf:make-3d-vector 1.0d0 0.7d0 0.95d0) (cl-tf:make-identity-rotation)))
           (tray (robot:spawn-object :tray :tray tray-pose))
           (cup (robot:spawn-object :cup :cup (robot:object-relative->map
                                               (robot:tool-frame-pose robot :right)
                                               (cl-tf:transform->pose
                                                (cl-tf:transform-inv
                                                 (cl-tf:pose->transform (robot:grasp-pose :cup :front))))))))
      (gripper-motion :opening-gripper '(:left :right))
      (move-tool :left (second (robot:grasp-poses :tray :rim tray-pose)))
      (exe:perform (desig:a motion (type gripping) (gripper (:left :right))))
      (is (equal `((:left . ,tray) (:right . ,cup)) (robot:held-objects robot)))
      (is (= (robot:grasp-gripper-opening :tray :rim)
             (btr:joint-state robot (robot:gripper-joint :left))))
      ;; Put the cup on the tray's middle place, as placing would, and let go of it.
      (let ((place (robot:object-relative->map (btr:pose tray) (robot:tray-slot-pose 1 :cup))))
        (setf (btr:pose cup) (cl-tf:make-pose (cl-tf:v+ (cl-tf:origin place) (cl-tf:make-3d-vector 0 0 0.002d0))
                                              (cl-tf:orientation place))))
      (gripper-motion :opening-gripper :right)
      (is (equal `((:left . ,tray)) (robot:held-objects robot)))
      (is (btr:object-attached tray cup))
      (is (member cup (robot:carried-objects robot)))
      (flet ((on-tray () (cl-tf:transform->pose
                          (cl-tf:transform* (cl-tf:transform-inv (cl-tf:pose->transform (btr:pose tray)))
                                            (cl-tf:pose->transform (btr:pose cup))))))
        (let ((before (on-tray))
              (tray-before (btr:pose tray)))
          (go-to 0.2d0 0.9d0 -0.5d0)
          (is (not (cl-tf:pose= tray-before (btr:pose tray) 0.1d0 0.1d0)))
          (is (cl-tf:pose= before (on-tray) 1d-6 1d-6)))))))

(test a-spoon-let-go-in-a-held-tray-s-place-travels-with-it-though-its-origin-is-level-with-the-tray-s
  (with-projection (world :robot-pose (base-pose 0.3d0 0.5d0) :seed 3)
    (let* ((robot robot:*projected-robot*)
           (tray-pose (cl-tf:make-pose (cl-tf:make-3d-vector 1.0d0 0.7d0 0.95d0) (cl-tf:make-identity-rotation)))
           (tray (robot:spawn-object :tray :tray tray-pose))
           (spoon (robot:spawn-object :spoon :spoon (robot:object-relative->map
                                                     (robot:tool-frame-pose robot :right)
                                                     (cl-tf:transform->pose
                                                      (cl-tf:transform-inv
                                                       (cl-tf:pose->transform (robot:grasp-pose :spoon :top))))))))
      (gripper-motion :opening-gripper '(:left :right))
      (move-tool :left (second (robot:grasp-poses :tray :rim tray-pose)))
      (exe:perform (desig:a motion (type gripping) (gripper (:left :right))))
      (is (equal `((:left . ,tray) (:right . ,spoon)) (robot:held-objects robot)))
      ;; The spoon in the tray's first place, as placing puts it: its bottom on the plate.
      (setf (btr:pose spoon) (robot:object-relative->map (btr:pose tray) (robot:tray-slot-pose 0 :spoon)))
      (is (= (cl-tf:z (cl-tf:origin (btr:pose tray))) (cl-tf:z (cl-tf:origin (btr:pose spoon)))))
      (gripper-motion :opening-gripper :right)
      (is (btr:object-attached tray spoon))
      (let ((tray-before (btr:pose tray)))
        (go-to 0.2d0 0.9d0 -0.5d0)
        (is (not (cl-tf:pose= tray-before (btr:pose tray) 0.1d0 0.1d0)))
        (is (< (cl-tf:v-dist (cl-tf:origin (robot:object-relative->map (btr:pose tray)
                                                                       (robot:tray-slot-pose 0 :spoon)))
                             (cl-tf:origin (btr:pose spoon)))
               0.005d0)
            "the spoon stays in its place on the tray")))))

(test an-object-touching-a-tray-s-rim-from-beside-it-does-not-stand-on-the-tray
  (with-projection (world)
    (let* ((height (robot:surface-top-height robot:*sink-counter-top*))
           (tray (robot:spawn-object :tray :tray (robot:standing-pose :tray (+ height 0.05d0) 1.45d0 0.4d0)))
           ;; The milk stands on the counter, its side 2 mm from the tray's -y edge,
           ;; its top above the tray's.
           (milk (robot:spawn-object :milk :milk (robot:standing-pose :milk height 1.45d0
                                                                      (- 0.4d0 0.15d0 0.03d0 0.002d0)))))
      (is (member tray (btr:find-objects-in-contact world milk :margin 0.005d0)))
      (is (> (cl-tf:z (cl-tf:origin (btr:pose milk))) (cl-tf:z (cl-tf:origin (btr:pose tray)))))
      (is (null (robot::support-carrier milk))))))
