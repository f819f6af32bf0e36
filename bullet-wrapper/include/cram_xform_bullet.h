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
/* ---- end of physics ---- */

/* ---- rendering (physics owner) ---- */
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
  CXB_IK_JOINT_LIMITS = 2,  /* every attempt stalled with joints held at their limits */
  CXB_IK_NOT_CONVERGED = 3  /* every attempt ran out of iterations or stalled */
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
 * random configurations drawn within the limits.  OUT_POSITIONS (COUNT values)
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
