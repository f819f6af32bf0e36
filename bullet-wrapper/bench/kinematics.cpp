// kinematics.cpp -- the C++ peer of bench/robot.lisp: PR2 arm IK and whole-robot FK through the C API.
//
// Usage: kinematics [pr2.urdf] [solves]
// Goals are the tool frame poses of random arm configurations within the limits;
// every solve starts from the middle of the joint ranges.  Rates are per second
// of this thread's processor time.
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

#include "cram_xform_bullet.h"

namespace {

void check(cxb_status status, const char *what) {
  if (status != CXB_OK) {
    std::fprintf(stderr, "%s failed: %s\n", what, cxb_last_error_message());
    std::exit(1);
  }
}

// The processor time this thread has used: the machine is shared, so wall time
// would count other programs' work too.
double thread_seconds() {
  timespec now;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec + 1e-9 * now.tv_nsec;
}

}  // namespace

int main(int argc, char **argv) {
  const char *path = argc > 1 ? argv[1] : "urdf/pr2.urdf";
  int solves = argc > 2 ? std::atoi(argv[2]) : 20000;
  cxb_handle urdf = 0, model = 0;
  check(cxb_urdf_load_file(path, "", CXB_MESHES_REQUIRED, &urdf), "loading the URDF");
  check(cxb_kinematic_create(urdf, &model), "making the kinematic model");
  int32_t chain = 0, count = 0, link_count = 0, variable_count = 0;
  check(cxb_kinematic_chain(model, "torso_lift_link", "r_gripper_tool_frame", &chain), "chain");
  check(cxb_kinematic_chain_variables(model, chain, &count, nullptr, 0), "chain variables");
  check(cxb_kinematic_counts(model, &link_count, &variable_count), "counts");
  std::vector<int32_t> variables(count);
  check(cxb_kinematic_chain_variables(model, chain, &count, variables.data(), count), "chain variables");
  std::vector<double> lower(count), upper(count), middle(count);
  for (int i = 0; i < count; ++i) {
    cxb_kinematic_variable_info info;
    check(cxb_kinematic_variable(model, variables[i], &info), "variable");
    lower[i] = info.has_limits ? info.lower : -3.14159;
    upper[i] = info.has_limits ? info.upper : 3.14159;
    middle[i] = info.has_limits ? 0.5 * (info.lower + info.upper) : 0.0;
  }
  std::mt19937_64 random(42);
  std::vector<double> goals(7 * solves), seeds(count * solves), answers(count * solves);
  std::vector<double> q(count);
  for (int s = 0; s < solves; ++s) {
    for (int i = 0; i < count; ++i)
      q[i] = std::uniform_real_distribution<double>(lower[i], upper[i])(random);
    check(cxb_kinematic_chain_pose(model, chain, q.data(), count, &goals[7 * s]), "chain pose");
    for (int i = 0; i < count; ++i) seeds[count * s + i] = middle[i];
  }
  std::vector<cxb_ik_result> results(solves);
  cxb_ik_options options = {7, 20, 100, 1e-5, 1e-5};
  double start = thread_seconds();
  check(cxb_kinematic_chain_ik_batch(model, chain, solves, goals.data(), seeds.data(), count,
                                     &options, answers.data(), results.data()),
        "ik");
  double elapsed = thread_seconds() - start;
  int solved = 0;
  long iterations = 0, attempts = 0;
  int outcomes[4] = {0, 0, 0, 0};
  for (const cxb_ik_result &result : results) {
    solved += result.outcome == CXB_IK_SOLVED;
    iterations += result.iterations;
    attempts += result.attempts;
    ++outcomes[result.outcome];
  }
  std::printf("ik solves per second          %12.0f\n", solves / elapsed);
  std::printf("ik success rate               %12.4f %%\n", 100.0 * solved / solves);
  std::printf("ik mean iterations            %12.2f\n", double(iterations) / solves);
  std::printf("ik mean attempts              %12.3f\n", double(attempts) / solves);
  std::printf("outcomes solved/reach/limits/not-converged: %d %d %d %d\n", outcomes[0], outcomes[1],
              outcomes[2], outcomes[3]);
  std::vector<double> positions(variable_count, 0.1), poses(7 * link_count);
  int fk_calls = 20000;
  start = thread_seconds();
  for (int i = 0; i < fk_calls; ++i)
    check(cxb_kinematic_link_poses(model, positions.data(), variable_count, poses.data(), link_count),
          "fk");
  std::printf("whole-robot fk per second     %12.0f  (%d links)\n", fk_calls / (thread_seconds() - start),
              link_count);
  check(cxb_kinematic_destroy(model), "destroy");
  check(cxb_urdf_destroy(urdf), "destroy");
  return 0;
}
