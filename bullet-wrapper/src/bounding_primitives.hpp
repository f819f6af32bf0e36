// bounding_primitives.hpp -- primitives standing in for a URDF link's missing meshes.
#ifndef CXB_BOUNDING_PRIMITIVES_HPP
#define CXB_BOUNDING_PRIMITIVES_HPP

#include "urdf_model.hpp"

namespace cxb {

// Replaces every geometry of MODEL recorded in its missing_meshes by a bounding
// primitive, by the rules of CXB_MESHES_REPLACE_MISSING.
void replace_missing_meshes(UrdfModel &model);

}  // namespace cxb

#endif  // CXB_BOUNDING_PRIMITIVES_HPP
