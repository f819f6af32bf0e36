// bounding_primitives.cpp -- primitives standing in for a URDF link's missing meshes.
#include "bounding_primitives.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace cxb {

namespace {

const double fallback_cube_edge = 0.05;
const double smallest_inertia_box_edge = 0.01;

bool usable(const UrdfGeometry &geometry) { return geometry.mesh_found; }

// The box of uniform density whose mass and inertia are the link's: its edges
// along the principal axes of the inertia tensor.  False when the link has no
// inertia to go by.
bool inertia_box(const UrdfLink &link, UrdfGeometry &box) {
  if (!link.has_inertial || !(link.mass > 0)) return false;
  const double *i = link.inertia;
  Eigen::Matrix3d tensor;
  tensor << i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(tensor);
  if (solver.info() != Eigen::Success) return false;
  Eigen::Vector3d moments = solver.eigenvalues();
  if (!(moments.maxCoeff() > 0)) return false;
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  for (int k = 0; k < 3; ++k) {
    double squared = 6.0 * (moments.sum() - 2.0 * moments[k]) / link.mass;
    box.size[k] = std::max(smallest_inertia_box_edge, std::sqrt(std::max(0.0, squared)));
  }
  const double *o = link.inertial_origin;
  Eigen::Quaterniond origin_rotation(o[6], o[3], o[4], o[5]);
  Eigen::Quaterniond rotation = (origin_rotation * Eigen::Quaterniond(axes)).normalized();
  box.type = CXB_GEOMETRY_BOX;
  std::copy(o, o + 3, box.origin);
  box.origin[3] = rotation.x();
  box.origin[4] = rotation.y();
  box.origin[5] = rotation.z();
  box.origin[6] = rotation.w();
  return true;
}

UrdfGeometry replacement(const UrdfLink &link, bool collision) {
  UrdfGeometry result;
  const std::vector<UrdfGeometry> &others = collision ? link.visuals : link.collisions;
  auto other = std::find_if(others.begin(), others.end(), usable);
  if (other != others.end()) {
    result = *other;
  } else if (!inertia_box(link, result)) {
    result.type = CXB_GEOMETRY_BOX;
    std::fill(result.size, result.size + 3, fallback_cube_edge);
  }
  return result;
}

}  // namespace

void replace_missing_meshes(UrdfModel &model) {
  for (const UrdfMissingMesh &missing : model.missing_meshes) {
    UrdfLink &link = model.links[missing.link];
    std::vector<UrdfGeometry> &geometries = missing.collision ? link.collisions : link.visuals;
    UrdfGeometry &original = geometries[missing.index];
    UrdfGeometry stand_in = replacement(link, missing.collision);
    stand_in.replaced = true;
    stand_in.mesh_found = true;
    stand_in.mesh_uri = original.mesh_uri;
    stand_in.name = original.name;
    stand_in.material = original.material;
    stand_in.has_color = original.has_color;
    std::copy(original.color, original.color + 4, stand_in.color);
    if (stand_in.type != CXB_GEOMETRY_MESH) {
      stand_in.mesh_file.clear();
      std::fill(stand_in.mesh_scale, stand_in.mesh_scale + 3, 1.0);
    }
    original = stand_in;
  }
}

}  // namespace cxb
