;;;; The ffi layer's package: the CFFI bindings to bullet-wrapper.

(defpackage #:cram-xform.ffi
  (:use #:cl)
  (:export
   ;; library.lisp
   #:*library-pathname*
   #:load-bullet-wrapper
   ;; status.lisp
   #:bullet-wrapper-error
   #:bullet-wrapper-error-status
   #:bullet-wrapper-error-function
   #:bullet-wrapper-error-message
   #:invalid-handle-error
   #:check-status
   #:live-object-count
   ;; physics and rendering
   ;; bindings.lisp
   #:+body-state-doubles+ #:+camera-doubles+
   ;; foreign-resources.lisp
   #:foreign-resource #:foreign-resource-handle #:foreign-resource-alive-p
   ;; physics-worlds.lisp
   #:double-array #:make-double-array #:to-double-array
   #:physics-world #:physics-world-p #:physics-world-handle #:make-physics-world
   #:destroy-physics-world #:with-physics-world #:physics-world-gravity #:step-physics-world
   #:physics-world-bodies #:reset-physics-simulation
   #:collision-shape #:collision-shape-p #:collision-shape-handle #:collision-shape-kind
   #:destroy-shape #:make-box-shape #:make-sphere-shape #:make-cylinder-shape
   #:make-capsule-shape #:make-plane-shape #:make-convex-hull-shape #:make-compound-shape
   #:compound-shape-add #:shape-aabb
   #:triangle-mesh #:triangle-mesh-p #:triangle-mesh-handle #:triangle-mesh-path
   #:mesh-file-error #:mesh-file-error-path #:load-triangle-mesh #:destroy-triangle-mesh
   #:triangle-mesh-counts #:triangle-mesh-vertices #:triangle-mesh-aabb
   #:make-triangle-mesh-shape #:make-mesh-hull-shape
   ;; physics-bodies.lisp
   #:body-handle-array #:make-rigid-body #:destroy-rigid-body #:body-pose #:bodies-poses
   #:set-bodies-poses #:bodies-states #:set-bodies-states #:body-velocity #:body-kind
   #:body-mass #:set-body-material #:body-activation #:body-collision-filter
   #:set-body-collision-filter #:body-aabb #:bodies-aabbs #:body-world-handle
   ;; physics-queries.lisp
   #:contact-point #:contact-point-p #:contact-point-body-a #:contact-point-body-b
   #:contact-point-position-a #:contact-point-position-b #:contact-point-normal-on-b
   #:contact-point-distance #:body-contacts #:body-pair-contacts #:body-closest-points
   #:world-contacts #:contact-flags #:bodies-contact-test #:body-pairs-contact-test
   #:bodies-touching
   #:ray-hit #:ray-hit-p #:ray-hit-body #:ray-hit-position #:ray-hit-normal #:ray-hit-fraction
   #:ray-test #:ray-test-batch #:ray-batch-hit
   ;; rendering.lisp
   #:camera-array #:set-body-object-id #:body-object-id #:set-body-color #:set-body-visible
   #:renderer #:renderer-p #:renderer-handle #:renderer-width #:renderer-height
   #:make-renderer #:destroy-renderer #:with-renderer #:render-view #:renderer-rgb
   #:renderer-depth #:renderer-segmentation #:renderer-statistics #:object-visibility-counts
   ;; URDF and kinematics
   #:double-vector
   ;; kinematic-model.lisp
   #:kinematic-model #:kinematic-model-p #:destroy-kinematic-model
   #:kinematic-model-link-names #:kinematic-model-variable-names
   #:kinematic-model-variable-joints #:kinematic-model-lower-limits
   #:kinematic-model-upper-limits #:kinematic-model-continuous
   #:kinematic-model-variable-count #:kinematic-model-link-count
   #:kinematic-variable-index #:kinematic-link-index
   #:make-joint-positions #:clamp-joint-positions #:all-joint-positions
   #:compute-link-poses #:compute-link-poses-batch #:link-pose-list
   #:kinematic-chain #:kinematic-chain-p #:kinematic-chain-model #:kinematic-chain-base
   #:kinematic-chain-tip #:kinematic-chain-variables #:kinematic-chain-variable-count
   #:kinematic-chain-variable-names #:chain-positions #:chain-tip-pose #:chain-jacobian
   #:solve-chain-ik #:solve-chain-ik-batch
   ;; urdf-description.lisp
   #:urdf-error #:urdf-error-file #:urdf-parse-error #:urdf-parse-error-parser-message
   #:urdf-missing-meshes-error #:urdf-missing-meshes-error-missing-meshes
   #:load-urdf #:load-urdf-from-string #:find-urdf-link #:find-urdf-joint
   #:urdf-description #:urdf-description-p #:urdf-description-name
   #:urdf-description-source #:urdf-description-links #:urdf-description-joints
   #:urdf-description-missing-meshes #:urdf-description-kinematic-model
   #:urdf-link #:urdf-link-p #:urdf-link-name #:urdf-link-index #:urdf-link-parent-joint
   #:urdf-link-child-joints #:urdf-link-visuals #:urdf-link-collisions #:urdf-link-mass
   #:urdf-link-inertial-origin #:urdf-link-inertia
   #:urdf-joint #:urdf-joint-p #:urdf-joint-name #:urdf-joint-index #:urdf-joint-type
   #:urdf-joint-parent-link #:urdf-joint-child-link #:urdf-joint-origin #:urdf-joint-axis
   #:urdf-joint-limits-p #:urdf-joint-lower #:urdf-joint-upper #:urdf-joint-effort
   #:urdf-joint-velocity #:urdf-joint-mimic-joint #:urdf-joint-mimic-multiplier
   #:urdf-joint-mimic-offset
   #:urdf-geometry #:urdf-geometry-p #:urdf-geometry-type #:urdf-geometry-origin
   #:urdf-geometry-size #:urdf-geometry-mesh-file #:urdf-geometry-mesh-uri
   #:urdf-geometry-mesh-scale #:urdf-geometry-mesh-found-p #:urdf-geometry-replaced-p
   #:urdf-geometry-color #:urdf-geometry-material #:urdf-geometry-name
   #:urdf-missing-mesh #:urdf-missing-mesh-p #:urdf-missing-mesh-uri
   #:urdf-missing-mesh-looked-for #:urdf-missing-mesh-link #:urdf-missing-mesh-kind
   #:urdf-missing-mesh-index))
