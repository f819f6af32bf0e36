// physics_peer.cpp -- the C++ peer of bench/world.lisp: the same physics loops written directly against Bullet.
//
// Usage: physics_peer [seconds per figure, default 1]
// The scene: a ground plane and 100 boxes of 0.2 m resting on it in a 10 x 10
// grid, kept awake.  It measures simulation steps of 0.01 s, contact tests of
// one box against the world (does it touch anything?) and ray tests straight
// down onto each box.  The world is set up as bullet-wrapper sets up its
// worlds (small pools, bounding boxes updated for moving bodies only, a
// dispatcher that answers queries about resting pairs), so that the figures
// differ only by the cost of the wrapper and its Lisp binding.  Rates are per
// second of this thread's processor time: the machine is shared.
#include <btBulletDynamicsCommon.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <vector>

namespace {

double thread_seconds() {
  timespec now;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec + 1e-9 * now.tv_nsec;
}

struct QueryDispatcher : btCollisionDispatcher {
  bool answer_queries = false;
  explicit QueryDispatcher(btCollisionConfiguration *configuration)
      : btCollisionDispatcher(configuration) {}
  bool needsCollision(const btCollisionObject *body0, const btCollisionObject *body1) override {
    if (answer_queries) return body0->checkCollideWith(body1) && body1->checkCollideWith(body0);
    return btCollisionDispatcher::needsCollision(body0, body1);
  }
};

struct ContactFlag : btCollisionWorld::ContactResultCallback {
  bool found = false;
  ContactFlag() {
    m_collisionFilterGroup = -1;
    m_collisionFilterMask = -1;
  }
  bool needsCollision(btBroadphaseProxy *proxy) const override {
    return !found && btCollisionWorld::ContactResultCallback::needsCollision(proxy);
  }
  btScalar addSingleResult(btManifoldPoint &point, const btCollisionObjectWrapper *, int, int,
                           const btCollisionObjectWrapper *, int, int) override {
    if (point.getDistance() <= 0) found = true;
    return 0;
  }
};

btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 256;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 256;
  return info;
}

double seconds_per_figure = 1.0;

// Calls OPERATION (doing COUNT operations) until SECONDS_PER_FIGURE of
// processor time have passed; the operations per second.
template <typename Operation>
double rate(int count, Operation operation) {
  operation();
  double start = thread_seconds(), elapsed = 0;
  long done = 0;
  while (elapsed < seconds_per_figure) {
    operation();
    done += count;
    elapsed = thread_seconds() - start;
  }
  return done / elapsed;
}

}  // namespace

int main(int argc, char **argv) {
  if (argc > 1) seconds_per_figure = std::atof(argv[1]);
  btDefaultCollisionConfiguration configuration(small_pools());
  QueryDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
  world.setGravity(btVector3(0, 0, -9.81));
  world.setForceUpdateAllAabbs(false);

  btStaticPlaneShape plane(btVector3(0, 0, 1), 0);
  btRigidBody ground(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &plane));
  world.addRigidBody(&ground);
  btBoxShape box(btVector3(0.1, 0.1, 0.1));
  btVector3 inertia;
  box.calculateLocalInertia(1, inertia);
  std::vector<std::unique_ptr<btRigidBody>> boxes;
  for (int i = 0; i < 100; ++i) {
    btRigidBody::btRigidBodyConstructionInfo info(1, nullptr, &box, inertia);
    info.m_startWorldTransform.setOrigin(btVector3(0.3 * (i % 10), 0.3 * (i / 10), 0.1));
    boxes.push_back(std::make_unique<btRigidBody>(info));
    boxes.back()->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(boxes.back().get());
  }
  for (int step = 0; step < 100; ++step) world.stepSimulation(0.01, 0, 0.01);

  int touching = 0;
  std::printf("contact tests per second: %.1f\n", rate(100, [&]() {
                for (auto &body : boxes) {
                  ContactFlag flag;
                  dispatcher.answer_queries = true;
                  world.contactTest(body.get(), flag);
                  dispatcher.answer_queries = false;
                  touching += flag.found;
                }
              }));

  int hits = 0;
  std::printf("ray tests per second: %.1f\n", rate(100, [&]() {
                for (auto &body : boxes) {
                  btVector3 centre = body->getWorldTransform().getOrigin();
                  btVector3 from(centre.x(), centre.y(), 1), to(centre.x(), centre.y(), -1);
                  btCollisionWorld::ClosestRayResultCallback callback(from, to);
                  callback.m_collisionFilterGroup = -1;
                  callback.m_collisionFilterMask = -1;
                  world.rayTest(from, to, callback);
                  hits += callback.hasHit();
                }
              }));
  // Steps last: how many a second takes depends on the machine, and the
  // queries must see the same resting boxes in every run.
  std::printf("steps per second: %.1f\n",
              rate(1, [&]() { world.stepSimulation(0.01, 0, 0.01); }));
  std::printf("boxes touching, rays hitting (checks): %d %d\n", touching > 0, hits > 0);

  for (auto &body : boxes) world.removeRigidBody(body.get());
  world.removeRigidBody(&ground);
  return 0;
}
