// inverse_kinematics.cpp -- Levenberg-Marquardt IK of a kinematic chain within its joint limits.
#include <cmath>
#include <cstring>
#include <limits>

#include "error.hpp"
#include "kinematic_model.hpp"

namespace cxb {

namespace {

typedef Eigen::Matrix<double, 6, 1> Vector6d;
typedef Eigen::Matrix<double, 6, 6> Matrix6d;

const int default_max_iterations = 100;
const double default_tolerance = 1e-5;
const double initial_damping = 1e-3;
const double damping_down = 0.25;
const double damping_up = 8.0;
const double smallest_damping = 1e-9;
const double largest_damping = 1e4;
// An attempt that does not halve its cost within this many iterations is
// stuck (nearly always against a joint limit): a restart from elsewhere is
// cheaper than crawling on.
const int progress_window = 3;
const double progress_factor = 0.5;

// Deterministic random numbers for the restarts (splitmix64).
struct Random {
  uint64_t state;
  explicit Random(uint64_t seed) : state(seed) {}
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double low, double high) {
    return low + (high - low) * (static_cast<double>(next() >> 11) * 0x1.0p-53);
  }
};

// The rotation vector of R (axis times angle), in the frame R is expressed in.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d &r) {
  Eigen::Vector3d v(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  double sine = 0.5 * v.norm();
  double cosine = 0.5 * (r.trace() - 1.0);
  if (sine > 1e-7) return (std::atan2(sine, cosine) / (2.0 * sine)) * v;
  if (cosine > 0) return 0.5 * v;
  Eigen::AngleAxisd angle_axis(r);
  return angle_axis.angle() * angle_axis.axis();
}

struct Goal {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d position;
};

struct AttemptResult {
  bool solved = false;
  bool held_at_limits = false;
  int iterations = 0;
  double position_error = 0, orientation_error = 0;
};

class Solver {
 public:
  Solver(const KinematicChain &chain, double position_tolerance, double orientation_tolerance,
         int max_iterations)
      : chain_(chain),
        count_(static_cast<int>(chain.variables.size())),
        position_tolerance_(position_tolerance),
        orientation_tolerance_(orientation_tolerance),
        max_iterations_(max_iterations),
        trial_(count_),
        step_(count_),
        held_(Eigen::Matrix<int, Eigen::Dynamic, 1>::Zero(count_)) {}

  // One Levenberg-Marquardt descent from Q (within the limits), leaving the
  // best configuration it reached in Q.
  AttemptResult attempt(const Goal &goal, Eigen::VectorXd &q) {
    AttemptResult result;
    chain_forward(chain_, q.data(), state_);
    Vector6d error = error_of(goal, state_);
    double cost = error.squaredNorm();
    double damping = initial_damping;
    double window_start_cost = cost;
    int window_start = 0;
    for (int iteration = 0;; ++iteration) {
      result.iterations = iteration;
      result.position_error = error.head<3>().norm();
      result.orientation_error = error.tail<3>().norm();
      if (result.position_error < position_tolerance_ &&
          result.orientation_error < orientation_tolerance_) {
        result.solved = true;
        return result;
      }
      if (iteration >= max_iterations_) return result;
      if (iteration - window_start >= progress_window) {
        if (cost > progress_factor * window_start_cost) {
          result.held_at_limits = held_.any();
          return result;
        }
        window_start = iteration;
        window_start_cost = cost;
      }
      chain_jacobian(chain_, state_, jacobian_);
      begin_iteration();
      bool improved = false;
      while (!improved) {
        solve_step(q, error, damping);
        trial_ = q + step_;
        clamp(trial_);
        chain_forward(chain_, trial_.data(), trial_state_);
        Vector6d trial_error = error_of(goal, trial_state_);
        double trial_cost = trial_error.squaredNorm();
        if (trial_cost < cost) {
          improved = true;
          q = trial_;
          std::swap(state_, trial_state_);
          error = trial_error;
          cost = trial_cost;
          damping = std::max(smallest_damping, damping * damping_down);
        } else {
          damping *= damping_up;
          if (damping > largest_damping) {
            result.held_at_limits = held_.any();
            return result;
          }
        }
      }
      result.held_at_limits = held_.any();
    }
  }

 private:
  Vector6d error_of(const Goal &goal, const ChainState &state) const {
    Vector6d error;
    error.head<3>() = goal.position - state.position;
    error.tail<3>() = rotation_vector(goal.rotation * state.rotation.transpose());
    return error;
  }

  void clamp(Eigen::VectorXd &q) const {
    for (int i = 0; i < count_; ++i) q[i] = std::min(chain_.upper[i], std::max(chain_.lower[i], q[i]));
  }

  // Starts a new iteration: the normal matrix J J^T of the new Jacobian, no
  // joint held yet.
  void begin_iteration() {
    held_.setZero();
    normal_.setZero();
    for (int i = 0; i < count_; ++i) add_column_outer_product(i, 1.0);
  }

  // The damped least-squares step for ERROR, with the joints that sit at a
  // limit and would be pushed past it held still (their columns removed).
  // Within one iteration the held joints only accumulate, so the normal
  // matrix is kept and only re-damped.
  void solve_step(const Eigen::VectorXd &q, const Vector6d &error, double damping) {
    for (int round = 0; round <= count_; ++round) {
      Matrix6d damped = normal_;
      damped.diagonal().array() += damping;
      Vector6d weights = solve_positive_definite(damped, error);
      step_.noalias() = jacobian_.transpose() * weights;
      bool newly_held = false;
      for (int i = 0; i < count_; ++i) {
        if (held_[i]) {
          step_[i] = 0;
          continue;
        }
        if ((q[i] <= chain_.lower[i] && step_[i] < 0) || (q[i] >= chain_.upper[i] && step_[i] > 0)) {
          held_[i] = 1;
          add_column_outer_product(i, -1.0);
          newly_held = true;
        }
      }
      if (!newly_held) break;
    }
  }

  // NORMAL += SIGN * J_i J_i^T, lower triangle only.
  void add_column_outer_product(int i, double sign) {
    for (int column = 0; column < 6; ++column) {
      double scaled = sign * jacobian_(column, i);
      for (int row = column; row < 6; ++row) normal_(row, column) += scaled * jacobian_(row, i);
    }
  }

  // The solution x of A x = B for the symmetric positive definite A, of which
  // only the lower triangle is read (Cholesky, unrolled for 6 x 6).
  static Vector6d solve_positive_definite(Matrix6d &a, const Vector6d &b) {
    for (int j = 0; j < 6; ++j) {
      double diagonal = a(j, j);
      for (int k = 0; k < j; ++k) diagonal -= a(j, k) * a(j, k);
      diagonal = std::sqrt(std::max(diagonal, 1e-300));
      a(j, j) = diagonal;
      double inverse = 1.0 / diagonal;
      for (int i = j + 1; i < 6; ++i) {
        double value = a(i, j);
        for (int k = 0; k < j; ++k) value -= a(i, k) * a(j, k);
        a(i, j) = value * inverse;
      }
    }
    Vector6d y;
    for (int i = 0; i < 6; ++i) {
      double value = b[i];
      for (int k = 0; k < i; ++k) value -= a(i, k) * y[k];
      y[i] = value / a(i, i);
    }
    Vector6d x;
    for (int i = 5; i >= 0; --i) {
      double value = y[i];
      for (int k = i + 1; k < 6; ++k) value -= a(k, i) * x[k];
      x[i] = value / a(i, i);
    }
    return x;
  }

  const KinematicChain &chain_;
  int count_;
  double position_tolerance_, orientation_tolerance_;
  int max_iterations_;
  ChainState state_, trial_state_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian_;
  Matrix6d normal_;
  Eigen::VectorXd trial_, step_;
  Eigen::Matrix<int, Eigen::Dynamic, 1> held_;
};

struct Options {
  uint64_t random_seed = 0;
  int max_attempts = 1;
  int max_iterations = default_max_iterations;
  double position_tolerance = default_tolerance;
  double orientation_tolerance = default_tolerance;
};

Options read_options(const cxb_ik_options *options) {
  Options result;
  if (!options) return result;
  result.random_seed = options->random_seed;
  if (options->max_attempts > 0) result.max_attempts = options->max_attempts;
  if (options->max_iterations > 0) result.max_iterations = options->max_iterations;
  if (options->position_tolerance > 0) result.position_tolerance = options->position_tolerance;
  if (options->orientation_tolerance > 0) result.orientation_tolerance = options->orientation_tolerance;
  return result;
}

// One IK solve: writes the best positions and the result.
void solve(const KinematicChain &chain, Solver &solver, const Options &options, uint64_t random_seed,
           const double *goal_pose, const double *seed, double *out_positions,
           cxb_ik_result *out_result) {
  int count = static_cast<int>(chain.variables.size());
  Goal goal;
  goal.position = Eigen::Vector3d(goal_pose[0], goal_pose[1], goal_pose[2]);
  goal.rotation = Eigen::Quaterniond(goal_pose[6], goal_pose[3], goal_pose[4], goal_pose[5])
                      .normalized()
                      .toRotationMatrix();
  Eigen::VectorXd start(count);
  for (int i = 0; i < count; ++i) start[i] = std::min(chain.upper[i], std::max(chain.lower[i], seed[i]));
  std::memset(out_result, 0, sizeof *out_result);
  std::memcpy(out_positions, start.data(), sizeof(double) * count);
  if ((goal.position - chain.first_joint_position).norm() >
      chain.reach + options.position_tolerance) {
    ChainState state;
    chain_forward(chain, start.data(), state);
    out_result->outcome = CXB_IK_OUT_OF_REACH;
    out_result->position_error = (goal.position - state.position).norm();
    out_result->orientation_error =
        rotation_vector(goal.rotation * state.rotation.transpose()).norm();
    return;
  }
  Random random(random_seed);
  Eigen::VectorXd q = start;
  double best_cost = std::numeric_limits<double>::infinity();
  bool best_held = false;
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    if (attempt > 0) {
      for (int i = 0; i < count; ++i)
        q[i] = chain.continuous[i] ? random.uniform(-M_PI, M_PI)
                                   : random.uniform(chain.lower[i], chain.upper[i]);
    }
    AttemptResult result = solver.attempt(goal, q);
    out_result->attempts = attempt + 1;
    out_result->iterations += result.iterations;
    double cost = result.position_error + result.orientation_error;
    if (result.solved || cost < best_cost) {
      best_cost = cost;
      best_held = result.held_at_limits;
      out_result->position_error = result.position_error;
      out_result->orientation_error = result.orientation_error;
      for (int i = 0; i < count; ++i)
        out_positions[i] = chain.continuous[i]
                               ? start[i] + std::remainder(q[i] - start[i], 2.0 * M_PI)
                               : q[i];
    }
    if (result.solved) {
      out_result->outcome = CXB_IK_SOLVED;
      return;
    }
  }
  out_result->outcome = best_held ? CXB_IK_JOINT_LIMITS : CXB_IK_NOT_CONVERGED;
}

cxb_status check_vector(const double *values, size_t count, const char *what, const char *function) {
  if (count > 0 && !values) return fail(CXB_INVALID_ARGUMENT, "%s: %s is null", function, what);
  for (size_t i = 0; i < count; ++i)
    if (!std::isfinite(values[i]))
      return fail(CXB_INVALID_ARGUMENT, "%s: %s value %zu is not a finite number", function, what, i);
  return CXB_OK;
}

}  // namespace
}  // namespace cxb

using cxb::fail;
using cxb::guarded;

extern "C" {

CXB_API cxb_status cxb_kinematic_chain_ik(cxb_handle model, int32_t chain, const double *goal,
                                          const double *seed, int32_t count,
                                          const cxb_ik_options *options,
                                          double *out_positions, cxb_ik_result *out_result) {
  return cxb_kinematic_chain_ik_batch(model, chain, 1, goal, seed, count, options, out_positions,
                                      out_result);
}

CXB_API cxb_status cxb_kinematic_chain_ik_batch(cxb_handle handle, int32_t chain, int32_t batch,
                                                const double *goals, const double *seeds,
                                                int32_t count, const cxb_ik_options *options,
                                                double *out_positions, cxb_ik_result *out_results) {
  return guarded("cxb_kinematic_chain_ik", [&]() -> cxb_status {
    const char *function = "cxb_kinematic_chain_ik";
    const cxb::KinematicChain *found = nullptr;
    cxb_status status = cxb::find_chain(handle, chain, function, &found);
    if (status != CXB_OK) return status;
    const cxb::KinematicChain &flat = *found;
    if (count != static_cast<int32_t>(flat.variables.size()))
      return fail(CXB_INVALID_ARGUMENT, "%s: %d positions given, the chain has %zu variables",
                  function, count, flat.variables.size());
    if (batch < 0) return fail(CXB_INVALID_ARGUMENT, "%s: batch %d < 0", function, batch);
    size_t solves = static_cast<size_t>(batch);
    if ((status = cxb::check_vector(goals, 7 * solves, "goal", function)) != CXB_OK) return status;
    if ((status = cxb::check_vector(seeds, count * solves, "seed", function)) != CXB_OK) return status;
    if (solves > 0 && (!out_positions || !out_results))
      return fail(CXB_INVALID_ARGUMENT, "%s: null out-pointer", function);
    cxb::Options settings = cxb::read_options(options);
    cxb::Solver solver(flat, settings.position_tolerance, settings.orientation_tolerance,
                       settings.max_iterations);
    for (size_t i = 0; i < solves; ++i)
      cxb::solve(flat, solver, settings, settings.random_seed + i, goals + 7 * i, seeds + count * i,
                 out_positions + count * i, out_results + i);
    return CXB_OK;
  });
}

}  // extern "C"
