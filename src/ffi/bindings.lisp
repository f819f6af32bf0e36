;;;; The bindings: one Lisp definition for each function of cram_xform_bullet.h, in its order.

(in-package #:cram-xform.ffi)

;;; ---- physics: worlds, shapes, bodies, queries (physics owner) ----

(cffi:defcstruct (contact-info :conc-name contact-info-)
  (body-a :uint64)
  (body-b :uint64)
  (position-a (:array :double 3))
  (position-b (:array :double 3))
  (normal-on-b (:array :double 3))
  (distance :double))

(cffi:defcstruct (ray-hit-info :conc-name ray-hit-info-)
  (body :uint64)
  (position (:array :double 3))
  (normal (:array :double 3))
  (fraction :double))

(defconstant +body-state-doubles+ 20
  "How many doubles one body's state takes (CXB_BODY_STATE_DOUBLES).")

;; worlds
(cffi:defcfun ("cxb_world_create" %world-create) :int32 (out-world (:pointer :uint64)))
(cffi:defcfun ("cxb_world_destroy" %world-destroy) :int32 (world :uint64))
(cffi:defcfun ("cxb_world_set_gravity" %world-set-gravity) :int32 (world :uint64) (gravity :pointer))
(cffi:defcfun ("cxb_world_get_gravity" %world-get-gravity) :int32
  (world :uint64) (out-gravity :pointer))
(cffi:defcfun ("cxb_world_step" %world-step) :int32
  (world :uint64) (time-step :double) (steps :int32))
(cffi:defcfun ("cxb_world_bodies" %world-bodies) :int32
  (world :uint64) (capacity :int32) (out-bodies :pointer) (out-count (:pointer :int32)))
(cffi:defcfun ("cxb_world_reset_simulation" %world-reset-simulation) :int32 (world :uint64))

;; shapes
(cffi:defcfun ("cxb_shape_create_box" %shape-create-box) :int32
  (half-extents :pointer) (out-shape (:pointer :uint64)))
(cffi:defcfun ("cxb_shape_create_sphere" %shape-create-sphere) :int32
  (radius :double) (out-shape (:pointer :uint64)))
(cffi:defcfun ("cxb_shape_create_cylinder" %shape-create-cylinder) :int32
  (radius :double) (length :double) (out-shape (:pointer :uint64)))
(cffi:defcfun ("cxb_shape_create_capsule" %shape-create-capsule) :int32
  (radius :double) (length :double) (out-shape (:pointer :uint64)))
(cffi:defcfun ("cxb_shape_create_plane" %shape-create-plane) :int32
  (normal :pointer) (constant :double) (out-shape (:pointer :uint64)))
(cffi:defcfun ("cxb_shape_create_convex_hull" %shape-create-convex-hull) :int32
  (points :pointer) (count :int32) (out-shape (:pointer :uint64)))
(cffi:defcfun ("cxb_shape_create_compound" %shape-create-compound) :int32
  (out-shape (:pointer :uint64)))
(cffi:defcfun ("cxb_shape_compound_add" %shape-compound-add) :int32
  (compound :uint64) (child :uint64) (pose :pointer))
(cffi:defcfun ("cxb_shape_get_aabb" %shape-get-aabb) :int32
  (shape :uint64) (pose :pointer) (out-aabb :pointer))
(cffi:defcfun ("cxb_shape_destroy" %shape-destroy) :int32 (shape :uint64))

;; meshes
(cffi:defcfun ("cxb_mesh_load" %mesh-load) :int32
  (path :string) (scale :pointer) (out-mesh (:pointer :uint64)))
(cffi:defcfun ("cxb_mesh_destroy" %mesh-destroy) :int32 (mesh :uint64))
(cffi:defcfun ("cxb_mesh_counts" %mesh-counts) :int32
  (mesh :uint64) (out-vertex-count (:pointer :int32)) (out-triangle-count (:pointer :int32)))
(cffi:defcfun ("cxb_mesh_data" %mesh-data) :int32
  (mesh :uint64) (out-vertices :pointer) (out-indices :pointer))
(cffi:defcfun ("cxb_mesh_get_aabb" %mesh-get-aabb) :int32 (mesh :uint64) (out-aabb :pointer))
(cffi:defcfun ("cxb_shape_create_triangle_mesh" %shape-create-triangle-mesh) :int32
  (mesh :uint64) (out-shape (:pointer :uint64)))
(cffi:defcfun ("cxb_shape_create_mesh_hull" %shape-create-mesh-hull) :int32
  (mesh :uint64) (out-shape (:pointer :uint64)))

;; bodies
(cffi:defcfun ("cxb_body_create" %body-create) :int32
  (world :uint64) (shape :uint64) (kind :int32) (mass :double) (pose :pointer)
  (out-body (:pointer :uint64)))
(cffi:defcfun ("cxb_body_destroy" %body-destroy) :int32 (body :uint64))
(cffi:defcfun ("cxb_body_get_world" %body-get-world) :int32
  (body :uint64) (out-world (:pointer :uint64)))
(cffi:defcfun ("cxb_body_get_pose" %body-get-pose) :int32 (body :uint64) (out-pose :pointer))
(cffi:defcfun ("cxb_body_set_pose" %body-set-pose) :int32 (body :uint64) (pose :pointer))
(cffi:defcfun ("cxb_bodies_get_poses" %bodies-get-poses) :int32
  (count :int32) (bodies :pointer) (out-poses :pointer))
(cffi:defcfun ("cxb_bodies_set_poses" %bodies-set-poses) :int32
  (count :int32) (bodies :pointer) (poses :pointer))
(cffi:defcfun ("cxb_bodies_get_states" %bodies-get-states) :int32
  (count :int32) (bodies :pointer) (out-states :pointer))
(cffi:defcfun ("cxb_bodies_set_states" %bodies-set-states) :int32
  (count :int32) (bodies :pointer) (states :pointer))
(cffi:defcfun ("cxb_body_get_velocity" %body-get-velocity) :int32
  (body :uint64) (out-velocity :pointer))
(cffi:defcfun ("cxb_body_set_velocity" %body-set-velocity) :int32
  (body :uint64) (velocity :pointer))
(cffi:defcfun ("cxb_body_get_kind" %body-get-kind) :int32 (body :uint64) (out-kind (:pointer :int32)))
(cffi:defcfun ("cxb_body_set_kind" %body-set-kind) :int32 (body :uint64) (kind :int32))
(cffi:defcfun ("cxb_body_get_mass" %body-get-mass) :int32 (body :uint64) (out-mass (:pointer :double)))
(cffi:defcfun ("cxb_body_set_mass" %body-set-mass) :int32 (body :uint64) (mass :double))
(cffi:defcfun ("cxb_body_set_material" %body-set-material) :int32
  (body :uint64) (friction :double) (rolling-friction :double) (restitution :double))
(cffi:defcfun ("cxb_body_get_activation" %body-get-activation) :int32
  (body :uint64) (out-state (:pointer :int32)))
(cffi:defcfun ("cxb_body_set_activation" %body-set-activation) :int32 (body :uint64) (state :int32))
(cffi:defcfun ("cxb_body_get_collision_filter" %body-get-collision-filter) :int32
  (body :uint64) (out-group (:pointer :int32)) (out-mask (:pointer :int32)))
(cffi:defcfun ("cxb_body_set_collision_filter" %body-set-collision-filter) :int32
  (body :uint64) (group :int32) (mask :int32))
(cffi:defcfun ("cxb_body_get_aabb" %body-get-aabb) :int32 (body :uint64) (out-aabb :pointer))
(cffi:defcfun ("cxb_bodies_get_aabbs" %bodies-get-aabbs) :int32
  (count :int32) (bodies :pointer) (out-aabbs :pointer))

;; queries
(cffi:defcfun ("cxb_body_contacts" %body-contacts) :int32
  (body :uint64) (max-distance :double) (capacity :int32)
  (out-contacts (:pointer (:struct contact-info))) (out-count (:pointer :int32)))
(cffi:defcfun ("cxb_body_pair_contacts" %body-pair-contacts) :int32
  (body-a :uint64) (body-b :uint64) (max-distance :double) (capacity :int32)
  (out-contacts (:pointer (:struct contact-info))) (out-count (:pointer :int32)))
(cffi:defcfun ("cxb_body_closest_points" %body-closest-points) :int32
  (body-a :uint64) (body-b :uint64) (max-distance :double)
  (out-contact (:pointer (:struct contact-info))) (out-found (:pointer :int32)))
(cffi:defcfun ("cxb_world_contacts" %world-contacts) :int32
  (world :uint64) (max-distance :double) (capacity :int32)
  (out-contacts (:pointer (:struct contact-info))) (out-count (:pointer :int32)))
(cffi:defcfun ("cxb_bodies_contact_test" %bodies-contact-test) :int32
  (count :int32) (bodies :pointer) (margin :double) (out-in-contact :pointer))
(cffi:defcfun ("cxb_body_pairs_contact_test" %body-pairs-contact-test) :int32
  (count :int32) (bodies-a :pointer) (bodies-b :pointer) (margin :double)
  (out-in-contact :pointer))
(cffi:defcfun ("cxb_bodies_touching" %bodies-touching) :int32
  (count :int32) (bodies :pointer) (margin :double) (skip-same-object :int32) (capacity :int32)
  (out-pairs :pointer) (out-count (:pointer :int32)))
(cffi:defcfun ("cxb_world_ray_test" %world-ray-test) :int32
  (world :uint64) (from :pointer) (to :pointer) (out-hit (:pointer (:struct ray-hit-info))))
(cffi:defcfun ("cxb_world_ray_test_batch" %world-ray-test-batch) :int32
  (world :uint64) (count :int32) (rays :pointer) (out-bodies :pointer) (out-hits :pointer))

;;; ---- end of physics ----

;;; ---- rendering (physics owner) ----

(defconstant +camera-doubles+ 10
  "How many doubles describe a camera (CXB_CAMERA_DOUBLES): pose, field of view, near, far.")

(cffi:defcstruct (visibility-info :conc-name visibility-info-)
  (visible-pixels :int64)
  (object-pixels :int64)
  (occluder-count :int32)
  (reserved :int32))

(cffi:defcfun ("cxb_body_set_object_id" %body-set-object-id) :int32 (body :uint64) (object-id :int32))
(cffi:defcfun ("cxb_body_get_object_id" %body-get-object-id) :int32
  (body :uint64) (out-object-id (:pointer :int32)))
(cffi:defcfun ("cxb_body_set_color" %body-set-color) :int32 (body :uint64) (rgba :pointer))
(cffi:defcfun ("cxb_body_set_visible" %body-set-visible) :int32 (body :uint64) (visible :int32))
(cffi:defcfun ("cxb_renderer_create" %renderer-create) :int32
  (width :int32) (height :int32) (out-renderer (:pointer :uint64)))
(cffi:defcfun ("cxb_renderer_destroy" %renderer-destroy) :int32 (renderer :uint64))
(cffi:defcfun ("cxb_renderer_size" %renderer-size) :int32
  (renderer :uint64) (out-width (:pointer :int32)) (out-height (:pointer :int32)))
(cffi:defcfun ("cxb_renderer_render" %renderer-render) :int32
  (renderer :uint64) (world :uint64) (camera :pointer) (outputs :int32) (only-object-id :int32))
(cffi:defcfun ("cxb_renderer_read_rgb" %renderer-read-rgb) :int32 (renderer :uint64) (out-rgb :pointer))
(cffi:defcfun ("cxb_renderer_read_depth" %renderer-read-depth) :int32
  (renderer :uint64) (out-depth :pointer))
(cffi:defcfun ("cxb_renderer_read_segmentation" %renderer-read-segmentation) :int32
  (renderer :uint64) (out-segmentation :pointer))
(cffi:defcfun ("cxb_renderer_statistics" %renderer-statistics) :int32
  (renderer :uint64) (out-bodies (:pointer :int32)) (out-triangles (:pointer :int64)))
(cffi:defcfun ("cxb_renderer_object_visibility" %renderer-object-visibility) :int32
  (renderer :uint64) (world :uint64) (camera :pointer) (object-id :int32) (capacity :int32)
  (out-occluders :pointer) (out-visibility (:pointer (:struct visibility-info))))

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
