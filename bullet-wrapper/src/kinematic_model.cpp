// kinematic_model.cpp -- a URDF's kinematic tree: joint variables, mimic joints, chains, FK, Jacobians.
#include "kinematic_model.hpp"

#include <cmath>
#include <limits>

#include "error.hpp"
#include "urdf_model.hpp"

namespace cxb {

HandleTable<KinematicModel> kinematic_models(HandleKind::kinematic_model);

Eigen::Matrix3d axis_rotation(const Eigen::Vector3d &axis, double angle) {
  double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  double x = axis.x(), y = axis.y(), z = axis.z();
  Eigen::Matrix3d r;
  r << t * x * x + c, t * x * y - s * z, t * x * z + s * y,
       t * x * y + s * z, t * y * y + c, t * y * z - s * x,
       t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return r;
}

int principal_axis_of(const Eigen::Vector3d &axis) {
  for (int k = 0; k < 3; ++k)
    if (axis[k] == 1.0 && axis[(k + 1) % 3] == 0.0 && axis[(k + 2) % 3] == 0.0) return k;
  return -1;
}

void rotate_about(Eigen::Matrix3d &rotation, const Eigen::Vector3d &axis, int principal_axis,
                  double angle) {
  if (principal_axis < 0) {
    rotation = rotation * axis_rotation(axis, angle);
    return;
  }
  // About axis k only the other two columns turn: (a, b) -> (c a + s b, c b - s a).
  double c = std::cos(angle), s = std::sin(angle);
  int i = (principal_axis + 1) % 3, j = (principal_axis + 2) % 3;
  Eigen::Vector3d a = rotation.col(i), b = rotation.col(j);
  rotation.col(i) = c * a + s * b;
  rotation.col(j) = c * b - s * a;
}

void chain_forward(const KinematicChain &chain, const double *q, ChainState &state) {
  size_t count = chain.segments.size();
  if (state.axes.size() != count) {
    state.axes.resize(count);
    state.origins.resize(count);
  }
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < count; ++k) {
    const ChainSegment &segment = chain.segments[k];
    position += rotation * segment.translation;
    if (segment.rotated) rotation = rotation * segment.rotation;
    double value = segment.offset;
    if (segment.variable >= 0) value += segment.multiplier * q[segment.variable];
    Eigen::Vector3d axis = segment.principal_axis >= 0 ? Eigen::Vector3d(rotation.col(segment.principal_axis))
                                                       : Eigen::Vector3d(rotation * segment.axis);
    state.axes[k] = axis;
    state.origins[k] = position;
    if (segment.prismatic) {
      position += value * axis;
    } else {
      rotate_about(rotation, segment.axis, segment.principal_axis, value);
    }
  }
  state.position = position + rotation * chain.tip_translation;
  state.rotation = rotation * chain.tip_rotation;
}

void chain_jacobian(const KinematicChain &chain, const ChainState &state,
                    Eigen::Matrix<double, 6, Eigen::Dynamic> &jacobian) {
  jacobian.setZero(6, static_cast<Eigen::Index>(chain.variables.size()));
  for (size_t k = 0; k < chain.segments.size(); ++k) {
    const ChainSegment &segment = chain.segments[k];
    if (segment.variable < 0) continue;
    const Eigen::Vector3d &axis = state.axes[k];
    if (segment.prismatic) {
      jacobian.block<3, 1>(0, segment.variable) += segment.multiplier * axis;
    } else {
      jacobian.block<3, 1>(0, segment.variable) +=
          segment.multiplier * axis.cross(state.position - state.origins[k]);
      jacobian.block<3, 1>(3, segment.variable) += segment.multiplier * axis;
    }
  }
}

void write_pose(const Eigen::Matrix3d &rotation, const Eigen::Vector3d &position, double *out) {
  Eigen::Quaterniond quaternion(rotation);
  quaternion.normalize();
  out[0] = position.x();
  out[1] = position.y();
  out[2] = position.z();
  out[3] = quaternion.x();
  out[4] = quaternion.y();
  out[5] = quaternion.z();
  out[6] = quaternion.w();
}

namespace {

const int max_mimic_depth = 64;

Eigen::Matrix3d pose_rotation(const double *pose) {
  return Eigen::Quaterniond(pose[6], pose[3], pose[4], pose[5]).normalized().toRotationMatrix();
}

cxb_status build(const UrdfModel &urdf, KinematicModel &model) {
  model.link_count = static_cast<int32_t>(urdf.links.size());
  for (const UrdfLink &link : urdf.links) model.link_names.push_back(link.name);
  model.joints.resize(urdf.joints.size());
  for (size_t j = 0; j < urdf.joints.size(); ++j) {
    const UrdfJoint &source = urdf.joints[j];
    KinematicJoint &joint = model.joints[j];
    joint.name = source.name;
    joint.type = source.type;
    joint.parent_link = source.parent_link;
    joint.child_link = source.child_link;
    joint.origin_rotation = pose_rotation(source.origin);
    joint.origin_translation = Eigen::Vector3d(source.origin[0], source.origin[1], source.origin[2]);
    joint.axis = Eigen::Vector3d(source.axis[0], source.axis[1], source.axis[2]);
    joint.rotated = !joint.origin_rotation.isIdentity(0.0);
    joint.principal_axis = principal_axis_of(joint.axis);
    if (joint.moves() && source.mimic_joint < 0) {
      joint.variable = static_cast<int32_t>(model.variables.size());
      KinematicVariable variable;
      variable.name = source.name;
      variable.joint = static_cast<int32_t>(j);
      variable.type = source.type;
      variable.has_limits = source.has_limits;
      variable.lower = source.lower;
      variable.upper = source.upper;
      variable.velocity = source.velocity;
      model.variables.push_back(variable);
    }
  }
  for (size_t j = 0; j < urdf.joints.size(); ++j) {
    KinematicJoint &joint = model.joints[j];
    if (!joint.moves() || urdf.joints[j].mimic_joint < 0) continue;
    double multiplier = 1, offset = 0;
    int32_t current = static_cast<int32_t>(j);
    int depth = 0;
    while (urdf.joints[current].mimic_joint >= 0) {
      if (++depth > max_mimic_depth)
        return fail(CXB_INVALID_ARGUMENT, "urdf %s: the mimic joints from %s form a cycle",
                    urdf.source.c_str(), joint.name.c_str());
      const UrdfJoint &mimic = urdf.joints[current];
      offset += multiplier * mimic.mimic_offset;
      multiplier *= mimic.mimic_multiplier;
      current = mimic.mimic_joint;
    }
    joint.variable = model.joints[current].variable;
    joint.multiplier = joint.variable >= 0 ? multiplier : 0;
    joint.offset = offset;
  }
  return CXB_OK;
}

KinematicModel *find_model(cxb_handle handle, const char *function) {
  KinematicModel *model = kinematic_models.find(handle);
  if (!model) fail(CXB_INVALID_HANDLE, "%s: %#llx is not a live kinematic model", function,
                   static_cast<unsigned long long>(handle));
  return model;
}

cxb_status check_positions(const KinematicModel &model, const double *positions, int32_t count,
                           const char *function) {
  if (count != static_cast<int32_t>(model.variables.size()))
    return fail(CXB_INVALID_ARGUMENT, "%s: %d positions given, the model has %zu variables",
                function, count, model.variables.size());
  if (count > 0 && !positions) return fail(CXB_INVALID_ARGUMENT, "%s: positions is null", function);
  for (int32_t i = 0; i < count; ++i)
    if (!std::isfinite(positions[i]))
      return fail(CXB_INVALID_ARGUMENT, "%s: the position of %s is not a finite number",
                  function, model.variables[i].name.c_str());
  return CXB_OK;
}

double joint_position(const KinematicJoint &joint, const double *positions) {
  if (joint.variable < 0) return joint.offset;
  return joint.multiplier * positions[joint.variable] + joint.offset;
}

// The poses of all links for POSITIONS, written to OUT (7 per link).
void link_poses(const KinematicModel &model, const double *positions, double *out) {
  // Scratch kept per thread: forward kinematics runs thousands of times a second.
  thread_local std::vector<Eigen::Matrix3d> rotations;
  thread_local std::vector<Eigen::Vector3d> translations;
  rotations.resize(model.link_count);
  translations.resize(model.link_count);
  rotations[0].setIdentity();
  translations[0].setZero();
  write_pose(rotations[0], translations[0], out);
  for (const KinematicJoint &joint : model.joints) {
    const Eigen::Matrix3d &parent_rotation = rotations[joint.parent_link];
    Eigen::Vector3d translation = translations[joint.parent_link] +
                                  parent_rotation * joint.origin_translation;
    Eigen::Matrix3d rotation =
        joint.rotated ? Eigen::Matrix3d(parent_rotation * joint.origin_rotation) : parent_rotation;
    if (joint.moves()) {
      double value = joint_position(joint, positions);
      if (joint.type == CXB_JOINT_PRISMATIC) {
        translation += value * (rotation * joint.axis);
      } else {
        rotate_about(rotation, joint.axis, joint.principal_axis, value);
      }
    }
    rotations[joint.child_link] = rotation;
    translations[joint.child_link] = translation;
    write_pose(rotation, translation, out + 7 * joint.child_link);
  }
}

cxb_status make_chain(const KinematicModel &model, int32_t base, int32_t tip, KinematicChain &chain,
                      const std::string &base_name, const std::string &tip_name) {
  std::vector<int32_t> path;  // joint indices from tip up to base
  for (int32_t link = tip; link != base; link = model.joints[link - 1].parent_link) {
    if (link == 0)
      return fail(CXB_INVALID_ARGUMENT, "kinematic chain: link %s is not an ancestor of link %s",
                  base_name.c_str(), tip_name.c_str());
    path.push_back(link - 1);
  }
  chain.base_link = base;
  chain.tip_link = tip;
  for (auto j = path.rbegin(); j != path.rend(); ++j) {
    const KinematicJoint &joint = model.joints[*j];
    if (joint.variable >= 0 && model.variables[joint.variable].joint == *j)
      chain.variables.push_back(joint.variable);
  }
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  for (auto j = path.rbegin(); j != path.rend(); ++j) {
    const KinematicJoint &joint = model.joints[*j];
    translation += rotation * joint.origin_translation;
    rotation = rotation * joint.origin_rotation;
    if (!joint.moves()) continue;
    ChainSegment segment;
    segment.rotation = rotation;
    segment.translation = translation;
    segment.axis = joint.axis;
    segment.rotated = !rotation.isIdentity(0.0);
    segment.principal_axis = principal_axis_of(joint.axis);
    segment.prismatic = joint.type == CXB_JOINT_PRISMATIC;
    segment.multiplier = joint.multiplier;
    segment.offset = joint.offset;
    if (joint.variable >= 0) {
      for (size_t v = 0; v < chain.variables.size(); ++v)
        if (chain.variables[v] == joint.variable) segment.variable = static_cast<int32_t>(v);
      if (segment.variable < 0)
        return fail(CXB_INVALID_ARGUMENT,
                    "kinematic chain %s -> %s: joint %s mimics %s, which is not on the chain",
                    base_name.c_str(), tip_name.c_str(), joint.name.c_str(),
                    model.variables[joint.variable].name.c_str());
    }
    chain.segments.push_back(segment);
    rotation.setIdentity();
    translation.setZero();
  }
  chain.tip_rotation = rotation;
  chain.tip_translation = translation;
  const double infinity = std::numeric_limits<double>::infinity();
  for (int32_t variable : chain.variables) {
    const KinematicVariable &source = model.variables[variable];
    chain.lower.push_back(source.has_limits ? source.lower : -infinity);
    chain.upper.push_back(source.has_limits ? source.upper : infinity);
    chain.continuous.push_back(!source.has_limits);
  }
  // The reach bound: the lengths between consecutive joint origins, plus the
  // farthest travel of each prismatic joint.
  if (!chain.segments.empty()) {
    chain.first_joint_position = chain.segments[0].translation;
    for (size_t k = 1; k < chain.segments.size(); ++k) chain.reach += chain.segments[k].translation.norm();
    chain.reach += chain.tip_translation.norm();
    for (const ChainSegment &segment : chain.segments) {
      if (!segment.prismatic) continue;
      double lower = segment.variable >= 0 ? chain.lower[segment.variable] : 0;
      double upper = segment.variable >= 0 ? chain.upper[segment.variable] : 0;
      chain.reach += std::abs(segment.multiplier) * std::max(std::abs(lower), std::abs(upper)) +
                     std::abs(segment.offset);
    }
  } else {
    chain.first_joint_position = chain.tip_translation;
  }
  return CXB_OK;
}

cxb_status check_chain_positions(const KinematicChain &chain, const double *positions,
                                 int32_t count, const char *function) {
  if (count != static_cast<int32_t>(chain.variables.size()))
    return fail(CXB_INVALID_ARGUMENT, "%s: %d positions given, the chain has %zu variables",
                function, count, chain.variables.size());
  if (count > 0 && !positions) return fail(CXB_INVALID_ARGUMENT, "%s: positions is null", function);
  for (int32_t i = 0; i < count; ++i)
    if (!std::isfinite(positions[i]))
      return fail(CXB_INVALID_ARGUMENT, "%s: chain position %d is not a finite number", function, i);
  return CXB_OK;
}

}  // namespace

cxb_status find_chain(cxb_handle handle, int32_t chain, const char *function,
                      const KinematicChain **out_chain) {
  KinematicModel *model = find_model(handle, function);
  if (!model) return CXB_INVALID_HANDLE;
  const KinematicChain *found = model->chain(chain);
  if (!found)
    return fail(CXB_NOT_FOUND, "%s: the kinematic model has no chain %d (it has %zu)", function,
                chain, model->chain_count());
  *out_chain = found;
  return CXB_OK;
}

}  // namespace cxb

using cxb::fail;
using cxb::guarded;

extern "C" {

CXB_API cxb_status cxb_kinematic_create(cxb_handle urdf_model, cxb_handle *out_model) {
  return guarded("cxb_kinematic_create", [&]() -> cxb_status {
    const cxb::UrdfModel *urdf = cxb::urdf_models.find(urdf_model);
    if (!urdf)
      return fail(CXB_INVALID_HANDLE, "cxb_kinematic_create: %#llx is not a live urdf model",
                  static_cast<unsigned long long>(urdf_model));
    if (!out_model) return fail(CXB_INVALID_ARGUMENT, "cxb_kinematic_create: out_model is null");
    auto model = std::make_unique<cxb::KinematicModel>();
    cxb_status status = cxb::build(*urdf, *model);
    if (status != CXB_OK) return status;
    *out_model = cxb::kinematic_models.insert(std::move(model));
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_kinematic_destroy(cxb_handle model) {
  return guarded("cxb_kinematic_destroy", [&]() -> cxb_status {
    if (!cxb::kinematic_models.take(model))
      return fail(CXB_INVALID_HANDLE, "cxb_kinematic_destroy: %#llx is not a live kinematic model",
                  static_cast<unsigned long long>(model));
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_kinematic_counts(cxb_handle handle, int32_t *out_link_count,
                                        int32_t *out_variable_count) {
  cxb::KinematicModel *model = cxb::find_model(handle, "cxb_kinematic_counts");
  if (!model) return CXB_INVALID_HANDLE;
  if (!out_link_count || !out_variable_count)
    return fail(CXB_INVALID_ARGUMENT, "cxb_kinematic_counts: null out-pointer");
  *out_link_count = model->link_count;
  *out_variable_count = static_cast<int32_t>(model->variables.size());
  return CXB_OK;
}

CXB_API cxb_status cxb_kinematic_variable(cxb_handle handle, int32_t index,
                                          cxb_kinematic_variable_info *out_variable) {
  cxb::KinematicModel *model = cxb::find_model(handle, "cxb_kinematic_variable");
  if (!model) return CXB_INVALID_HANDLE;
  if (!out_variable) return fail(CXB_INVALID_ARGUMENT, "cxb_kinematic_variable: out_variable is null");
  if (index < 0 || static_cast<size_t>(index) >= model->variables.size())
    return fail(CXB_NOT_FOUND, "cxb_kinematic_variable: the model has no variable %d (it has %zu)",
                index, model->variables.size());
  const cxb::KinematicVariable &variable = model->variables[index];
  out_variable->name = variable.name.c_str();
  out_variable->joint = variable.joint;
  out_variable->type = variable.type;
  out_variable->has_limits = variable.has_limits;
  out_variable->reserved = 0;
  out_variable->lower = variable.lower;
  out_variable->upper = variable.upper;
  out_variable->velocity = variable.velocity;
  return CXB_OK;
}

CXB_API cxb_status cxb_kinematic_joint_variable(cxb_handle handle, int32_t joint,
                                                int32_t *out_variable) {
  cxb::KinematicModel *model = cxb::find_model(handle, "cxb_kinematic_joint_variable");
  if (!model) return CXB_INVALID_HANDLE;
  if (!out_variable)
    return fail(CXB_INVALID_ARGUMENT, "cxb_kinematic_joint_variable: out_variable is null");
  if (joint < 0 || static_cast<size_t>(joint) >= model->joints.size())
    return fail(CXB_NOT_FOUND, "cxb_kinematic_joint_variable: the model has no joint %d (it has %zu)",
                joint, model->joints.size());
  const cxb::KinematicJoint &flat = model->joints[joint];
  bool own = flat.variable >= 0 && model->variables[flat.variable].joint == joint;
  *out_variable = own ? flat.variable : -1;
  return CXB_OK;
}

CXB_API cxb_status cxb_kinematic_clamp(cxb_handle handle, double *positions, int32_t count,
                                       int32_t *out_clamped) {
  cxb::KinematicModel *model = cxb::find_model(handle, "cxb_kinematic_clamp");
  if (!model) return CXB_INVALID_HANDLE;
  cxb_status status = cxb::check_positions(*model, positions, count, "cxb_kinematic_clamp");
  if (status != CXB_OK) return status;
  int32_t clamped = 0;
  for (int32_t i = 0; i < count; ++i) {
    const cxb::KinematicVariable &variable = model->variables[i];
    if (!variable.has_limits) continue;
    double value = std::min(variable.upper, std::max(variable.lower, positions[i]));
    if (value != positions[i]) {
      positions[i] = value;
      ++clamped;
    }
  }
  if (out_clamped) *out_clamped = clamped;
  return CXB_OK;
}

CXB_API cxb_status cxb_kinematic_joint_positions(cxb_handle handle, const double *positions,
                                                 int32_t count, double *out_joint_positions,
                                                 int32_t joint_count) {
  cxb::KinematicModel *model = cxb::find_model(handle, "cxb_kinematic_joint_positions");
  if (!model) return CXB_INVALID_HANDLE;
  cxb_status status = cxb::check_positions(*model, positions, count, "cxb_kinematic_joint_positions");
  if (status != CXB_OK) return status;
  if (joint_count != static_cast<int32_t>(model->joints.size()) ||
      (joint_count > 0 && !out_joint_positions))
    return fail(CXB_INVALID_ARGUMENT,
                "cxb_kinematic_joint_positions: room for %d joints given, the model has %zu",
                joint_count, model->joints.size());
  for (int32_t j = 0; j < joint_count; ++j) {
    const cxb::KinematicJoint &joint = model->joints[j];
    out_joint_positions[j] = joint.moves() ? cxb::joint_position(joint, positions) : 0.0;
  }
  return CXB_OK;
}

CXB_API cxb_status cxb_kinematic_link_poses(cxb_handle handle, const double *positions,
                                            int32_t count, double *out_poses, int32_t link_count) {
  return cxb_kinematic_link_poses_batch(handle, 1, positions, count, out_poses, link_count);
}

CXB_API cxb_status cxb_kinematic_link_poses_batch(cxb_handle handle, int32_t batch,
                                                  const double *positions, int32_t count,
                                                  double *out_poses, int32_t link_count) {
  return guarded("cxb_kinematic_link_poses", [&]() -> cxb_status {
    cxb::KinematicModel *model = cxb::find_model(handle, "cxb_kinematic_link_poses");
    if (!model) return CXB_INVALID_HANDLE;
    if (batch < 0) return fail(CXB_INVALID_ARGUMENT, "cxb_kinematic_link_poses: batch %d < 0", batch);
    if (link_count != model->link_count || !out_poses)
      return fail(CXB_INVALID_ARGUMENT,
                  "cxb_kinematic_link_poses: room for %d links given, the model has %d",
                  link_count, model->link_count);
    for (int32_t b = 0; b < batch; ++b) {
      const double *vector = positions ? positions + static_cast<size_t>(b) * count : nullptr;
      cxb_status status = cxb::check_positions(*model, vector, count, "cxb_kinematic_link_poses");
      if (status != CXB_OK) return status;
    }
    for (int32_t b = 0; b < batch; ++b)
      cxb::link_poses(*model, positions + static_cast<size_t>(b) * count,
                      out_poses + static_cast<size_t>(b) * 7 * link_count);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_kinematic_chain(cxb_handle handle, const char *base, const char *tip,
                                       int32_t *out_chain) {
  return guarded("cxb_kinematic_chain", [&]() -> cxb_status {
    cxb::KinematicModel *model = cxb::find_model(handle, "cxb_kinematic_chain");
    if (!model) return CXB_INVALID_HANDLE;
    if (!base || !tip || !out_chain) return fail(CXB_INVALID_ARGUMENT, "cxb_kinematic_chain: null argument");
    int32_t base_link = -1, tip_link = -1;
    for (int32_t i = 0; i < model->link_count; ++i) {
      if (model->link_names[i] == base) base_link = i;
      if (model->link_names[i] == tip) tip_link = i;
    }
    if (base_link < 0) return fail(CXB_NOT_FOUND, "kinematic chain: no link named %s", base);
    if (tip_link < 0) return fail(CXB_NOT_FOUND, "kinematic chain: no link named %s", tip);
    std::lock_guard<std::mutex> lock(model->chains_mutex);
    for (size_t c = 0; c < model->chains.size(); ++c)
      if (model->chains[c]->base_link == base_link && model->chains[c]->tip_link == tip_link) {
        *out_chain = static_cast<int32_t>(c);
        return CXB_OK;
      }
    auto chain = std::make_unique<cxb::KinematicChain>();
    cxb_status status = cxb::make_chain(*model, base_link, tip_link, *chain, base, tip);
    if (status != CXB_OK) return status;
    model->chains.push_back(std::move(chain));
    *out_chain = static_cast<int32_t>(model->chains.size() - 1);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_kinematic_chain_variables(cxb_handle handle, int32_t chain,
                                                 int32_t *out_count, int32_t *out_variables,
                                                 int32_t capacity) {
  const cxb::KinematicChain *flat = nullptr;
  cxb_status status = cxb::find_chain(handle, chain, "cxb_kinematic_chain_variables", &flat);
  if (status != CXB_OK) return status;
  const std::vector<int32_t> &variables = flat->variables;
  if (!out_count) return fail(CXB_INVALID_ARGUMENT, "cxb_kinematic_chain_variables: out_count is null");
  if (capacity > 0 && !out_variables)
    return fail(CXB_INVALID_ARGUMENT, "cxb_kinematic_chain_variables: out_variables is null");
  *out_count = static_cast<int32_t>(variables.size());
  for (int32_t i = 0; i < capacity && static_cast<size_t>(i) < variables.size(); ++i)
    out_variables[i] = variables[i];
  return CXB_OK;
}

CXB_API cxb_status cxb_kinematic_chain_pose(cxb_handle handle, int32_t chain,
                                            const double *positions, int32_t count,
                                            double *out_pose) {
  return guarded("cxb_kinematic_chain_pose", [&]() -> cxb_status {
    const cxb::KinematicChain *found = nullptr;
    cxb_status status = cxb::find_chain(handle, chain, "cxb_kinematic_chain_pose", &found);
    if (status != CXB_OK) return status;
    const cxb::KinematicChain &flat = *found;
    status = cxb::check_chain_positions(flat, positions, count, "cxb_kinematic_chain_pose");
    if (status != CXB_OK) return status;
    if (!out_pose) return fail(CXB_INVALID_ARGUMENT, "cxb_kinematic_chain_pose: out_pose is null");
    cxb::ChainState state;
    cxb::chain_forward(flat, positions, state);
    cxb::write_pose(state.rotation, state.position, out_pose);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_kinematic_chain_jacobian(cxb_handle handle, int32_t chain,
                                                const double *positions, int32_t count,
                                                double *out_jacobian) {
  return guarded("cxb_kinematic_chain_jacobian", [&]() -> cxb_status {
    const cxb::KinematicChain *found = nullptr;
    cxb_status status = cxb::find_chain(handle, chain, "cxb_kinematic_chain_jacobian", &found);
    if (status != CXB_OK) return status;
    const cxb::KinematicChain &flat = *found;
    status = cxb::check_chain_positions(flat, positions, count, "cxb_kinematic_chain_jacobian");
    if (status != CXB_OK) return status;
    if (count > 0 && !out_jacobian)
      return fail(CXB_INVALID_ARGUMENT, "cxb_kinematic_chain_jacobian: out_jacobian is null");
    cxb::ChainState state;
    cxb::chain_forward(flat, positions, state);
    Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian;
    cxb::chain_jacobian(flat, state, jacobian);
    for (int row = 0; row < 6; ++row)
      for (int32_t column = 0; column < count; ++column)
        out_jacobian[row * count + column] = jacobian(row, column);
    return CXB_OK;
  });
}

}  // extern "C"
