;;;; The plans layer's package: action groundings and the pick-and-place plans.

(defpackage #:cram-xform.plans
  (:use #:cl)
  (:nicknames #:pp-plans)
  (:local-nicknames (#:ffi #:cram-xform.ffi))
  (:export
   ;; robot-knowledge.lisp
   #:*arm-preference* #:plan-robot #:held-object #:free-arms #:object-world-object
   #:object-arm #:arm-parked-p #:arms-parked-p #:next-location-solution
   ;; time-accounting.lisp
   #:*accounted-functions* #:time-accounts #:make-time-accounts #:with-time-accounting
   #:time-account-seconds #:time-account-calls
   ;; atomic-actions.lisp
   #:*navigation-retries* #:*detection-retries* #:*back-off-offsets*
   #:*carrying-surfaces* #:*carrying-clearance* #:carrying-torso-height #:lift-carried-objects
   #:navigate #:look #:detect #:park-arms #:park-arms-backing-off
   ;; searching.lisp
   #:*search-retries* #:*search-place-candidates* #:next-search-location #:search-for-object
   ;; manipulation-poses.lisp
   #:pose-in-map #:held-object-offset #:placing-tool-poses #:*pre-grasp-opening-margin*
   #:pre-grasp-opening #:feasible-grasp #:held-grasp #:turned-half-round #:*lift-heights* #:clear-lift-pose
   #:feasible-placement
   ;; picking-up.lisp, placing.lisp
   #:pick-up #:*placement-check-seconds* #:place
   ;; fetching.lisp, delivering.lisp, transporting.lisp
   #:*fetch-retries* #:*delivery-retries* #:*target-retries*
   #:fetch #:deliver #:transport
   ;; containers.lisp
   #:*container-retries* #:*handle-approach-distance* #:*container-types* #:container #:container-p #:find-container
   #:container-environment #:container-link #:container-joint #:container-handle-link
   #:container-open-position #:container-closed-position #:container-open-p #:container-clearance-validator
   #:access-container #:close-container #:transport-from-container
   ;; carrier-locations.lisp
   #:*carrier-slots* #:*slot-clearance* #:carrier-location-generator
   #:carrier-free-slot-poses #:*carrier-edge-clearance* #:carrier-edge-pose
   #:carrier-edge-near #:carrier-edge-location-generator))
