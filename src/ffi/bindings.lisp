;;;; The bindings: one Lisp definition for each function of cram_xform_bullet.h, in its order.

(in-package #:cram-xform.ffi)

;;; ---- physics: worlds, shapes, bodies, queries (physics owner) ----
;;; ---- end of physics ----

;;; ---- rendering (physics owner) ----
;;; ---- end of rendering ----

;;; ---- URDF models (model owner) ----

(cffi:defcstruct (urdf-link-info :conc-name urdf-link-info-)
  (name :string)
  (parent-joint :int32)
  (visual-count :int32)
  (collision-count :int32)
  (has-inertial :int32)
  (mass :double)
  (inertial-origin (:array :double 7))
  (inertia (:array :double 6)))

(cffi:defcstruct (urdf-geometry-info :conc-name urdf-geometry-info-)
  (type :int32)
  (mesh-found :int32)
  (replaced :int32)
  (has-color :int32)
  (origin (:array :double 7))
  (size (:array :double 3))
  (mesh-scale (:array :double 3))
  (color (:array :double 4))
  (mesh-file :string)
  (mesh-uri :string)
  (material :string)
  (name :string))

(cffi:defcstruct (urdf-joint-info :conc-name urdf-joint-info-)
  (name :string)
  (type :int32)
  (parent-link :int32)
  (child-link :int32)
  (has-limits :int32)
  (mimic-joint :int32)
  (reserved :int32)
  (origin (:array :double 7))
  (axis (:array :double 3))
  (lower :double)
  (upper :double)
  (effort :double)
  (velocity :double)
  (mimic-multiplier :double)
  (mimic-offset :double))

(cffi:defcstruct (urdf-missing-mesh-info :conc-name urdf-missing-mesh-info-)
  (uri :string)
  (looked-for :string)
  (link :int32)
  (collision :int32)
  (index :int32)
  (reserved :int32))

(cffi:defcfun ("cxb_urdf_load_file" %urdf-load-file) :int32
  (path :string) (search-path :string) (mesh-policy :int32) (out-model (:pointer :uint64)))
(cffi:defcfun ("cxb_urdf_load_string" %urdf-load-string) :int32
  (xml :string) (source-name :string) (base-directory :string) (search-path :string)
  (mesh-policy :int32) (out-model (:pointer :uint64)))
(cffi:defcfun ("cxb_urdf_destroy" %urdf-destroy) :int32 (model :uint64))
(cffi:defcfun ("cxb_urdf_name" %urdf-name) :int32 (model :uint64) (out-name (:pointer :pointer)))
(cffi:defcfun ("cxb_urdf_source" %urdf-source) :int32
  (model :uint64) (out-source (:pointer :pointer)))
(cffi:defcfun ("cxb_urdf_counts" %urdf-counts) :int32
  (model :uint64) (out-link-count (:pointer :int32)) (out-joint-count (:pointer :int32))
  (out-missing-mesh-count (:pointer :int32)))
(cffi:defcfun ("cxb_urdf_link" %urdf-link) :int32
  (model :uint64) (index :int32) (out-link (:pointer (:struct urdf-link-info))))
(cffi:defcfun ("cxb_urdf_joint" %urdf-joint) :int32
  (model :uint64) (index :int32) (out-joint (:pointer (:struct urdf-joint-info))))
(cffi:defcfun ("cxb_urdf_missing_mesh" %urdf-missing-mesh) :int32
  (model :uint64) (index :int32) (out-missing (:pointer (:struct urdf-missing-mesh-info))))
(cffi:defcfun ("cxb_urdf_link_geometry" %urdf-link-geometry) :int32
  (model :uint64) (link :int32) (collision :int32) (index :int32)
  (out-geometry (:pointer (:struct urdf-geometry-info))))
(cffi:defcfun ("cxb_urdf_find_link" %urdf-find-link) :int32
  (model :uint64) (name :string) (out-index (:pointer :int32)))
(cffi:defcfun ("cxb_urdf_find_joint" %urdf-find-joint) :int32
  (model :uint64) (name :string) (out-index (:pointer :int32)))

;;; ---- end of URDF models ----

;;; ---- kinematics (model owner) ----

(cffi:defcstruct (kinematic-variable-info :conc-name kinematic-variable-info-)
  (name :string)
  (joint :int32)
  (type :int32)
  (has-limits :int32)
  (reserved :int32)
  (lower :double)
  (upper :double)
  (velocity :double))

(cffi:defcstruct (ik-options :conc-name ik-options-)
  (random-seed :uint64)
  (max-attempts :int32)
  (max-iterations :int32)
  (position-tolerance :double)
  (orientation-tolerance :double))

(cffi:defcstruct (ik-result :conc-name ik-result-)
  (outcome :int32)
  (attempts :int32)
  (iterations :int32)
  (reserved :int32)
  (position-error :double)
  (orientation-error :double))

(cffi:defcfun ("cxb_kinematic_create" %kinematic-create) :int32
  (urdf-model :uint64) (out-model (:pointer :uint64)))
(cffi:defcfun ("cxb_kinematic_destroy" %kinematic-destroy) :int32 (model :uint64))
(cffi:defcfun ("cxb_kinematic_counts" %kinematic-counts) :int32
  (model :uint64) (out-link-count (:pointer :int32)) (out-variable-count (:pointer :int32)))
(cffi:defcfun ("cxb_kinematic_variable" %kinematic-variable) :int32
  (model :uint64) (index :int32) (out-variable (:pointer (:struct kinematic-variable-info))))
(cffi:defcfun ("cxb_kinematic_joint_variable" %kinematic-joint-variable) :int32
  (model :uint64) (joint :int32) (out-variable (:pointer :int32)))
(cffi:defcfun ("cxb_kinematic_clamp" %kinematic-clamp) :int32
  (model :uint64) (positions :pointer) (count :int32) (out-clamped (:pointer :int32)))
(cffi:defcfun ("cxb_kinematic_joint_positions" %kinematic-joint-positions) :int32
  (model :uint64) (positions :pointer) (count :int32) (out-joint-positions :pointer)
  (joint-count :int32))
(cffi:defcfun ("cxb_kinematic_link_poses" %kinematic-link-poses) :int32
  (model :uint64) (positions :pointer) (count :int32) (out-poses :pointer) (link-count :int32))
(cffi:defcfun ("cxb_kinematic_link_poses_batch" %kinematic-link-poses-batch) :int32
  (model :uint64) (batch :int32) (positions :pointer) (count :int32) (out-poses :pointer)
  (link-count :int32))
(cffi:defcfun ("cxb_kinematic_chain" %kinematic-chain) :int32
  (model :uint64) (base :string) (tip :string) (out-chain (:pointer :int32)))
(cffi:defcfun ("cxb_kinematic_chain_variables" %kinematic-chain-variables) :int32
  (model :uint64) (chain :int32) (out-count (:pointer :int32)) (out-variables :pointer)
  (capacity :int32))
(cffi:defcfun ("cxb_kinematic_chain_pose" %kinematic-chain-pose) :int32
  (model :uint64) (chain :int32) (positions :pointer) (count :int32) (out-pose :pointer))
(cffi:defcfun ("cxb_kinematic_chain_jacobian" %kinematic-chain-jacobian) :int32
  (model :uint64) (chain :int32) (positions :pointer) (count :int32) (out-jacobian :pointer))
(cffi:defcfun ("cxb_kinematic_chain_ik" %kinematic-chain-ik) :int32
  (model :uint64) (chain :int32) (goal :pointer) (seed :pointer) (count :int32)
  (options (:pointer (:struct ik-options))) (out-positions :pointer)
  (out-result (:pointer (:struct ik-result))))
(cffi:defcfun ("cxb_kinematic_chain_ik_batch" %kinematic-chain-ik-batch) :int32
  (model :uint64) (chain :int32) (batch :int32) (goals :pointer) (seeds :pointer)
  (count :int32) (options (:pointer (:struct ik-options))) (out-positions :pointer)
  (out-results (:pointer (:struct ik-result))))

;;; ---- end of kinematics ----
