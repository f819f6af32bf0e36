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
   #:object-type-bounds #:object-type-dimensions #:object-type-bottom-height #:standing-pose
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
   #:gripper-allowed-collisions #:grasp-configurations))
