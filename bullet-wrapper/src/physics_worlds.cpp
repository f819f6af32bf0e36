// physics_worlds.cpp -- worlds (create, destroy, gravity, step, reset), the physics handle tables and pose helpers.
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>

#include "float_traps.hpp"
#include "physics_objects.hpp"

namespace cxb {

HandleTable<World> world_table(HandleKind::world);
HandleTable<ShapeEntry> shape_table(HandleKind::shape);
HandleTable<MeshEntry> mesh_table(HandleKind::mesh);
HandleTable<Body> body_table(HandleKind::body);

cxb_status invalid_handle(const char *where, const char *kind, cxb_handle handle) {
  return fail(CXB_INVALID_HANDLE, "%s: %#llx is not a live %s handle (null, freed or of another kind)",
              where, static_cast<unsigned long long>(handle), kind);
}

World *find_world(const char *where, cxb_handle handle) {
  World *world = world_table.find(handle);
  if (!world) invalid_handle(where, "world", handle);
  return world;
}

std::shared_ptr<Shape> find_shape(const char *where, cxb_handle handle) {
  ShapeEntry *entry = shape_table.find(handle);
  if (!entry) {
    invalid_handle(where, "shape", handle);
    return nullptr;
  }
  return entry->shape;
}

std::shared_ptr<Mesh> find_mesh(const char *where, cxb_handle handle) {
  MeshEntry *entry = mesh_table.find(handle);
  if (!entry) {
    invalid_handle(where, "mesh", handle);
    return nullptr;
  }
  return entry->mesh;
}

Body *find_body(const char *where, cxb_handle handle) {
  Body *body = body_table.find(handle);
  if (!body) invalid_handle(where, "body", handle);
  return body;
}

bool finite_values(const double *values, int count) {
  for (int i = 0; i < count; ++i)
    if (!std::isfinite(values[i])) return false;
  return true;
}

bool read_pose(const char *where, const double *pose, btTransform *out) {
  if (!pose) {
    fail(CXB_INVALID_ARGUMENT, "%s: the pose is a null pointer", where);
    return false;
  }
  if (!finite_values(pose, 7)) {
    fail(CXB_INVALID_ARGUMENT, "%s: the pose (%g %g %g %g %g %g %g) is not finite", where,
         pose[0], pose[1], pose[2], pose[3], pose[4], pose[5], pose[6]);
    return false;
  }
  btQuaternion rotation(pose[3], pose[4], pose[5], pose[6]);
  if (rotation.length2() < 1e-24) {
    fail(CXB_INVALID_ARGUMENT, "%s: the pose's quaternion is zero", where);
    return false;
  }
  out->setOrigin(btVector3(pose[0], pose[1], pose[2]));
  out->setRotation(rotation.normalized());
  return true;
}

void write_pose(const btTransform &transform, double *out) {
  write_vector(transform.getOrigin(), out);
  btQuaternion rotation = transform.getRotation();
  out[3] = rotation.x();
  out[4] = rotation.y();
  out[5] = rotation.z();
  out[6] = rotation.w();
}

World::World() {
  broadphase = std::make_unique<btDbvtBroadphase>();
  dynamics = std::make_unique<btDiscreteDynamicsWorld>(&dispatcher, broadphase.get(), &solver,
                                                       &configuration);
  dynamics->setGravity(btVector3(0, 0, -9.81));
  // Bodies whose pose is set update their bounding boxes at once; the
  // simulation only needs to update the moving ones.
  dynamics->setForceUpdateAllAabbs(false);
}

World::~World() {
  for (Body *body : bodies) body->remove_from_world();
}

}  // namespace cxb

using namespace cxb;

extern "C" {

CXB_API cxb_status cxb_world_create(cxb_handle *out_world) {
  return guarded("cxb_world_create", [&]() -> cxb_status {
    if (!out_world) return fail(CXB_INVALID_ARGUMENT, "cxb_world_create: out_world is null");
    auto world = std::make_unique<World>();
    World *raw = world.get();
    raw->handle = world_table.insert(std::move(world));
    *out_world = raw->handle;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_world_destroy(cxb_handle world_handle) {
  return guarded("cxb_world_destroy", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    std::unique_ptr<World> world = world_table.take(world_handle);
    if (!world) return invalid_handle("cxb_world_destroy", "world", world_handle);
    std::vector<Body *> bodies;
    bodies.swap(world->bodies);
    for (Body *body : bodies) body_table.take(body->handle);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_world_set_gravity(cxb_handle world_handle, const double *gravity) {
  return guarded("cxb_world_set_gravity", [&]() -> cxb_status {
    World *world = find_world("cxb_world_set_gravity", world_handle);
    if (!world) return CXB_INVALID_HANDLE;
    if (!gravity || !finite_values(gravity, 3))
      return fail(CXB_INVALID_ARGUMENT, "cxb_world_set_gravity: the gravity is null or not finite");
    world->dynamics->setGravity(btVector3(gravity[0], gravity[1], gravity[2]));
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_world_get_gravity(cxb_handle world_handle, double *out_gravity) {
  return guarded("cxb_world_get_gravity", [&]() -> cxb_status {
    World *world = find_world("cxb_world_get_gravity", world_handle);
    if (!world) return CXB_INVALID_HANDLE;
    if (!out_gravity) return fail(CXB_INVALID_ARGUMENT, "cxb_world_get_gravity: out_gravity is null");
    write_vector(world->dynamics->getGravity(), out_gravity);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_world_step(cxb_handle world_handle, double time_step, int32_t steps) {
  return guarded("cxb_world_step", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    World *world = find_world("cxb_world_step", world_handle);
    if (!world) return CXB_INVALID_HANDLE;
    if (!(time_step > 0) || !std::isfinite(time_step) || steps < 0)
      return fail(CXB_INVALID_ARGUMENT,
                  "cxb_world_step: the time step %g must be positive and the steps %d not negative",
                  time_step, steps);
    for (int32_t step = 0; step < steps; ++step)
      world->dynamics->stepSimulation(time_step, 0, time_step);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_world_bodies(cxb_handle world_handle, int32_t capacity,
                                    cxb_handle *out_bodies, int32_t *out_count) {
  return guarded("cxb_world_bodies", [&]() -> cxb_status {
    World *world = find_world("cxb_world_bodies", world_handle);
    if (!world) return CXB_INVALID_HANDLE;
    if (!out_count || capacity < 0 || (capacity > 0 && !out_bodies))
      return fail(CXB_INVALID_ARGUMENT, "cxb_world_bodies: a null pointer or a negative capacity");
    int32_t count = static_cast<int32_t>(world->bodies.size());
    for (int32_t i = 0; i < count && i < capacity; ++i) out_bodies[i] = world->bodies[i]->handle;
    *out_count = count;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_world_reset_simulation(cxb_handle world_handle) {
  return guarded("cxb_world_reset_simulation", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    World *world = find_world("cxb_world_reset_simulation", world_handle);
    if (!world) return CXB_INVALID_HANDLE;
    // Removing every body drops its pairs and contact manifolds; a fresh
    // broadphase forgets its tree and proxy numbering.
    for (Body *body : world->bodies) body->remove_from_world();
    std::unique_ptr<btBroadphaseInterface> fresh = std::make_unique<btDbvtBroadphase>();
    world->dynamics->setBroadphase(fresh.get());
    world->broadphase = std::move(fresh);
    world->solver.reset();
    for (Body *body : world->bodies) {
      btRigidBody *rigid_body = body->rigid_body.get();
      rigid_body->clearForces();
      rigid_body->setInterpolationWorldTransform(rigid_body->getWorldTransform());
      rigid_body->setInterpolationLinearVelocity(rigid_body->getLinearVelocity());
      rigid_body->setInterpolationAngularVelocity(rigid_body->getAngularVelocity());
      body->add_to_world();
    }
    return CXB_OK;
  });
}

}  // extern "C"
