;;;; The designators layer's package: object, location, action and motion designators.

(defpackage #:cram-xform.designators
  (:use #:cl)
  (:nicknames #:desig)
  (:local-nicknames (#:ffi #:cram-xform.ffi))
  (:import-from #:cram-xform.common-failures #:designator-error #:designator-error-designator)
  (:export
   ;; conditions (common-fail's, re-exported)
   #:designator-error #:designator-error-designator
   ;; designator.lisp
   #:designator #:designator-p #:description #:properties #:quantifier #:timestamp
   #:parent #:successor #:effective #:designator-data #:designator-type
   #:reference #:next-solution
   #:register-designator-class #:make-designator #:copy-designator
   #:make-effective-designator
   #:desig-prop-value #:desig-prop-values #:update-designator-properties
   #:equate #:desig-equal #:first-desig #:current-desig #:equated-designators
   #:newest-effective-designator #:designator-solutions
   ;; designator-macros.lisp
   #:a #:an #:all
   ;; object-designator.lisp
   #:object-designator #:object-designator-data #:object-identifier #:object-type
   #:object-pose #:resolve-object-designator #:designator-pose-history #:object-pose-at
   #:object-designator-name
   ;; location-designator.lisp
   #:location-designator #:location-solutions
   #:register-location-generator #:register-location-validator
   #:unregister-location-generator #:unregister-location-validator
   #:location-generators #:location-validators #:describe-location-resolvers
   #:*disabled-location-generators* #:*disabled-location-validators*
   #:*location-generator-max-retries* #:resolve-location-designator
   ;; world-geometry.lisp
   #:*robot-name* #:*floor-links* #:*floor-clearance* #:*surface-types*
   #:environment-objects #:floor-obstacle-extents #:object-extent
   #:surface #:find-surface #:surface-link #:surface-object #:surface-top-z
   ;; pose-locations.lisp
   #:*map-frame* #:target-pose #:pose-location-generator #:object-location-generator
   ;; costmap.lisp
   #:costmap #:make-costmap #:costmap-multiply #:costmap-weight-at #:costmap-total-weight
   #:costmap-sample #:costmap-samples
   #:gaussian-cost-function #:range-cost-function #:occupancy-cost-function
   ;; costmap-locations.lisp
   #:*robot-footprint-radius* #:*reach-distance-range* #:*visibility-distance-range*
   #:*reach-standard-deviation* #:*visibility-standard-deviation* #:*costmap-resolution*
   #:base-pose-costmap #:base-pose-location-generator
   ;; surface-locations.lisp
   #:*surface-edge-margin* #:*default-placement-radius* #:*default-placement-height*
   #:surface-location-generator #:surface-free-space-validator
   ;; base-collision.lisp
   #:base-collision-validator
   ;; action-designator.lisp
   #:action-designator #:action-solutions #:action-grounding
   ;; motion-designator.lisp
   #:motion-designator #:motion-solutions #:motion-grounding
   ;; facts.lisp
   #:desig-prop #:desig-class #:obj-desig? #:loc-desig? #:action-desig? #:motion-desig?
   #:current-designator #:desig-timestamp #:effective-designator #:desig-reference))
