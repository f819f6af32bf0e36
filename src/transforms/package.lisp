;;;; The transforms layer's package: 3D vectors, quaternions, transforms and poses.

(defpackage #:cram-xform.transforms
  (:use #:cl)
  (:nicknames #:cl-tf #:cl-transforms)
  (:export
   ;; conditions
   #:transforms-error
   ;; 3d-vector
   #:3d-vector #:3d-vector-p #:make-3d-vector #:make-identity-vector #:copy-3d-vector
   #:v+ #:v- #:v* #:v*-pairwise #:v-inv #:dot-product #:cross-product
   #:v-norm #:v-dist #:v-dist-squared #:planar-distance #:normalize-vector
   #:angle-between-vectors #:interpolate-vector #:v=
   ;; quaternion
   #:quaternion #:quaternion-p #:make-quaternion #:make-identity-rotation #:copy-quaternion
   #:q-dot #:q-norm #:normalize #:q* #:q-inv #:rotate
   #:axis-angle->quaternion #:quaternion->axis-angle
   #:euler->quaternion #:quaternion->euler
   #:angle-between-quaternions #:slerp #:q= #:normalize-angle
   #:quaternion->matrix #:matrix->quaternion
   ;; coordinates
   #:x #:y #:z #:w
   ;; transform
   #:transform #:transform-p #:make-transform #:make-identity-transform #:copy-transform
   #:translation #:rotation #:transform-point #:transform* #:transform-inv #:transform=
   #:transform->matrix #:matrix->transform #:transform->list #:list->transform
   ;; pose
   #:pose #:pose-p #:make-pose #:make-identity-pose #:copy-pose #:origin #:orientation
   #:pose->transform #:transform->pose #:transform-pose
   #:pose-distance #:planar-pose-distance #:interpolate-pose #:pose=
   #:pose->list #:list->pose
   ;; stamped
   #:pose-stamped #:pose-stamped-p #:make-pose-stamped #:copy-pose-stamped
   #:transform-stamped #:transform-stamped-p #:make-transform-stamped
   #:point-stamped #:point-stamped-p #:make-point-stamped
   #:frame-id #:child-frame-id #:stamp
   #:pose->pose-stamped #:pose-stamped->pose
   #:transform->transform-stamped #:transform-stamped->transform
   #:pose-stamped->transform-stamped #:transform-stamped->pose-stamped))
