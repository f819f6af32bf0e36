// urdf_model.hpp -- the flat URDF description urdfdom's parse is turned into.
#ifndef CXB_URDF_MODEL_HPP
#define CXB_URDF_MODEL_HPP

#include <string>
#include <vector>

#include "cram_xform_bullet.h"
#include "handles.hpp"

namespace cxb {

struct UrdfGeometry {
  int32_t type = CXB_GEOMETRY_BOX;
  bool mesh_found = true;
  bool replaced = false;
  bool has_color = false;
  double origin[7] = {0, 0, 0, 0, 0, 0, 1};
  double size[3] = {0, 0, 0};
  double mesh_scale[3] = {1, 1, 1};
  double color[4] = {0, 0, 0, 0};
  std::string mesh_file, mesh_uri, material, name;
};

struct UrdfLink {
  std::string name;
  int32_t parent_joint = -1;
  bool has_inertial = false;
  double mass = 0;
  double inertial_origin[7] = {0, 0, 0, 0, 0, 0, 1};
  double inertia[6] = {0, 0, 0, 0, 0, 0};
  std::vector<UrdfGeometry> visuals, collisions;
};

struct UrdfJoint {
  std::string name;
  int32_t type = CXB_JOINT_FIXED;
  int32_t parent_link = -1, child_link = -1;
  bool has_limits = false;
  int32_t mimic_joint = -1;
  double origin[7] = {0, 0, 0, 0, 0, 0, 1};
  double axis[3] = {1, 0, 0};
  double lower = 0, upper = 0, effort = 0, velocity = 0;
  double mimic_multiplier = 1, mimic_offset = 0;
};

struct UrdfMissingMesh {
  std::string uri, looked_for;
  int32_t link = -1;
  bool collision = false;
  int32_t index = 0;
};

// Links in depth-first order from the root; joint j is the parent joint of link j+1.
struct UrdfModel {
  std::string name, source;
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
  std::vector<UrdfMissingMesh> missing_meshes;
};

extern HandleTable<UrdfModel> urdf_models;

}  // namespace cxb

#endif  // CXB_URDF_MODEL_HPP
