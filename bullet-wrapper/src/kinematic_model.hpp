// kinematic_model.hpp -- a URDF's kinematic tree: joint variables, mimic joints, chains, FK, Jacobians.
#ifndef CXB_KINEMATIC_MODEL_HPP
#define CXB_KINEMATIC_MODEL_HPP

#include <Eigen/Dense>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "cram_xform_bullet.h"
#include "handles.hpp"

namespace cxb {

struct KinematicJoint {
  std::string name;
  int32_t type = CXB_JOINT_FIXED;
  int32_t parent_link = -1, child_link = -1;
  Eigen::Matrix3d origin_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin_translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  bool rotated = false;     // ORIGIN_ROTATION is not the identity
  int principal_axis = -1;  // 0, 1, 2 when AXIS is +x, +y, +z; -1 otherwise
  // The joint's position is multiplier * positions[variable] + offset; a
  // variable of its own has multiplier 1 and offset 0; variable -1 means the
  // joint does not move (fixed, floating, planar, or a mimic of such a joint).
  int32_t variable = -1;
  double multiplier = 1, offset = 0;
  bool moves() const {
    return type == CXB_JOINT_REVOLUTE || type == CXB_JOINT_CONTINUOUS ||
           type == CXB_JOINT_PRISMATIC;
  }
};

struct KinematicVariable {
  std::string name;
  int32_t joint = -1;
  int32_t type = CXB_JOINT_REVOLUTE;
  bool has_limits = false;
  double lower = 0, upper = 0, velocity = 0;
};

// One moving joint of a chain, with the fixed transform leading up to it from
// the previous moving joint (or the base) folded in.
struct ChainSegment {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  bool rotated = false;     // ROTATION is not the identity
  int principal_axis = -1;  // 0, 1, 2 when AXIS is +x, +y, +z; -1 otherwise
  bool prismatic = false;
  int32_t variable = -1;  // chain variable index, -1: a constant position (offset)
  double multiplier = 1, offset = 0;
};

struct KinematicChain {
  int32_t base_link = -1, tip_link = -1;
  std::vector<int32_t> variables;   // model variable index of each chain variable
  std::vector<ChainSegment> segments;
  Eigen::Matrix3d tip_rotation = Eigen::Matrix3d::Identity();  // last moving joint -> tip
  Eigen::Vector3d tip_translation = Eigen::Vector3d::Zero();
  std::vector<double> lower, upper;  // per chain variable; -inf/inf for continuous
  std::vector<bool> continuous;
  Eigen::Vector3d first_joint_position = Eigen::Vector3d::Zero();  // in the base frame
  double reach = 0;  // an upper bound of |tip - first joint position|
};

// Where a chain's frames are for one configuration: the tip, and each
// segment's joint axis and origin, all in the base frame.
struct ChainState {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d position;
  std::vector<Eigen::Vector3d> axes, origins;
};

struct KinematicModel {
  int32_t link_count = 0;
  std::vector<std::string> link_names;
  std::vector<KinematicJoint> joints;  // joint j's child is link j+1
  std::vector<KinematicVariable> variables;
  // Chains are made on demand while other threads may be solving on others:
  // they never move once made, and the list is guarded.
  std::vector<std::unique_ptr<KinematicChain>> chains;
  mutable std::mutex chains_mutex;

  // Chain INDEX, or nullptr.
  const KinematicChain *chain(int32_t index) const {
    std::lock_guard<std::mutex> lock(chains_mutex);
    if (index < 0 || static_cast<size_t>(index) >= chains.size()) return nullptr;
    return chains[index].get();
  }
  size_t chain_count() const {
    std::lock_guard<std::mutex> lock(chains_mutex);
    return chains.size();
  }
};

// The kinematic model HANDLE names and its chain CHAIN, or a failure status
// (CXB_INVALID_HANDLE, CXB_NOT_FOUND) naming FUNCTION.
cxb_status find_chain(cxb_handle handle, int32_t chain, const char *function,
                      const KinematicChain **out_chain);

extern HandleTable<KinematicModel> kinematic_models;

// The rotation about the unit vector AXIS by ANGLE.
Eigen::Matrix3d axis_rotation(const Eigen::Vector3d &axis, double angle);

// ROTATION times the rotation about the unit vector AXIS by ANGLE, in place;
// PRINCIPAL_AXIS (0, 1, 2 for +x, +y, +z, else -1) takes a shortcut.
void rotate_about(Eigen::Matrix3d &rotation, const Eigen::Vector3d &axis, int principal_axis,
                  double angle);

// Which of +x, +y, +z AXIS is (0, 1, 2), or -1.
int principal_axis_of(const Eigen::Vector3d &axis);

// Fills STATE (sized by the caller or here) for chain positions Q.
void chain_forward(const KinematicChain &chain, const double *q, ChainState &state);

// The 6 x n geometric Jacobian of STATE (as left by chain_forward) into JACOBIAN.
void chain_jacobian(const KinematicChain &chain, const ChainState &state,
                    Eigen::Matrix<double, 6, Eigen::Dynamic> &jacobian);

// Writes rotation and position as a 7-double pose.
void write_pose(const Eigen::Matrix3d &rotation, const Eigen::Vector3d &position, double *out);

}  // namespace cxb

#endif  // CXB_KINEMATIC_MODEL_HPP
