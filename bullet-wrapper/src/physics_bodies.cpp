// physics_bodies.cpp -- rigid bodies: kinds, mass, poses, velocities, states, activation, collision filters.
#include <algorithm>

#include "float_traps.hpp"
#include "physics_objects.hpp"

namespace cxb {

Body::~Body() {
  if (!world) return;
  remove_from_world();
  auto position = std::find(world->bodies.begin(), world->bodies.end(), this);
  if (position != world->bodies.end()) world->bodies.erase(position);
  shape->add_user(-1);
}

void Body::add_to_world() {
  world->dynamics->addRigidBody(rigid_body.get(), group, mask);
}

void Body::remove_from_world() {
  if (rigid_body->getBroadphaseHandle()) world->dynamics->removeRigidBody(rigid_body.get());
}

void Body::apply_kind(int32_t new_kind) {
  btRigidBody *body = rigid_body.get();
  int flags = body->getCollisionFlags() & ~(btCollisionObject::CF_STATIC_OBJECT |
                                            btCollisionObject::CF_KINEMATIC_OBJECT);
  kind = new_kind;
  if (kind == CXB_BODY_DYNAMIC) {
    btVector3 inertia(0, 0, 0);
    shape->collision->calculateLocalInertia(mass, inertia);
    body->setCollisionFlags(flags);
    body->setMassProps(mass, inertia);
    body->forceActivationState(ACTIVE_TAG);
    body->setDeactivationTime(0);
  } else {
    body->setCollisionFlags(flags | (kind == CXB_BODY_STATIC ? btCollisionObject::CF_STATIC_OBJECT
                                                              : btCollisionObject::CF_KINEMATIC_OBJECT));
    body->setMassProps(0, btVector3(0, 0, 0));
    body->setLinearVelocity(btVector3(0, 0, 0));
    body->setAngularVelocity(btVector3(0, 0, 0));
    body->forceActivationState(kind == CXB_BODY_KINEMATIC ? DISABLE_DEACTIVATION : ACTIVE_TAG);
  }
  body->updateInertiaTensor();
  if (!filter_set) {
    group = kind == CXB_BODY_DYNAMIC ? CXB_DEFAULT_GROUP : CXB_STATIC_GROUP;
    mask = kind == CXB_BODY_DYNAMIC ? CXB_ALL_GROUPS : CXB_ALL_GROUPS ^ CXB_STATIC_GROUP;
  }
}

namespace {

bool valid_kind(int32_t kind) {
  return kind == CXB_BODY_STATIC || kind == CXB_BODY_DYNAMIC || kind == CXB_BODY_KINEMATIC;
}

bool only_static_shape(const Shape &shape) {
  return shape.type == ShapeType::plane || shape.type == ShapeType::triangle_mesh;
}

bool shape_allows_kind(const Shape &shape, int32_t kind) {
  if (kind != CXB_BODY_DYNAMIC) return true;
  if (only_static_shape(shape)) return false;
  for (const std::shared_ptr<Shape> &child : shape.children)
    if (!shape_allows_kind(*child, kind)) return false;
  return true;
}

// Teleports BODY: the bounding box follows at once and the body wakes up.
void place(Body *body, const btTransform &transform) {
  btRigidBody *rigid_body = body->rigid_body.get();
  // Also the interpolation transform and the inertia tensor in the world frame.
  rigid_body->setCenterOfMassTransform(transform);
  if (rigid_body->getBroadphaseHandle()) body->world->dynamics->updateSingleAabb(rigid_body);
  if (body->kind == CXB_BODY_DYNAMIC) rigid_body->activate(true);
}

// Finds the COUNT bodies of HANDLES, failing on the first invalid one.
bool find_bodies(const char *where, int32_t count, const cxb_handle *handles,
                 std::vector<Body *> *out) {
  out->resize(count);
  for (int32_t i = 0; i < count; ++i) {
    (*out)[i] = body_table.find(handles[i]);
    if (!(*out)[i]) {
      fail(CXB_INVALID_HANDLE, "%s: body %d of %d, %#llx, is not a live body handle", where, i,
           count, static_cast<unsigned long long>(handles[i]));
      return false;
    }
  }
  return true;
}

cxb_status null_argument(const char *where) {
  return fail(CXB_INVALID_ARGUMENT, "%s: a null pointer or a negative count", where);
}

}  // namespace
}  // namespace cxb

using namespace cxb;

extern "C" {

CXB_API cxb_status cxb_body_create(cxb_handle world_handle, cxb_handle shape_handle, int32_t kind,
                                   double mass, const double *pose, cxb_handle *out_body) {
  return guarded("cxb_body_create", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_body_create";
    World *world = find_world(where, world_handle);
    if (!world) return CXB_INVALID_HANDLE;
    std::shared_ptr<Shape> shape = find_shape(where, shape_handle);
    if (!shape) return CXB_INVALID_HANDLE;
    if (!out_body) return fail(CXB_INVALID_ARGUMENT, "%s: out_body is null", where);
    if (!valid_kind(kind)) return fail(CXB_INVALID_ARGUMENT, "%s: %d is not a body kind", where, kind);
    if (!std::isfinite(mass) || mass < 0 || (kind == CXB_BODY_DYNAMIC && mass <= 0))
      return fail(CXB_INVALID_ARGUMENT, "%s: the mass %g of a %s body", where, mass,
                  kind == CXB_BODY_DYNAMIC ? "dynamic (must be positive)" : "(must not be negative)");
    if (!shape_allows_kind(*shape, kind))
      return fail(CXB_INVALID_ARGUMENT, "%s: planes and triangle meshes cannot be dynamic", where);
    btTransform transform;
    if (!read_pose(where, pose, &transform)) return CXB_INVALID_ARGUMENT;
    auto body = std::make_unique<Body>();
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape->collision.get());
    info.m_startWorldTransform = transform;
    body->rigid_body = std::make_unique<btRigidBody>(info);
    body->rigid_body->setUserPointer(body.get());
    body->shape = shape;
    body->mass = mass;
    body->apply_kind(kind);
    Body *raw = body.get();
    cxb_handle handle = body_table.insert(std::move(body));
    raw->handle = handle;
    raw->world = world;
    shape->add_user(1);
    world->bodies.push_back(raw);
    raw->add_to_world();
    *out_body = handle;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_destroy(cxb_handle body_handle) {
  return guarded("cxb_body_destroy", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    if (!body_table.take(body_handle)) return invalid_handle("cxb_body_destroy", "body", body_handle);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_get_world(cxb_handle body_handle, cxb_handle *out_world) {
  return guarded("cxb_body_get_world", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_get_world", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!out_world) return null_argument("cxb_body_get_world");
    *out_world = body->world->handle;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_get_pose(cxb_handle body_handle, double *out_pose) {
  return guarded("cxb_body_get_pose", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    Body *body = find_body("cxb_body_get_pose", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!out_pose) return null_argument("cxb_body_get_pose");
    write_pose(body->rigid_body->getWorldTransform(), out_pose);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_set_pose(cxb_handle body_handle, const double *pose) {
  return guarded("cxb_body_set_pose", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    Body *body = find_body("cxb_body_set_pose", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    btTransform transform;
    if (!read_pose("cxb_body_set_pose", pose, &transform)) return CXB_INVALID_ARGUMENT;
    place(body, transform);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_bodies_get_poses(int32_t count, const cxb_handle *bodies, double *out_poses) {
  return guarded("cxb_bodies_get_poses", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_bodies_get_poses";
    if (count < 0 || (count > 0 && (!bodies || !out_poses))) return null_argument(where);
    std::vector<Body *> found;
    if (!find_bodies(where, count, bodies, &found)) return CXB_INVALID_HANDLE;
    for (int32_t i = 0; i < count; ++i)
      write_pose(found[i]->rigid_body->getWorldTransform(), out_poses + 7 * i);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_bodies_set_poses(int32_t count, const cxb_handle *bodies, const double *poses) {
  return guarded("cxb_bodies_set_poses", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_bodies_set_poses";
    if (count < 0 || (count > 0 && (!bodies || !poses))) return null_argument(where);
    std::vector<Body *> found;
    if (!find_bodies(where, count, bodies, &found)) return CXB_INVALID_HANDLE;
    std::vector<btTransform> transforms(count);
    for (int32_t i = 0; i < count; ++i)
      if (!read_pose(where, poses + 7 * i, &transforms[i])) return CXB_INVALID_ARGUMENT;
    for (int32_t i = 0; i < count; ++i) place(found[i], transforms[i]);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_bodies_get_states(int32_t count, const cxb_handle *bodies, double *out_states) {
  return guarded("cxb_bodies_get_states", [&]() -> cxb_status {
    const char *where = "cxb_bodies_get_states";
    if (count < 0 || (count > 0 && (!bodies || !out_states))) return null_argument(where);
    std::vector<Body *> found;
    if (!find_bodies(where, count, bodies, &found)) return CXB_INVALID_HANDLE;
    for (int32_t i = 0; i < count; ++i) {
      const btRigidBody *rigid_body = found[i]->rigid_body.get();
      double *state = out_states + CXB_BODY_STATE_DOUBLES * i;
      const btTransform &transform = rigid_body->getWorldTransform();
      write_vector(transform.getOrigin(), state);
      for (int row = 0; row < 3; ++row) write_vector(transform.getBasis()[row], state + 3 + 3 * row);
      write_vector(rigid_body->getLinearVelocity(), state + 12);
      write_vector(rigid_body->getAngularVelocity(), state + 15);
      state[18] = rigid_body->getActivationState();
      state[19] = rigid_body->getDeactivationTime();
    }
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_bodies_set_states(int32_t count, const cxb_handle *bodies,
                                         const double *states) {
  return guarded("cxb_bodies_set_states", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_bodies_set_states";
    if (count < 0 || (count > 0 && (!bodies || !states))) return null_argument(where);
    std::vector<Body *> found;
    if (!find_bodies(where, count, bodies, &found)) return CXB_INVALID_HANDLE;
    for (int32_t i = 0; i < count; ++i) {
      const double *state = states + CXB_BODY_STATE_DOUBLES * i;
      int activation = static_cast<int>(state[18]);
      if (!finite_values(state, CXB_BODY_STATE_DOUBLES) || activation < ACTIVE_TAG ||
          activation > DISABLE_SIMULATION)
        return fail(CXB_INVALID_ARGUMENT, "%s: state %d of %d is not a body state", where, i, count);
    }
    for (int32_t i = 0; i < count; ++i) {
      const double *state = states + CXB_BODY_STATE_DOUBLES * i;
      Body *body = found[i];
      btRigidBody *rigid_body = body->rigid_body.get();
      btTransform transform;
      transform.setOrigin(btVector3(state[0], state[1], state[2]));
      transform.getBasis().setValue(state[3], state[4], state[5], state[6], state[7], state[8],
                                    state[9], state[10], state[11]);
      rigid_body->setCenterOfMassTransform(transform);
      if (rigid_body->getBroadphaseHandle()) body->world->dynamics->updateSingleAabb(rigid_body);
      if (body->kind == CXB_BODY_DYNAMIC) {
        btVector3 linear(state[12], state[13], state[14]), angular(state[15], state[16], state[17]);
        rigid_body->setLinearVelocity(linear);
        rigid_body->setAngularVelocity(angular);
        rigid_body->setInterpolationLinearVelocity(linear);
        rigid_body->setInterpolationAngularVelocity(angular);
        rigid_body->forceActivationState(static_cast<int>(state[18]));
        rigid_body->setDeactivationTime(state[19]);
      }
      rigid_body->clearForces();
    }
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_get_velocity(cxb_handle body_handle, double *out_velocity) {
  return guarded("cxb_body_get_velocity", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_get_velocity", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!out_velocity) return null_argument("cxb_body_get_velocity");
    write_vector(body->rigid_body->getLinearVelocity(), out_velocity);
    write_vector(body->rigid_body->getAngularVelocity(), out_velocity + 3);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_set_velocity(cxb_handle body_handle, const double *velocity) {
  return guarded("cxb_body_set_velocity", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_set_velocity", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!velocity || !finite_values(velocity, 6))
      return fail(CXB_INVALID_ARGUMENT, "cxb_body_set_velocity: the velocity is null or not finite");
    if (body->kind != CXB_BODY_DYNAMIC)
      return fail(CXB_INVALID_ARGUMENT, "cxb_body_set_velocity: only dynamic bodies have velocities");
    body->rigid_body->setLinearVelocity(btVector3(velocity[0], velocity[1], velocity[2]));
    body->rigid_body->setAngularVelocity(btVector3(velocity[3], velocity[4], velocity[5]));
    body->rigid_body->activate(true);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_get_kind(cxb_handle body_handle, int32_t *out_kind) {
  return guarded("cxb_body_get_kind", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_get_kind", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!out_kind) return null_argument("cxb_body_get_kind");
    *out_kind = body->kind;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_set_kind(cxb_handle body_handle, int32_t kind) {
  return guarded("cxb_body_set_kind", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_body_set_kind";
    Body *body = find_body(where, body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!valid_kind(kind)) return fail(CXB_INVALID_ARGUMENT, "%s: %d is not a body kind", where, kind);
    if (kind == body->kind) return CXB_OK;
    if (kind == CXB_BODY_DYNAMIC && body->mass <= 0)
      return fail(CXB_INVALID_ARGUMENT, "%s: a body of mass %g cannot be dynamic", where, body->mass);
    if (!shape_allows_kind(*body->shape, kind))
      return fail(CXB_INVALID_ARGUMENT, "%s: planes and triangle meshes cannot be dynamic", where);
    body->remove_from_world();
    body->apply_kind(kind);
    body->add_to_world();
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_get_mass(cxb_handle body_handle, double *out_mass) {
  return guarded("cxb_body_get_mass", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_get_mass", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!out_mass) return null_argument("cxb_body_get_mass");
    *out_mass = body->mass;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_set_mass(cxb_handle body_handle, double mass) {
  return guarded("cxb_body_set_mass", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_body_set_mass";
    Body *body = find_body(where, body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!std::isfinite(mass) || mass < 0 || (body->kind == CXB_BODY_DYNAMIC && mass <= 0))
      return fail(CXB_INVALID_ARGUMENT, "%s: the mass %g is not allowed for this body", where, mass);
    body->mass = mass;
    if (body->kind == CXB_BODY_DYNAMIC) {
      body->remove_from_world();
      body->apply_kind(CXB_BODY_DYNAMIC);
      body->add_to_world();
    }
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_set_material(cxb_handle body_handle, double friction,
                                         double rolling_friction, double restitution) {
  return guarded("cxb_body_set_material", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_set_material", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    const double values[3] = {friction, rolling_friction, restitution};
    if (!finite_values(values, 3) || friction < 0 || rolling_friction < 0 || restitution < 0)
      return fail(CXB_INVALID_ARGUMENT,
                  "cxb_body_set_material: friction %g, rolling friction %g and restitution %g "
                  "must be finite and not negative",
                  friction, rolling_friction, restitution);
    body->rigid_body->setFriction(friction);
    body->rigid_body->setRollingFriction(rolling_friction);
    body->rigid_body->setRestitution(restitution);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_get_activation(cxb_handle body_handle, int32_t *out_state) {
  return guarded("cxb_body_get_activation", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_get_activation", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!out_state) return null_argument("cxb_body_get_activation");
    *out_state = body->rigid_body->getActivationState();
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_set_activation(cxb_handle body_handle, int32_t state) {
  return guarded("cxb_body_set_activation", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_set_activation", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (state < CXB_ACTIVE || state > CXB_SIMULATION_DISABLED)
      return fail(CXB_INVALID_ARGUMENT, "cxb_body_set_activation: %d is not an activation state",
                  state);
    body->rigid_body->forceActivationState(state);
    if (state == CXB_ACTIVE) body->rigid_body->setDeactivationTime(0);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_get_collision_filter(cxb_handle body_handle, int32_t *out_group,
                                                 int32_t *out_mask) {
  return guarded("cxb_body_get_collision_filter", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_get_collision_filter", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!out_group || !out_mask) return null_argument("cxb_body_get_collision_filter");
    *out_group = body->group;
    *out_mask = body->mask;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_set_collision_filter(cxb_handle body_handle, int32_t group,
                                                 int32_t mask) {
  return guarded("cxb_body_set_collision_filter", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    Body *body = find_body("cxb_body_set_collision_filter", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    body->remove_from_world();
    body->group = group;
    body->mask = mask;
    body->filter_set = true;
    body->add_to_world();
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_get_aabb(cxb_handle body_handle, double *out_aabb) {
  return guarded("cxb_body_get_aabb", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    Body *body = find_body("cxb_body_get_aabb", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!out_aabb) return null_argument("cxb_body_get_aabb");
    btVector3 minimum, maximum;
    body->rigid_body->getAabb(minimum, maximum);
    write_vector(minimum, out_aabb);
    write_vector(maximum, out_aabb + 3);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_bodies_get_aabbs(int32_t count, const cxb_handle *bodies, double *out_aabbs) {
  return guarded("cxb_bodies_get_aabbs", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_bodies_get_aabbs";
    if (count < 0 || (count > 0 && (!bodies || !out_aabbs))) return null_argument(where);
    std::vector<Body *> found;
    if (!find_bodies(where, count, bodies, &found)) return CXB_INVALID_HANDLE;
    for (int32_t i = 0; i < count; ++i) {
      btVector3 minimum, maximum;
      found[i]->rigid_body->getAabb(minimum, maximum);
      write_vector(minimum, out_aabbs + 6 * i);
      write_vector(maximum, out_aabbs + 6 * i + 3);
    }
    return CXB_OK;
  });
}

}  // extern "C"
