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
/* ---- end of URDF models ---- */

/* ---- kinematics: forward kinematics, Jacobians, inverse kinematics (model owner) ---- */
/* ---- end of kinematics ---- */

#ifdef __cplusplus
}
#endif

#endif /* CRAM_XFORM_BULLET_H */
