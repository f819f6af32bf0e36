/* cram_xform_bullet.h -- the one public C API of bullet-wrapper: Bullet physics,
 * urdfdom models, assimp meshes, Eigen kinematics and OSMesa rendering behind
 * opaque handles.
 *
 * Conventions, for every function below:
 * - it returns a cxb_status; CXB_OK (0) is success, anything else a failure
 *   whose message cxb_last_error_message() returns (per thread, until the next
 *   failing call of that thread);
 * - no C++ exception crosses this boundary;
 * - objects are named by cxb_handle values: 0 is never valid, and a handle of
 *   the wrong kind, or of an object already destroyed, is refused with
 *   CXB_INVALID_HANDLE, never dereferenced;
 * - results are written through out-pointers only on success;
 * - poses are 7 doubles: x y z qx qy qz qw; lengths in metres, angles in radians;
 * - strings returned through const char** stay valid until the object they
 *   belong to is destroyed.
 */
#ifndef CRAM_XFORM_BULLET_H
#define CRAM_XFORM_BULLET_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CXB_API __attribute__((visibility("default")))

typedef int32_t cxb_status;
typedef uint64_t cxb_handle;

enum cxb_status_code {
  CXB_OK = 0,
  CXB_INVALID_HANDLE = 1,   /* null, freed or of the wrong kind */
  CXB_INVALID_ARGUMENT = 2, /* a null pointer, a negative size, a NaN ... */
  CXB_FILE_ERROR = 3,       /* a file that is missing or cannot be read */
  CXB_PARSE_ERROR = 4,      /* a file or string that does not parse */
  CXB_NOT_FOUND = 5,        /* a link, joint or name that does not exist */
  CXB_RENDER_ERROR = 6,     /* the off-screen context failed */
  CXB_INTERNAL_ERROR = 7    /* anything else; the message says what */
};

/* ---- errors and version (error.cpp) ---- */

/* The message of the calling thread's last failed call ("" if none). */
CXB_API const char *cxb_last_error_message(void);
/* The name of STATUS, such as "CXB_INVALID_HANDLE". */
CXB_API const char *cxb_status_name(cxb_status status);
/* The API's version, bumped when a signature changes. */
CXB_API int32_t cxb_api_version(void);
/* How many objects of all kinds are alive (for leak tests). */
CXB_API cxb_status cxb_live_object_count(int64_t *out_count);

/* ---- physics: worlds, shapes, bodies, queries (physics owner) ---- */
/* A world (handle kind world) is a Bullet dynamics world; it owns its bodies,
 * and destroying it frees them (their handles are refused afterwards).
 * Shapes (kind shape) and meshes (kind mesh) belong to no world: one shape may
 * be used by many bodies of many worlds, and destroying a shape's handle only
 * drops that handle; bodies keep the shape they were made with.
 * Bodies are kept in the order they were created; the simulation visits them
 * in that order after cxb_world_reset_simulation, so a world restored to a
 * state and reset simulates exactly as it did from that state before.
 * The functions of this section and of rendering mask the caller's floating
 * point traps while they compute (and restore them), so they may be called
 * with traps enabled, as from SBCL. */

/* Body kinds. */
enum cxb_body_kind {
  CXB_BODY_STATIC = 0,    /* never moves in the simulation; mass ignored */
  CXB_BODY_DYNAMIC = 1,   /* moved by the simulation; mass > 0 */
  CXB_BODY_KINEMATIC = 2  /* moved only by setting its pose; pushes dynamic bodies */
};

/* Activation states, as Bullet's. */
enum cxb_activation_state {
  CXB_ACTIVE = 1,
  CXB_SLEEPING = 2,
  CXB_WANTS_DEACTIVATION = 3,
  CXB_ALWAYS_ACTIVE = 4,     /* never falls asleep */
  CXB_SIMULATION_DISABLED = 5
};

/* Default collision groups and masks, as Bullet's: a dynamic body is in group
 * 1 with mask -1 (all); static and kinematic bodies are in group 2 with mask
 * -1 ^ 2, so that they never collide with each other in the simulation.
 * Groups and masks filter the simulation and cxb_world_contacts; the other
 * queries see every body whose group and mask are both nonzero. */
#define CXB_DEFAULT_GROUP 1
#define CXB_STATIC_GROUP 2
#define CXB_ALL_GROUPS (-1)

/* One contact point between two bodies.  DISTANCE is negative for
 * penetration (its depth), zero for touching, positive for a gap (closest
 * points); NORMAL_ON_B points from B towards A. */
typedef struct cxb_contact {
  cxb_handle body_a;
  cxb_handle body_b;
  double position_a[3];    /* on A's surface, world frame */
  double position_b[3];    /* on B's surface, world frame */
  double normal_on_b[3];
  double distance;
} cxb_contact;

/* The first hit of a ray; BODY is 0 when the ray hit nothing (the other
 * fields are then 0 and FRACTION is 1). */
typedef struct cxb_ray_hit {
  cxb_handle body;
  double position[3];
  double normal[3];
  double fraction;         /* 0 at the ray's start, 1 at its end */
} cxb_ray_hit;

/* A body's state as cxb_bodies_get_states writes it: its transform as Bullet
 * holds it (origin x y z, then the 3x3 rotation matrix row by row), linear
 * and angular velocity, activation state and deactivation time.  Setting a
 * state back restores the transform bit for bit. */
#define CXB_BODY_STATE_DOUBLES 20

/* worlds (physics_worlds.cpp) */

/* A new world with gravity 0 0 -9.81. */
CXB_API cxb_status cxb_world_create(cxb_handle *out_world);
/* Frees WORLD and every body in it. */
CXB_API cxb_status cxb_world_destroy(cxb_handle world);
CXB_API cxb_status cxb_world_set_gravity(cxb_handle world, const double *gravity);
CXB_API cxb_status cxb_world_get_gravity(cxb_handle world, double *out_gravity);
/* STEPS simulation steps of TIME_STEP seconds each (TIME_STEP > 0, STEPS >= 0). */
CXB_API cxb_status cxb_world_step(cxb_handle world, double time_step, int32_t steps);
/* How many bodies WORLD holds, and (OUT_BODIES, room for CAPACITY; may be NULL
 * with CAPACITY 0) their handles in creation order. */
CXB_API cxb_status cxb_world_bodies(cxb_handle world, int32_t capacity, cxb_handle *out_bodies,
                                    int32_t *out_count);
/* Forgets what the simulation remembers between steps (contact caches, the
 * broadphase's history, the solver's state) and puts the bodies back in
 * creation order, so that the next steps depend only on the bodies' states. */
CXB_API cxb_status cxb_world_reset_simulation(cxb_handle world);

/* shapes (physics_shapes.cpp); every size in metres, every axis the local z */

CXB_API cxb_status cxb_shape_create_box(const double *half_extents, cxb_handle *out_shape);
CXB_API cxb_status cxb_shape_create_sphere(double radius, cxb_handle *out_shape);
/* A cylinder of RADIUS and LENGTH centred on its origin. */
CXB_API cxb_status cxb_shape_create_cylinder(double radius, double length, cxb_handle *out_shape);
/* A capsule: a cylinder of RADIUS and LENGTH with half spheres on its ends. */
CXB_API cxb_status cxb_shape_create_capsule(double radius, double length, cxb_handle *out_shape);
/* The plane of points p with NORMAL . p = CONSTANT (for static bodies only). */
CXB_API cxb_status cxb_shape_create_plane(const double *normal, double constant,
                                          cxb_handle *out_shape);
/* The convex hull of COUNT points (3 * COUNT doubles), COUNT >= 1. */
CXB_API cxb_status cxb_shape_create_convex_hull(const double *points, int32_t count,
                                                cxb_handle *out_shape);
/* An empty compound; children are added with cxb_shape_compound_add. */
CXB_API cxb_status cxb_shape_create_compound(cxb_handle *out_shape);
/* Adds CHILD (not a plane, not a compound containing COMPOUND) to COMPOUND at
 * POSE in COMPOUND's frame.  A compound used by a body is refused. */
CXB_API cxb_status cxb_shape_compound_add(cxb_handle compound, cxb_handle child,
                                          const double *pose);
/* The shape's bounding box at POSE: min x y z, max x y z (6 doubles). */
CXB_API cxb_status cxb_shape_get_aabb(cxb_handle shape, const double *pose, double *out_aabb);
CXB_API cxb_status cxb_shape_destroy(cxb_handle shape);

/* meshes (mesh_loading.cpp), loaded through assimp */

/* Loads every triangle of the mesh file PATH (STL, DAE, OBJ ...; node
 * transforms applied, up-axis conversions ignored), each vertex multiplied by
 * SCALE (3 doubles; NULL for 1 1 1).  CXB_FILE_ERROR names PATH when there is
 * no such file, CXB_PARSE_ERROR when assimp cannot read it or it has no
 * triangles. */
CXB_API cxb_status cxb_mesh_load(const char *path, const double *scale, cxb_handle *out_mesh);
CXB_API cxb_status cxb_mesh_destroy(cxb_handle mesh);
CXB_API cxb_status cxb_mesh_counts(cxb_handle mesh, int32_t *out_vertex_count,
                                   int32_t *out_triangle_count);
/* The vertices (3 * vertex_count doubles) and the triangles' vertex indices
 * (3 * triangle_count); either pointer may be NULL. */
CXB_API cxb_status cxb_mesh_data(cxb_handle mesh, double *out_vertices, int32_t *out_indices);
/* The mesh's bounding box: min x y z, max x y z. */
CXB_API cxb_status cxb_mesh_get_aabb(cxb_handle mesh, double *out_aabb);
/* A triangle mesh shape of MESH (for static and kinematic bodies). */
CXB_API cxb_status cxb_shape_create_triangle_mesh(cxb_handle mesh, cxb_handle *out_shape);
/* The convex hull of MESH's vertices (the hull's own vertices only). */
CXB_API cxb_status cxb_shape_create_mesh_hull(cxb_handle mesh, cxb_handle *out_shape);

/* bodies (physics_bodies.cpp) */

/* A new body of SHAPE in WORLD, of KIND (enum cxb_body_kind) and MASS (kg,
 * > 0 for dynamic bodies; the inertia comes from the shape), at POSE.  Planes
 * and triangle meshes only make static or kinematic bodies. */
CXB_API cxb_status cxb_body_create(cxb_handle world, cxb_handle shape, int32_t kind, double mass,
                                   const double *pose, cxb_handle *out_body);
/* Removes BODY from its world and frees it. */
CXB_API cxb_status cxb_body_destroy(cxb_handle body);
CXB_API cxb_status cxb_body_get_world(cxb_handle body, cxb_handle *out_world);
CXB_API cxb_status cxb_body_get_pose(cxb_handle body, double *out_pose);
/* Teleports BODY to POSE (its bounding box follows at once) and wakes it. */
CXB_API cxb_status cxb_body_set_pose(cxb_handle body, const double *pose);
/* The poses of COUNT bodies (7 * COUNT doubles), and setting them. */
CXB_API cxb_status cxb_bodies_get_poses(int32_t count, const cxb_handle *bodies, double *out_poses);
CXB_API cxb_status cxb_bodies_set_poses(int32_t count, const cxb_handle *bodies, const double *poses);
/* The states of COUNT bodies (CXB_BODY_STATE_DOUBLES each), and setting them. */
CXB_API cxb_status cxb_bodies_get_states(int32_t count, const cxb_handle *bodies,
                                         double *out_states);
CXB_API cxb_status cxb_bodies_set_states(int32_t count, const cxb_handle *bodies,
                                         const double *states);
/* Linear velocity x y z, then angular velocity x y z (6 doubles). */
CXB_API cxb_status cxb_body_get_velocity(cxb_handle body, double *out_velocity);
CXB_API cxb_status cxb_body_set_velocity(cxb_handle body, const double *velocity);
CXB_API cxb_status cxb_body_get_kind(cxb_handle body, int32_t *out_kind);
/* Makes BODY static, dynamic or kinematic, keeping its mass and pose; its
 * collision group and mask become the new kind's defaults unless they were set. */
CXB_API cxb_status cxb_body_set_kind(cxb_handle body, int32_t kind);
CXB_API cxb_status cxb_body_get_mass(cxb_handle body, double *out_mass);
CXB_API cxb_status cxb_body_set_mass(cxb_handle body, double mass);
/* Friction, rolling friction and restitution (Bullet's defaults: 0.5 0 0). */
CXB_API cxb_status cxb_body_set_material(cxb_handle body, double friction,
                                         double rolling_friction, double restitution);
CXB_API cxb_status cxb_body_get_activation(cxb_handle body, int32_t *out_state);
/* Sets the activation state (enum cxb_activation_state); CXB_ACTIVE also
 * restarts the body's deactivation timer. */
CXB_API cxb_status cxb_body_set_activation(cxb_handle body, int32_t state);
CXB_API cxb_status cxb_body_get_collision_filter(cxb_handle body, int32_t *out_group,
                                                 int32_t *out_mask);
CXB_API cxb_status cxb_body_set_collision_filter(cxb_handle body, int32_t group, int32_t mask);
/* The body's bounding box: min x y z, max x y z (6 doubles), and those of
 * COUNT bodies (6 * COUNT doubles). */
CXB_API cxb_status cxb_body_get_aabb(cxb_handle body, double *out_aabb);
CXB_API cxb_status cxb_bodies_get_aabbs(int32_t count, const cxb_handle *bodies, double *out_aabbs);

/* queries (physics_queries.cpp).  They see the bodies' poses as last set or
 * simulated; none of them changes the world. */

/* The contact points of BODY with every other body at a distance below
 * MAX_DISTANCE (0: touching or penetrating).  At most CAPACITY are written to
 * OUT_CONTACTS (BODY is body_a); *OUT_COUNT receives how many there are, which
 * may exceed CAPACITY (call again with more room). */
CXB_API cxb_status cxb_body_contacts(cxb_handle body, double max_distance, int32_t capacity,
                                     cxb_contact *out_contacts, int32_t *out_count);
/* The same between BODY_A and BODY_B only; with MAX_DISTANCE > 0 these are the
 * closest points of the two when nearer than MAX_DISTANCE. */
CXB_API cxb_status cxb_body_pair_contacts(cxb_handle body_a, cxb_handle body_b,
                                          double max_distance, int32_t capacity,
                                          cxb_contact *out_contacts, int32_t *out_count);
/* The closest points of BODY_A and BODY_B if nearer than MAX_DISTANCE:
 * *OUT_FOUND is 1 and *OUT_CONTACT the deepest or nearest point, else 0. */
CXB_API cxb_status cxb_body_closest_points(cxb_handle body_a, cxb_handle body_b,
                                           double max_distance, cxb_contact *out_contact,
                                           int32_t *out_found);
/* The contact points of all pairs of bodies the simulation considers
 * (collision groups and masks apply) nearer than MAX_DISTANCE, after updating
 * them for the current poses.  CAPACITY and *OUT_COUNT as for cxb_body_contacts. */
CXB_API cxb_status cxb_world_contacts(cxb_handle world, double max_distance, int32_t capacity,
                                      cxb_contact *out_contacts, int32_t *out_count);
/* Batched contact tests: OUT_IN_CONTACT[i] is 1 when BODIES[i] has a contact
 * nearer than MARGIN with any other body, else 0. */
CXB_API cxb_status cxb_bodies_contact_test(int32_t count, const cxb_handle *bodies, double margin,
                                           int32_t *out_in_contact);
/* Batched pairwise tests: OUT_IN_CONTACT[i] is 1 when BODIES_A[i] and
 * BODIES_B[i] are nearer than MARGIN, else 0. */
CXB_API cxb_status cxb_body_pairs_contact_test(int32_t count, const cxb_handle *bodies_a,
                                               const cxb_handle *bodies_b, double margin,
                                               int32_t *out_in_contact);
/* The distinct bodies each of COUNT BODIES touches (nearer than MARGIN), as
 * pairs (body i, other): OUT_PAIRS receives at most CAPACITY pairs (2 handles
 * each), *OUT_COUNT how many there are.  With SKIP_SAME_OBJECT nonzero, the
 * bodies that share body i's object id (when it is not 0; see rendering) are
 * not tested, so an object's own parts do not count. */
CXB_API cxb_status cxb_bodies_touching(int32_t count, const cxb_handle *bodies, double margin,
                                       int32_t skip_same_object, int32_t capacity,
                                       cxb_handle *out_pairs, int32_t *out_count);
/* The first body the ray FROM -> TO (3 doubles each) hits. */
CXB_API cxb_status cxb_world_ray_test(cxb_handle world, const double *from, const double *to,
                                      cxb_ray_hit *out_hit);
/* COUNT rays in one call: ray i runs from RAYS[6i..6i+2] to RAYS[6i+3..6i+5];
 * OUT_BODIES[i] receives the body it hits first (0: none) and
 * OUT_HITS[7i..7i+6] the hit point x y z, the normal there x y z and the
 * fraction (zeros and 1 when it hits nothing). */
CXB_API cxb_status cxb_world_ray_test_batch(cxb_handle world, int32_t count, const double *rays,
                                            cxb_handle *out_bodies, double *out_hits);
/* ---- end of physics ---- */

/* ---- rendering (physics owner) ---- */
/* A renderer (handle kind renderer) draws the bodies of a world, as their
 * collision shapes, off-screen through OSMesa (no display needed) into images
 * of its own size.  A CAMERA is CXB_CAMERA_DOUBLES doubles: its pose (7), the
 * vertical field of view (rad), the near and the far clipping distance (m);
 * it looks along its pose's +x axis with +z up (+y is the image's left).
 * Images are row-major from the top-left pixel.  Bodies outside the camera's
 * view are not drawn.  For rendering, each body carries an object id (0 ..
 * 2^24-1, default 0), a colour and a visible flag; a segmentation image holds
 * per pixel the object id of the body seen there, 0 where no body is.  A
 * renderer is used by one thread at a time (calls on it are serialised). */

#define CXB_CAMERA_DOUBLES 10

/* The images a render makes (bits of OUTPUTS). */
enum cxb_render_output {
  CXB_RENDER_RGB = 1,          /* 3 bytes per pixel, lit colours */
  CXB_RENDER_DEPTH = 2,        /* a float per pixel: metres along the view axis, 0: nothing */
  CXB_RENDER_SEGMENTATION = 4  /* an int32 per pixel: the object id seen */
};

typedef struct cxb_visibility {
  int64_t visible_pixels;  /* the object's pixels in the whole scene seen by the camera */
  int64_t object_pixels;   /* the object's pixels with nothing else drawn: as the camera
                              sees it when it lies inside the image, else the larger of
                              that and the view from the camera's position looking at
                              the centre of the object's bounding box */
  int32_t occluder_count;  /* distinct object ids drawn over the object (all, even
                              beyond the capacity given) */
  int32_t reserved;        /* 0 */
} cxb_visibility;

CXB_API cxb_status cxb_body_set_object_id(cxb_handle body, int32_t object_id);
CXB_API cxb_status cxb_body_get_object_id(cxb_handle body, int32_t *out_object_id);
/* RGBA, each in 0..1 (default 0.6 0.6 0.6 1). */
CXB_API cxb_status cxb_body_set_color(cxb_handle body, const double *rgba);
/* 0: the body is never drawn (it still collides); 1: drawn (the default). */
CXB_API cxb_status cxb_body_set_visible(cxb_handle body, int32_t visible);

/* A new renderer of images WIDTH x HEIGHT pixels (1 .. 4096 each). */
CXB_API cxb_status cxb_renderer_create(int32_t width, int32_t height, cxb_handle *out_renderer);
CXB_API cxb_status cxb_renderer_destroy(cxb_handle renderer);
CXB_API cxb_status cxb_renderer_size(cxb_handle renderer, int32_t *out_width, int32_t *out_height);
/* Renders WORLD from CAMERA into the images OUTPUTS names (enum
 * cxb_render_output bits); ONLY_OBJECT_ID > 0 draws only the bodies with that
 * object id, 0 draws every visible body. */
CXB_API cxb_status cxb_renderer_render(cxb_handle renderer, cxb_handle world, const double *camera,
                                       int32_t outputs, int32_t only_object_id);
/* The images of the last render (width * height pixels each);
 * CXB_INVALID_ARGUMENT when the last render did not make that image. */
CXB_API cxb_status cxb_renderer_read_rgb(cxb_handle renderer, uint8_t *out_rgb);
CXB_API cxb_status cxb_renderer_read_depth(cxb_handle renderer, float *out_depth);
CXB_API cxb_status cxb_renderer_read_segmentation(cxb_handle renderer, int32_t *out_segmentation);
/* How many bodies and triangles the last render drew (over all its passes). */
CXB_API cxb_status cxb_renderer_statistics(cxb_handle renderer, int32_t *out_bodies,
                                           int64_t *out_triangles);
/* How much of the object with id OBJECT_ID (> 0) CAMERA sees in WORLD, by
 * rendering segmentations; the ids of the objects occluding it go to
 * OUT_OCCLUDERS (room for CAPACITY; may be NULL with CAPACITY 0).  An object
 * with no visible body has 0 object pixels. */
CXB_API cxb_status cxb_renderer_object_visibility(cxb_handle renderer, cxb_handle world,
                                                  const double *camera, int32_t object_id,
                                                  int32_t capacity, int32_t *out_occluders,
                                                  cxb_visibility *out_visibility);
/* ---- end of rendering ---- */

/* ---- URDF models (model owner) ---- */
/* A URDF model is a URDF file or string parsed by urdfdom into a flat
 * description (handle kind urdf_model).  Its numbering, which every function
 * below and the kinematics section share:
 * - links are numbered 0 .. link_count-1 in depth-first order from the root
 *   link, so link 0 is the root and every link's parent comes before it;
 *   children are visited in urdfdom's order of their joints' names;
 * - joints are numbered 0 .. joint_count-1 so that joint j is the parent joint
 *   of link j+1 (joint_count = link_count - 1).
 * Every pose is 7 doubles x y z qx qy qz qw (quaternions normalised), every
 * origin is relative to the parent frame as in the URDF (a joint's origin is in
 * its parent link's frame, a geometry's or inertial's in its link's frame).
 * Names and file names returned through const char* pointers stay valid until
 * cxb_urdf_destroy of their model. */

/* Geometry types (cxb_urdf_geometry_info.type). */
enum cxb_urdf_geometry_type {
  CXB_GEOMETRY_BOX = 0,      /* size = x, y, z edge lengths */
  CXB_GEOMETRY_CYLINDER = 1, /* size = radius, length (along the local z), 0 */
  CXB_GEOMETRY_SPHERE = 2,   /* size = radius, 0, 0 */
  CXB_GEOMETRY_MESH = 3      /* mesh_file, mesh_scale; size = 0, 0, 0 */
};

/* Joint types (cxb_urdf_joint_info.type), as in URDF. */
enum cxb_urdf_joint_type {
  CXB_JOINT_FIXED = 0,
  CXB_JOINT_REVOLUTE = 1,   /* about axis, within lower..upper */
  CXB_JOINT_CONTINUOUS = 2, /* about axis, unlimited (has_limits = 0) */
  CXB_JOINT_PRISMATIC = 3,  /* along axis, within lower..upper */
  CXB_JOINT_FLOATING = 4,   /* kinematics treats it as fixed at its origin */
  CXB_JOINT_PLANAR = 5      /* kinematics treats it as fixed at its origin */
};

/* What loading does with a mesh file it cannot find (mesh_policy). */
enum cxb_urdf_mesh_policy {
  /* Fail with CXB_FILE_ERROR; the message's first line names the URDF and the
   * number of missing files, then one line per missing file:
   * "  <uri as written> (link <name>, visual|collision), looked for <paths>". */
  CXB_MESHES_REQUIRED = 0,
  /* Load; each missing mesh becomes a bounding primitive (replaced = 1): the
   * link's first geometry of the other kind (collision for a visual, visual for
   * a collision) that is not itself a missing mesh; else the box with the
   * link's inertia (edge lengths from the principal moments and the mass, at
   * the inertial origin); else a 0.05 m cube at the link's origin. */
  CXB_MESHES_REPLACE_MISSING = 1,
  /* Load; missing meshes stay meshes with mesh_found = 0 and mesh_file the
   * first place looked for. */
  CXB_MESHES_KEEP_MISSING = 2
};

typedef struct cxb_urdf_link_info {
  const char *name;
  int32_t parent_joint;    /* joint index, -1 for the root link */
  int32_t visual_count;    /* geometries for cxb_urdf_link_geometry */
  int32_t collision_count;
  int32_t has_inertial;    /* 0: mass 0, identity inertial origin, zero inertia */
  double mass;             /* kg */
  double inertial_origin[7];
  double inertia[6];       /* ixx ixy ixz iyy iyz izz about the inertial origin */
} cxb_urdf_link_info;

typedef struct cxb_urdf_geometry_info {
  int32_t type;            /* enum cxb_urdf_geometry_type */
  int32_t mesh_found;      /* meshes: 1 when mesh_file exists; others 1 */
  int32_t replaced;        /* 1: a bounding primitive standing in for a missing mesh */
  int32_t has_color;       /* visuals with a material colour: 1 */
  double origin[7];        /* in the link's frame */
  double size[3];          /* see enum cxb_urdf_geometry_type */
  double mesh_scale[3];    /* meshes: the URDF's scale (1 1 1 when absent) */
  double color[4];         /* r g b a in 0..1 when has_color */
  const char *mesh_file;   /* meshes: the resolved absolute file name; else "" */
  const char *mesh_uri;    /* meshes (and replaced ones): the filename as written; else "" */
  const char *material;    /* visuals: the material name or ""; collisions: "" */
  const char *name;        /* the <visual>/<collision> name attribute or "" */
} cxb_urdf_geometry_info;

typedef struct cxb_urdf_joint_info {
  const char *name;
  int32_t type;            /* enum cxb_urdf_joint_type */
  int32_t parent_link;     /* link index */
  int32_t child_link;      /* link index (= joint index + 1) */
  int32_t has_limits;      /* 1 for revolute and prismatic: lower/upper are valid */
  int32_t mimic_joint;     /* joint index this one mimics, -1 for none */
  int32_t reserved;        /* 0 */
  double origin[7];        /* parent link frame -> joint frame (= child link frame at 0) */
  double axis[3];          /* unit vector in the joint frame; 1 0 0 for fixed joints */
  double lower, upper;     /* rad or m; 0 0 without limits */
  double effort, velocity; /* from <limit>; 0 when absent */
  double mimic_multiplier; /* position = multiplier * position(mimic_joint) + offset */
  double mimic_offset;
} cxb_urdf_joint_info;

/* A mesh reference that was not found (CXB_MESHES_REPLACE_MISSING and
 * CXB_MESHES_KEEP_MISSING record them). */
typedef struct cxb_urdf_missing_mesh_info {
  const char *uri;         /* the filename as written in the URDF */
  const char *looked_for;  /* the candidate paths tried, separated by ':'; for a
                              package:// name that no directory could hold:
                              "nowhere (no search path directory holds its package)" */
  int32_t link;            /* link index */
  int32_t collision;       /* 0: a visual, 1: a collision geometry */
  int32_t index;           /* the geometry's index among the link's visuals or collisions */
  int32_t reserved;        /* 0 */
} cxb_urdf_missing_mesh_info;

/* Parse the URDF file PATH.  Mesh file names are resolved:
 * - "package://NAME/REST": for each directory D of SEARCH_PATH in order, D/NAME/REST,
 *   then D/REST when D's own name is NAME; then A/REST for each ancestor A of the
 *   URDF file's directory (itself first) whose name is NAME;
 * - "file://ABS" and absolute paths: as they are;
 * - relative paths: against the URDF file's directory, then each D of SEARCH_PATH.
 * SEARCH_PATH is a ':'-separated list of directories, or NULL or "" for none.
 * Fails with CXB_FILE_ERROR when PATH cannot be read (or with missing meshes
 * under CXB_MESHES_REQUIRED), and with CXB_PARSE_ERROR when urdfdom refuses it:
 * the message is "urdf file <PATH> does not parse: " followed by everything
 * urdfdom logged through console_bridge, or when a mimic joint names a joint
 * that does not exist.  On success *OUT_MODEL is a new urdf_model handle. */
CXB_API cxb_status cxb_urdf_load_file(const char *path, const char *search_path,
                                      int32_t mesh_policy, cxb_handle *out_model);
/* The same for the URDF text XML; SOURCE_NAME names it in messages (NULL:
 * "<string>") and BASE_DIRECTORY (NULL or "": the current directory) stands in
 * for the file's directory in resolving relative and package:// names. */
CXB_API cxb_status cxb_urdf_load_string(const char *xml, const char *source_name,
                                        const char *base_directory, const char *search_path,
                                        int32_t mesh_policy, cxb_handle *out_model);
CXB_API cxb_status cxb_urdf_destroy(cxb_handle model);

/* The robot's name attribute, and the file it came from (SOURCE_NAME for strings). */
CXB_API cxb_status cxb_urdf_name(cxb_handle model, const char **out_name);
CXB_API cxb_status cxb_urdf_source(cxb_handle model, const char **out_source);
/* The numbers of links, of joints (link_count - 1), and of missing meshes recorded. */
CXB_API cxb_status cxb_urdf_counts(cxb_handle model, int32_t *out_link_count,
                                   int32_t *out_joint_count, int32_t *out_missing_mesh_count);
/* Link, joint and missing mesh INDEX; CXB_NOT_FOUND when INDEX is out of range. */
CXB_API cxb_status cxb_urdf_link(cxb_handle model, int32_t index, cxb_urdf_link_info *out_link);
CXB_API cxb_status cxb_urdf_joint(cxb_handle model, int32_t index, cxb_urdf_joint_info *out_joint);
CXB_API cxb_status cxb_urdf_missing_mesh(cxb_handle model, int32_t index,
                                         cxb_urdf_missing_mesh_info *out_missing);
/* Geometry INDEX of link LINK: a visual when COLLISION is 0, else a collision. */
CXB_API cxb_status cxb_urdf_link_geometry(cxb_handle model, int32_t link, int32_t collision,
                                          int32_t index, cxb_urdf_geometry_info *out_geometry);
/* The index of the link or joint named NAME; CXB_NOT_FOUND names it otherwise. */
CXB_API cxb_status cxb_urdf_find_link(cxb_handle model, const char *name, int32_t *out_index);
CXB_API cxb_status cxb_urdf_find_joint(cxb_handle model, const char *name, int32_t *out_index);
/* ---- end of URDF models ---- */

/* ---- kinematics: forward kinematics, Jacobians, inverse kinematics (model owner) ---- */
/* A kinematic model (handle kind kinematic_model) is made from a URDF model and
 * keeps its own copy of what it needs (the URDF model may be destroyed after).
 * Links and joints have the URDF model's indices.  Its VARIABLES are the
 * revolute, continuous and prismatic joints that do not mimic another joint,
 * numbered 0 .. variable_count-1 in joint order; a POSITIONS vector has one
 * value per variable.  A mimic joint's position is multiplier * (its master's
 * position) + offset (masters that are themselves mimics are followed).
 * Fixed, floating and planar joints stay at their origins.  Nothing here clamps
 * implicitly: cxb_kinematic_clamp does that on request.
 * Link poses are relative to the root link's frame. */

typedef struct cxb_kinematic_variable_info {
  const char *name;        /* the joint's name */
  int32_t joint;           /* URDF joint index */
  int32_t type;            /* CXB_JOINT_REVOLUTE, CONTINUOUS or PRISMATIC */
  int32_t has_limits;      /* 0 for continuous joints */
  int32_t reserved;        /* 0 */
  double lower, upper;     /* the URDF limits (0 0 when has_limits = 0) */
  double velocity;         /* the URDF velocity limit */
} cxb_kinematic_variable_info;

/* A new kinematic model of the URDF model URDF_MODEL. */
CXB_API cxb_status cxb_kinematic_create(cxb_handle urdf_model, cxb_handle *out_model);
CXB_API cxb_status cxb_kinematic_destroy(cxb_handle model);
CXB_API cxb_status cxb_kinematic_counts(cxb_handle model, int32_t *out_link_count,
                                        int32_t *out_variable_count);
CXB_API cxb_status cxb_kinematic_variable(cxb_handle model, int32_t index,
                                          cxb_kinematic_variable_info *out_variable);
/* The variable index of joint JOINT (URDF joint index): -1 when JOINT is not a
 * variable (fixed, floating, planar or mimic). */
CXB_API cxb_status cxb_kinematic_joint_variable(cxb_handle model, int32_t joint,
                                                int32_t *out_variable);
/* Clamp POSITIONS (COUNT = variable_count values) into the limits, in place;
 * continuous joints are left alone.  *OUT_CLAMPED (may be NULL) receives how
 * many values changed.  NaNs are refused with CXB_INVALID_ARGUMENT. */
CXB_API cxb_status cxb_kinematic_clamp(cxb_handle model, double *positions, int32_t count,
                                       int32_t *out_clamped);
/* Every joint's position (JOINT_COUNT = the URDF joint count values) for
 * POSITIONS: variables as given, mimic joints followed, the others 0. */
CXB_API cxb_status cxb_kinematic_joint_positions(cxb_handle model, const double *positions,
                                                 int32_t count, double *out_joint_positions,
                                                 int32_t joint_count);
/* Forward kinematics of all links: OUT_POSES receives LINK_COUNT poses (7 *
 * link_count doubles, link i at 7*i), each relative to the root link.  COUNT
 * must be variable_count and LINK_COUNT link_count (else CXB_INVALID_ARGUMENT). */
CXB_API cxb_status cxb_kinematic_link_poses(cxb_handle model, const double *positions,
                                            int32_t count, double *out_poses,
                                            int32_t link_count);
/* The same for BATCH position vectors (BATCH * variable_count doubles), writing
 * BATCH * link_count poses. */
CXB_API cxb_status cxb_kinematic_link_poses_batch(cxb_handle model, int32_t batch,
                                                  const double *positions, int32_t count,
                                                  double *out_poses, int32_t link_count);

/* A chain runs from link BASE (an ancestor of TIP, or TIP itself) down to link
 * TIP.  Its own variables are the model's variables on the joints between them,
 * in order from base to tip; a chain POSITIONS vector has one value per chain
 * variable.  A mimic joint on the chain must mimic a variable of the chain
 * (else CXB_INVALID_ARGUMENT).  Chains belong to their model: *OUT_CHAIN is a
 * small index, valid until the model is destroyed; the same BASE and TIP give
 * the same index again.  Unknown link names fail with CXB_NOT_FOUND. */
CXB_API cxb_status cxb_kinematic_chain(cxb_handle model, const char *base, const char *tip,
                                       int32_t *out_chain);
/* The chain's variable count, and the model variable index of each chain
 * variable (OUT_VARIABLES, room for CAPACITY; may be NULL with CAPACITY 0). */
CXB_API cxb_status cxb_kinematic_chain_variables(cxb_handle model, int32_t chain,
                                                 int32_t *out_count, int32_t *out_variables,
                                                 int32_t capacity);
/* The tip's pose relative to the base for chain POSITIONS (COUNT values). */
CXB_API cxb_status cxb_kinematic_chain_pose(cxb_handle model, int32_t chain,
                                            const double *positions, int32_t count,
                                            double *out_pose);
/* The geometric Jacobian at the tip's origin, expressed in the base frame:
 * 6 rows (linear velocity x y z, then angular velocity x y z) by COUNT columns,
 * row-major in OUT_JACOBIAN (6 * COUNT doubles). */
CXB_API cxb_status cxb_kinematic_chain_jacobian(cxb_handle model, int32_t chain,
                                                const double *positions, int32_t count,
                                                double *out_jacobian);

/* Why an IK solve ended (cxb_ik_result.outcome). */
enum cxb_ik_outcome {
  CXB_IK_SOLVED = 0,        /* within both tolerances and the joint limits */
  CXB_IK_OUT_OF_REACH = 1,  /* the goal position is farther from the chain's first
                               joint than the chain can stretch; nothing tried */
  CXB_IK_JOINT_LIMITS = 2,  /* no attempt solved, and the best one stalled with joints
                               held at their limits */
  CXB_IK_NOT_CONVERGED = 3  /* no attempt solved, and the best one ran out of iterations
                               or stalled with no joint at a limit */
};

typedef struct cxb_ik_options {
  uint64_t random_seed;         /* seeds the restarts' random configurations */
  int32_t max_attempts;         /* the seed, then random restarts (<= 0: 1) */
  int32_t max_iterations;       /* per attempt (<= 0: 100) */
  double position_tolerance;    /* m (<= 0: 1e-5) */
  double orientation_tolerance; /* rad (<= 0: 1e-5) */
} cxb_ik_options;

typedef struct cxb_ik_result {
  int32_t outcome;              /* enum cxb_ik_outcome */
  int32_t attempts;             /* attempts made (0 for out of reach) */
  int32_t iterations;           /* iterations over all attempts */
  int32_t reserved;             /* 0 */
  double position_error;        /* m, of the returned (best) positions */
  double orientation_error;     /* rad, of the returned (best) positions */
} cxb_ik_result;

/* Inverse kinematics of chain CHAIN: chain positions that put the tip at GOAL
 * (a pose relative to the chain's base), by Levenberg-Marquardt within the
 * limits starting from SEED (COUNT chain positions; clamped first), then from
 * random configurations drawn within the limits (continuous joints in -pi..pi).
 * Joints at a limit that a step would push past it are held for that step; an
 * attempt that does not halve its squared error within 3 iterations is
 * abandoned for the next one.  OUT_POSITIONS (COUNT values)
 * always receives the best configuration found, within the limits, with each
 * continuous joint's value the one nearest its seed value; *OUT_RESULT says
 * whether it solved.  A failed solve is CXB_OK with outcome != CXB_IK_SOLVED;
 * errors are for bad arguments only.  OPTIONS may be NULL for the defaults
 * (seed 0, 1 attempt). */
CXB_API cxb_status cxb_kinematic_chain_ik(cxb_handle model, int32_t chain, const double *goal,
                                          const double *seed, int32_t count,
                                          const cxb_ik_options *options,
                                          double *out_positions, cxb_ik_result *out_result);
/* BATCH solves in one call: goal i at GOALS + 7*i, seed i at SEEDS + COUNT*i,
 * answer i at OUT_POSITIONS + COUNT*i and OUT_RESULTS[i]; solve i uses the
 * random seed options->random_seed + i. */
CXB_API cxb_status cxb_kinematic_chain_ik_batch(cxb_handle model, int32_t chain, int32_t batch,
                                                const double *goals, const double *seeds,
                                                int32_t count, const cxb_ik_options *options,
                                                double *out_positions, cxb_ik_result *out_results);
/* ---- end of kinematics ---- */

#ifdef __cplusplus
}
#endif

#endif /* CRAM_XFORM_BULLET_H */
