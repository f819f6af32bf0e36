;;;; The robot layer's package: the PR2's knowledge and the process modules.

(defpackage #:cram-xform.robot
  (:use #:cl)
  (:nicknames)
  (:local-nicknames (#:ffi #:cram-xform.ffi))
  (:export
   ;; robot-description.lisp
   #:*pr2-urdf-pathname* #:pr2-description #:pr2-kinematic-model
   #:pose-vector->pose #:pose->pose-vector
   ;; arms.lisp
   #:*arms* #:*torso-joint* #:*arm-base-link* #:*robot-base-link* #:*camera-frame*
   #:*head-pan-joint* #:*head-tilt-joint* #:*gripper-open-position* #:*gripper-closed-position*
   #:arm-joint-names #:tool-frame #:gripper-joint #:gripper-links #:arm-links
   #:parked-arm-positions #:arm-chain #:torso-chain #:torso-limits
   ;; robot-state.lisp
   #:robot-base-pose #:robot-joint-position #:robot-joint-positions
   #:robot-state #:robot-state-p #:make-robot-state #:robot-state-base-pose
   #:robot-state-joint-positions
   ;; inverse-kinematics.lisp
   #:*ik-attempts* #:*torso-search-step*
   #:robot-link-pose #:tool-frame-pose #:arm-joint-positions #:ik
   ;; object-types.lisp
   #:*object-types* #:object-type-urdf-pathname #:object-type-description #:object-type-mass
   #:object-type-bounds #:object-type-dimensions #:object-type-bottom-height
   #:object-type-surface-height #:standing-pose
   ;; grasps.lisp
   #:*pre-grasp-distance* #:*lift-distance* #:*grasp-aliases*
   #:grasp #:grasp-p #:grasp-object-type #:grasp-name #:grasp-position #:grasp-approach
   #:grasp-closing #:grasp-holding-opening
   #:object-type-grasps #:find-grasp #:grasp-orientation #:grasp-pose #:pre-grasp-pose
   #:grasp-poses #:grasp-gripper-opening #:lifted #:object-relative->map
   #:tray-slot-pose
   ;; kitchen.lisp
   #:*kitchen-urdf-pathname* #:kitchen-description #:*sink-counter-top* #:*kitchen-island-surface*
   #:*fridge-door-joint* #:*fridge-shelves* #:surface-top-height
   ;; world-robot.lisp
   #:*robot-name* #:*kitchen-name* #:spawn-pr2 #:spawn-kitchen #:*static-object-types* #:spawn-object #:robot-camera
   ;; grippers.lisp
   #:set-gripper-opening #:open-gripper #:close-gripper #:gripper-object #:hold-object
   #:release-object
   ;; reachability.lisp
   #:*collision-free-attempts* #:with-joint-states #:configuration-collisions #:reachable-p
   #:gripper-allowed-collisions #:grasp-configurations
   ;; projection-clock.lisp
   #:projection-clock #:projection-clock-p #:make-projection-clock #:projection-clock-time
   #:projection-clock-motion-count #:*current-projection-clock* #:advance-projection-clock
   #:with-projection-clock
   ;; time-model.lisp
   #:*motion-setup-time* #:*failed-motion-time* #:*base-translation-speed*
   #:*base-rotation-speed* #:*tool-speed* #:*arm-joint-speed* #:*torso-speed* #:*head-speed*
   #:*gripper-time* #:*perception-time* #:base-motion-duration #:torso-motion-duration
   #:arm-motion-duration #:head-motion-duration #:gripper-motion-duration #:perception-duration
   ;; motion-records.lisp
   #:motion-record-p #:motion-record-type #:motion-record-property #:motion-record-start-time
   #:motion-record-end-time #:motion-record-succeeded-p #:task-tree-motion-records
   #:navigation-poses #:tool-poses
   ;; process-modules.lisp
   #:*projected-robot* #:projected-robot #:def-process-module #:process-module
   #:process-module-p #:process-module-name #:process-module-commands #:find-process-module
   #:process-module-names #:*running-process-modules* #:with-process-modules-running
   #:matching-process-modules
   ;; motion-designators.lisp: the commands
   #:move-base #:move-torso #:move-head #:detect #:move-gripper #:move-tcp #:move-arm-joints
   #:move-environment-joint
   ;; robot-collisions.lisp
   #:carried-objects #:robot-world-collisions
   ;; navigation.lisp
   #:carried-objects-collide-at-p
   ;; ptu.lisp
   #:head-angles
   ;; perception.lisp
   #:*perception-image-width* #:*perception-image-height* #:*perception-visibility-threshold*
   #:*perception-miss-probability* #:perception-camera
   ;; gripper-module.lisp
   #:*carrier-types* #:*support-tolerance* #:stands-on-p #:held-objects #:object-between-fingers
   ;; environment-module.lisp
   #:*environment-joint-speed*
   ;; projected-robot.lisp
   #:*projection-process-modules* #:with-projected-robot #:with-simulated-robot
   ;; location-validators.lisp
   #:reachable-for-validator #:visible-for-validator))
