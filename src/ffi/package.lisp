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
