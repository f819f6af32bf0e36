;;;; Tests of src/robot/world-robot.lisp: the PR2, the kitchen and the objects in a btr world.

(in-package #:cram-xform.robot.tests)

(def-suite world-robot :in robot :description "The models in a projection world.")

(in-suite world-robot)

(defmacro with-kitchen-world ((world) &body body)
  "Run BODY with WORLD bound to a new world holding the kitchen."
  `(btr:with-new-world (,world)
     (cram-xform.robot:spawn-kitchen)
     ,@body))

(defun base-pose (x y &optional (yaw 0d0))
  "The base pose at X Y on the floor, turned by YAW."
  (cl-tf:make-pose (cl-tf:make-3d-vector x y 0d0)
                   (cl-tf:axis-angle->quaternion (cl-tf:make-3d-vector 0 0 1) yaw)))

(test the-robot-collides-inside-the-island-and-not-in-the-corridor
  (with-kitchen-world (world)
    (let ((robot (cram-xform.robot:spawn-pr2 :pose (base-pose 0.3d0 0.5d0))))
      (is (null (btr:robot-collisions robot)))
      (setf (btr:pose robot) (base-pose -1.0d0 1.7d0))
      (let ((collisions (btr:robot-collisions robot)))
        (is (find "base_link" collisions :key #'first :test #'equal))
        (is (find "kitchen_island" collisions :key #'third :test #'equal)))
      ;; Backed against the sink counter, the base touches its cabinet.
      (setf (btr:pose robot) (base-pose 1.0d0 0.5d0))
      (is (find "sink_area" (btr:robot-collisions robot) :key #'third :test #'equal)))))

(test the-robot-protocol-reads-btr-robots
  (with-kitchen-world (world)
    (let ((robot (cram-xform.robot:spawn-pr2 :pose (base-pose 0.3d0 0.5d0 (/ pi 2)))))
      (is (cl-tf:pose= (base-pose 0.3d0 0.5d0 (/ pi 2)) (cram-xform.robot:robot-base-pose robot)
                       1d-9 1d-9))
      (is (= 1.712d0 (cram-xform.robot:robot-joint-position robot "l_shoulder_pan_joint")))
      ;; The world's link pose and the robot layer's forward kinematics agree.
      (is (cl-tf:pose= (btr:link-pose robot "r_gripper_tool_frame")
                       (cram-xform.robot:tool-frame-pose robot :right) 1d-9 1d-9)))))

(defun stands-stably-p (type surface-height x y)
  "True when an object of TYPE put upright at X Y on a surface at SURFACE-HEIGHT
of the kitchen stands still when simulated."
  (with-kitchen-world (world)
    (cram-xform.robot:spawn-object 'object type
                                   (cram-xform.robot:standing-pose type surface-height x y))
    (btr:stable-p world 'object :seconds 1d0)))

(test every-object-type-stands-stably-on-the-counter-and-the-island
  (let ((sink (cram-xform.robot:surface-top-height cram-xform.robot:*sink-counter-top*))
        (island (cram-xform.robot:surface-top-height cram-xform.robot:*kitchen-island-surface*)))
    (is (= 0.85d0 sink))
    (is (< (abs (- 0.861d0 island)) 1d-9))
    (dolist (type (set-difference cram-xform.robot:*object-types*
                                  cram-xform.robot:*static-object-types*))
      (is (stands-stably-p type sink 1.5d0 0.6d0) "~s falls on the sink counter" type)
      (is (stands-stably-p type island -1.0d0 1.7d0) "~s falls on the island" type))))

(test an-object-put-in-the-air-is-not-stable
  (let ((sink (cram-xform.robot:surface-top-height cram-xform.robot:*sink-counter-top*)))
    (is (not (stands-stably-p :milk (+ sink 0.3d0) 1.5d0 0.6d0)))))

(test the-tray-carries-three-objects-on-its-base
  (let ((sink (cram-xform.robot:surface-top-height cram-xform.robot:*sink-counter-top*)))
    (with-kitchen-world (world)
      (let* ((base-pose (cram-xform.robot:standing-pose :tray-base sink 1.5d0 0.5d0))
             (tray-pose (cram-xform.robot:standing-pose
                         :tray (+ sink (cl-tf:z (cram-xform.robot:object-type-dimensions :tray-base)))
                         1.5d0 0.5d0)))
        (cram-xform.robot:spawn-object 'tray-base :tray-base base-pose)
        (cram-xform.robot:spawn-object 'tray :tray tray-pose)
        (loop for type in '(:breakfast-cereal :milk :cup)
              for name in '(cereal milk cup)
              for index from 0
              do (cram-xform.robot:spawn-object
                  name type (cram-xform.robot:object-relative->map
                             tray-pose (cram-xform.robot:tray-slot-pose index type))))
        (is (btr:stable-p world '(tray-base cereal milk cup) :seconds 1d0))
        (is (btr:contact-p world 'cup 'tray))
        (is (not (btr:contact-p world 'cup 'tray-base)))))))

(test the-fridge-door-opens-and-closes-through-its-joint
  (with-kitchen-world (world)
    (let ((kitchen (btr:find-object cram-xform.robot:*kitchen-name*))
          (closed (cl-tf:make-3d-vector 1.19d0 -0.8d0 0.985d0))
          (open (cl-tf:make-3d-vector 0.705d0 -1.395d0 0.985d0)))
      (flet ((handle () (cl-tf:origin (btr:link-pose kitchen "iai_fridge_door_handle"))))
        (is (cl-tf:v= closed (handle) 1d-9))
        (setf (btr:joint-state kitchen cram-xform.robot:*fridge-door-joint*) (/ pi 2))
        (is (cl-tf:v= open (handle) 1d-9))
        ;; Past its limit the door stops at pi/2.
        (setf (btr:joint-state kitchen cram-xform.robot:*fridge-door-joint*) 3d0)
        (is (< (abs (- (/ pi 2) (btr:joint-state kitchen cram-xform.robot:*fridge-door-joint*))) 1d-12))
        (setf (btr:joint-state kitchen cram-xform.robot:*fridge-door-joint*) 0d0)
        (is (cl-tf:v= closed (handle) 1d-9))))))

(defun segmentation-ids (image)
  "The object ids present in the segmentation of IMAGE."
  (remove-duplicates (coerce (btr:camera-image-segmentation image) 'list)))

(test pictures-of-the-robot-in-the-kitchen-from-above-and-from-its-camera
  (let ((sink (cram-xform.robot:surface-top-height cram-xform.robot:*sink-counter-top*)))
    (cram-xform.tests:with-temporary-directory (directory)
      (with-kitchen-world (world)
        (let* ((robot (cram-xform.robot:spawn-pr2 :pose (base-pose 0.65d0 0.6d0)))
               (cup (cram-xform.robot:spawn-object 'cup :cup
                                                   (cram-xform.robot:standing-pose :cup sink 1.4d0 0.5d0)))
               (milk (cram-xform.robot:spawn-object 'milk :milk
                                                    (cram-xform.robot:standing-pose :milk sink 1.4d0 0.75d0)))
               (kitchen (btr:find-object cram-xform.robot:*kitchen-name*))
               (above (make-instance 'btr:camera
                                     :pose (cl-tf:make-pose (cl-tf:make-3d-vector 0.2d0 0.6d0 7d0)
                                                            (cl-tf:axis-angle->quaternion
                                                             (cl-tf:make-3d-vector 0 1 0) (/ pi 2)))
                                     :width 480 :height 360 :fov-y 0.9d0))
               (above-file (merge-pathnames "kitchen-from-above.png" directory))
               (camera-file (merge-pathnames "robot-camera.png" directory)))
          (btr:set-robot-state-from-joints '(("head_tilt_joint" . 0.7d0)) robot)
          (let ((view (cram-xform.robot:robot-camera robot)))
            (btr:save-camera-view-png world above above-file)
            (btr:save-camera-view-png world view camera-file)
            (is (equal '(480 360) (multiple-value-list (btr:png-size above-file))))
            (is (equal '(320 240) (multiple-value-list (btr:png-size camera-file))))
            (let ((seen (segmentation-ids (btr:render-camera-view world above))))
              (dolist (object (list robot kitchen cup milk))
                (is (member (btr:object-id object) seen) "~a is not seen from above" object)))
            (let ((seen (segmentation-ids (btr:render-camera-view world view))))
              (dolist (object (list kitchen cup milk))
                (is (member (btr:object-id object) seen) "the robot's camera does not see ~a" object)))))))))
