// physics_queries.cpp -- contacts (one body, pairs, all pairs, batched), closest points and ray tests.
#include <algorithm>

#include "float_traps.hpp"
#include "physics_objects.hpp"

namespace cxb {
namespace {

// Queries see every body whose group and mask are nonzero.
void see_every_body(btCollisionWorld::ContactResultCallback *callback) {
  callback->m_collisionFilterGroup = CXB_ALL_GROUPS;
  callback->m_collisionFilterMask = CXB_ALL_GROUPS;
}

void fill_contact(const btManifoldPoint &point, const btCollisionObject *a, const btCollisionObject *b,
                  bool swapped, cxb_contact *out) {
  out->body_a = body_of(a)->handle;
  out->body_b = body_of(b)->handle;
  if (swapped) {
    write_vector(point.getPositionWorldOnB(), out->position_a);
    write_vector(point.getPositionWorldOnA(), out->position_b);
    write_vector(-point.m_normalWorldOnB, out->normal_on_b);
  } else {
    write_vector(point.getPositionWorldOnA(), out->position_a);
    write_vector(point.getPositionWorldOnB(), out->position_b);
    write_vector(point.m_normalWorldOnB, out->normal_on_b);
  }
  out->distance = point.getDistance();
}

// Collects the contact points of SELF with others, SELF always as body A.
struct ContactCollector : btCollisionWorld::ContactResultCallback {
  const btCollisionObject *self;
  double max_distance;
  std::vector<cxb_contact> contacts;

  ContactCollector(const btCollisionObject *self_object, double distance)
      : self(self_object), max_distance(distance) {
    see_every_body(this);
    m_closestDistanceThreshold = std::max(0.0, distance);
  }

  btScalar addSingleResult(btManifoldPoint &point, const btCollisionObjectWrapper *wrapper0, int,
                           int, const btCollisionObjectWrapper *wrapper1, int, int) override {
    if (point.getDistance() > max_distance) return 0;
    const btCollisionObject *object0 = wrapper0->getCollisionObject();
    const btCollisionObject *object1 = wrapper1->getCollisionObject();
    bool swapped = object0 != self;
    cxb_contact contact;
    fill_contact(point, swapped ? object1 : object0, swapped ? object0 : object1, swapped, &contact);
    contacts.push_back(contact);
    return 0;
  }
};

// Only whether there is a contact; later pairs are skipped once one is found.
struct ContactFlag : btCollisionWorld::ContactResultCallback {
  double max_distance;
  bool found = false;

  explicit ContactFlag(double distance) : max_distance(distance) {
    see_every_body(this);
    m_closestDistanceThreshold = std::max(0.0, distance);
  }

  bool needsCollision(btBroadphaseProxy *proxy) const override {
    return !found && btCollisionWorld::ContactResultCallback::needsCollision(proxy);
  }

  btScalar addSingleResult(btManifoldPoint &point, const btCollisionObjectWrapper *, int, int,
                           const btCollisionObjectWrapper *, int, int) override {
    if (point.getDistance() <= max_distance) found = true;
    return 0;
  }
};

// The distinct other bodies SELF touches, leaving out those of SKIPPED_OBJECT
// when it is not 0.
struct TouchCollector : btCollisionWorld::ContactResultCallback {
  const btCollisionObject *self;
  double max_distance;
  int32_t skipped_object;
  std::vector<const btCollisionObject *> others;

  TouchCollector(const btCollisionObject *self_object, double distance, int32_t skipped)
      : self(self_object), max_distance(distance), skipped_object(skipped) {
    see_every_body(this);
    m_closestDistanceThreshold = std::max(0.0, distance);
  }

  bool needsCollision(btBroadphaseProxy *proxy) const override {
    if (skipped_object != 0 &&
        body_of(static_cast<btCollisionObject *>(proxy->m_clientObject))->object_id ==
            skipped_object)
      return false;
    return btCollisionWorld::ContactResultCallback::needsCollision(proxy);
  }

  btScalar addSingleResult(btManifoldPoint &point, const btCollisionObjectWrapper *wrapper0, int,
                           int, const btCollisionObjectWrapper *wrapper1, int, int) override {
    if (point.getDistance() > max_distance) return 0;
    const btCollisionObject *other = wrapper0->getCollisionObject() == self
                                         ? wrapper1->getCollisionObject()
                                         : wrapper0->getCollisionObject();
    if (std::find(others.begin(), others.end(), other) == others.end()) others.push_back(other);
    return 0;
  }
};

// Bodies whose broadphase boxes overlap a box.
struct BoxCandidates : btBroadphaseAabbCallback {
  const btCollisionObject *self = nullptr;
  std::vector<btCollisionObject *> found;

  bool process(const btBroadphaseProxy *proxy) override {
    auto *object = static_cast<btCollisionObject *>(proxy->m_clientObject);
    if (object != self) found.push_back(object);
    return true;
  }
};

// Bullet's contactTest with one difference: a callback threshold above zero
// also widens the search for candidates, which contactTest does not, so that
// bodies within the threshold are found however far their boxes are apart.
void contact_test(Body *body, btCollisionWorld::ContactResultCallback &callback) {
  btCollisionWorld *world = body->world->dynamics.get();
  btRigidBody *object = body->rigid_body.get();
  double margin = callback.m_closestDistanceThreshold;
  if (margin <= 0) {
    world->contactTest(object, callback);
    return;
  }
  btVector3 minimum, maximum;
  object->getCollisionShape()->getAabb(object->getWorldTransform(), minimum, maximum);
  btVector3 widening(margin, margin, margin);
  BoxCandidates candidates;
  candidates.self = object;
  world->getBroadphase()->aabbTest(minimum - widening, maximum + widening, candidates);
  for (btCollisionObject *other : candidates.found)
    if (callback.needsCollision(other->getBroadphaseHandle()))
      world->contactPairTest(object, other, callback);
}

cxb_status write_contacts(const char *where, const std::vector<cxb_contact> &contacts,
                          int32_t capacity, cxb_contact *out_contacts, int32_t *out_count) {
  if (!out_count || capacity < 0 || (capacity > 0 && !out_contacts))
    return fail(CXB_INVALID_ARGUMENT, "%s: a null pointer or a negative capacity", where);
  size_t written = std::min(contacts.size(), static_cast<size_t>(capacity));
  std::copy(contacts.begin(), contacts.begin() + written, out_contacts);
  *out_count = static_cast<int32_t>(contacts.size());
  return CXB_OK;
}

bool valid_distance(const char *where, double distance) {
  if (std::isfinite(distance)) return true;
  fail(CXB_INVALID_ARGUMENT, "%s: the distance %g is not finite", where, distance);
  return false;
}

// The two bodies of a pair query, which must share a world.
bool find_pair(const char *where, cxb_handle handle_a, cxb_handle handle_b, Body **a, Body **b) {
  *a = find_body(where, handle_a);
  if (!*a) return false;
  *b = find_body(where, handle_b);
  if (!*b) return false;
  if ((*a)->world != (*b)->world) {
    fail(CXB_INVALID_ARGUMENT, "%s: bodies %#llx and %#llx are in different worlds", where,
         static_cast<unsigned long long>(handle_a), static_cast<unsigned long long>(handle_b));
    return false;
  }
  return true;
}

void ray_test(World *world, const double *ray, cxb_ray_hit *out) {
  btVector3 from(ray[0], ray[1], ray[2]), to(ray[3], ray[4], ray[5]);
  btCollisionWorld::ClosestRayResultCallback callback(from, to);
  callback.m_collisionFilterGroup = CXB_ALL_GROUPS;
  callback.m_collisionFilterMask = CXB_ALL_GROUPS;
  world->dynamics->rayTest(from, to, callback);
  if (callback.hasHit()) {
    out->body = body_of(callback.m_collisionObject)->handle;
    write_vector(callback.m_hitPointWorld, out->position);
    write_vector(callback.m_hitNormalWorld, out->normal);
    out->fraction = callback.m_closestHitFraction;
  } else {
    *out = cxb_ray_hit{0, {0, 0, 0}, {0, 0, 0}, 1};
  }
}

}  // namespace
}  // namespace cxb

using namespace cxb;

extern "C" {

CXB_API cxb_status cxb_body_contacts(cxb_handle body_handle, double max_distance, int32_t capacity,
                                     cxb_contact *out_contacts, int32_t *out_count) {
  return guarded("cxb_body_contacts", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_body_contacts";
    Body *body = find_body(where, body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!valid_distance(where, max_distance)) return CXB_INVALID_ARGUMENT;
    ContactCollector collector(body->rigid_body.get(), max_distance);
    QueryScope scope(body->world->dispatcher);
    contact_test(body, collector);
    return write_contacts(where, collector.contacts, capacity, out_contacts, out_count);
  });
}

CXB_API cxb_status cxb_body_pair_contacts(cxb_handle body_a, cxb_handle body_b, double max_distance,
                                          int32_t capacity, cxb_contact *out_contacts,
                                          int32_t *out_count) {
  return guarded("cxb_body_pair_contacts", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_body_pair_contacts";
    Body *a, *b;
    if (!find_pair(where, body_a, body_b, &a, &b)) return cxb_status(CXB_INVALID_HANDLE);
    if (!valid_distance(where, max_distance)) return CXB_INVALID_ARGUMENT;
    ContactCollector collector(a->rigid_body.get(), max_distance);
    QueryScope scope(a->world->dispatcher);
    a->world->dynamics->contactPairTest(a->rigid_body.get(), b->rigid_body.get(), collector);
    return write_contacts(where, collector.contacts, capacity, out_contacts, out_count);
  });
}

CXB_API cxb_status cxb_body_closest_points(cxb_handle body_a, cxb_handle body_b,
                                           double max_distance, cxb_contact *out_contact,
                                           int32_t *out_found) {
  return guarded("cxb_body_closest_points", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_body_closest_points";
    Body *a, *b;
    if (!find_pair(where, body_a, body_b, &a, &b)) return cxb_status(CXB_INVALID_HANDLE);
    if (!valid_distance(where, max_distance)) return CXB_INVALID_ARGUMENT;
    if (!out_contact || !out_found)
      return fail(CXB_INVALID_ARGUMENT, "%s: a null out pointer", where);
    ContactCollector collector(a->rigid_body.get(), max_distance);
    QueryScope scope(a->world->dispatcher);
    a->world->dynamics->contactPairTest(a->rigid_body.get(), b->rigid_body.get(), collector);
    auto nearest = std::min_element(
        collector.contacts.begin(), collector.contacts.end(),
        [](const cxb_contact &x, const cxb_contact &y) { return x.distance < y.distance; });
    *out_found = nearest != collector.contacts.end();
    if (*out_found) *out_contact = *nearest;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_world_contacts(cxb_handle world_handle, double max_distance, int32_t capacity,
                                      cxb_contact *out_contacts, int32_t *out_count) {
  return guarded("cxb_world_contacts", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_world_contacts";
    World *world = find_world(where, world_handle);
    if (!world) return CXB_INVALID_HANDLE;
    if (!valid_distance(where, max_distance)) return CXB_INVALID_ARGUMENT;
    world->dynamics->performDiscreteCollisionDetection();
    std::vector<cxb_contact> contacts;
    btDispatcher *dispatcher = world->dynamics->getDispatcher();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold *manifold = dispatcher->getManifoldByIndexInternal(m);
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint &point = manifold->getContactPoint(p);
        if (point.getDistance() > max_distance) continue;
        cxb_contact contact;
        fill_contact(point, manifold->getBody0(), manifold->getBody1(), false, &contact);
        contacts.push_back(contact);
      }
    }
    return write_contacts(where, contacts, capacity, out_contacts, out_count);
  });
}

CXB_API cxb_status cxb_bodies_contact_test(int32_t count, const cxb_handle *bodies, double margin,
                                           int32_t *out_in_contact) {
  return guarded("cxb_bodies_contact_test", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_bodies_contact_test";
    if (count < 0 || (count > 0 && (!bodies || !out_in_contact)))
      return fail(CXB_INVALID_ARGUMENT, "%s: a null pointer or a negative count", where);
    if (!valid_distance(where, margin)) return CXB_INVALID_ARGUMENT;
    for (int32_t i = 0; i < count; ++i) {
      Body *body = find_body(where, bodies[i]);
      if (!body) return CXB_INVALID_HANDLE;
      ContactFlag flag(margin);
      QueryScope scope(body->world->dispatcher);
      contact_test(body, flag);
      out_in_contact[i] = flag.found;
    }
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_pairs_contact_test(int32_t count, const cxb_handle *bodies_a,
                                               const cxb_handle *bodies_b, double margin,
                                               int32_t *out_in_contact) {
  return guarded("cxb_body_pairs_contact_test", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_body_pairs_contact_test";
    if (count < 0 || (count > 0 && (!bodies_a || !bodies_b || !out_in_contact)))
      return fail(CXB_INVALID_ARGUMENT, "%s: a null pointer or a negative count", where);
    if (!valid_distance(where, margin)) return CXB_INVALID_ARGUMENT;
    for (int32_t i = 0; i < count; ++i) {
      Body *a, *b;
      if (!find_pair(where, bodies_a[i], bodies_b[i], &a, &b)) return cxb_status(CXB_INVALID_HANDLE);
      ContactFlag flag(margin);
      QueryScope scope(a->world->dispatcher);
      a->world->dynamics->contactPairTest(a->rigid_body.get(), b->rigid_body.get(), flag);
      out_in_contact[i] = flag.found;
    }
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_bodies_touching(int32_t count, const cxb_handle *bodies, double margin,
                                       int32_t skip_same_object, int32_t capacity,
                                       cxb_handle *out_pairs, int32_t *out_count) {
  return guarded("cxb_bodies_touching", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_bodies_touching";
    if (count < 0 || capacity < 0 || !out_count || (count > 0 && !bodies) ||
        (capacity > 0 && !out_pairs))
      return fail(CXB_INVALID_ARGUMENT, "%s: a null pointer or a negative count", where);
    if (!valid_distance(where, margin)) return CXB_INVALID_ARGUMENT;
    int32_t pairs = 0;
    for (int32_t i = 0; i < count; ++i) {
      Body *body = find_body(where, bodies[i]);
      if (!body) return CXB_INVALID_HANDLE;
      TouchCollector collector(body->rigid_body.get(), margin,
                               skip_same_object ? body->object_id : 0);
      QueryScope scope(body->world->dispatcher);
      contact_test(body, collector);
      for (const btCollisionObject *other : collector.others) {
        if (pairs < capacity) {
          out_pairs[2 * pairs] = body->handle;
          out_pairs[2 * pairs + 1] = body_of(other)->handle;
        }
        ++pairs;
      }
    }
    *out_count = pairs;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_world_ray_test(cxb_handle world_handle, const double *from, const double *to,
                                      cxb_ray_hit *out_hit) {
  return guarded("cxb_world_ray_test", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    World *world = find_world("cxb_world_ray_test", world_handle);
    if (!world) return CXB_INVALID_HANDLE;
    if (!from || !to || !out_hit || !finite_values(from, 3) || !finite_values(to, 3))
      return fail(CXB_INVALID_ARGUMENT, "cxb_world_ray_test: a null pointer or a point not finite");
    const double ray[6] = {from[0], from[1], from[2], to[0], to[1], to[2]};
    ray_test(world, ray, out_hit);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_world_ray_test_batch(cxb_handle world_handle, int32_t count,
                                            const double *rays, cxb_handle *out_bodies,
                                            double *out_hits) {
  return guarded("cxb_world_ray_test_batch", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    World *world = find_world("cxb_world_ray_test_batch", world_handle);
    if (!world) return CXB_INVALID_HANDLE;
    if (count < 0 || (count > 0 && (!rays || !out_bodies || !out_hits)))
      return fail(CXB_INVALID_ARGUMENT, "cxb_world_ray_test_batch: a null pointer or a negative count");
    if (!finite_values(rays, 6 * count))
      return fail(CXB_INVALID_ARGUMENT, "cxb_world_ray_test_batch: a ray point is not finite");
    for (int32_t i = 0; i < count; ++i) {
      cxb_ray_hit hit;
      ray_test(world, rays + 6 * i, &hit);
      out_bodies[i] = hit.body;
      double *out = out_hits + 7 * i;
      std::copy(hit.position, hit.position + 3, out);
      std::copy(hit.normal, hit.normal + 3, out + 3);
      out[6] = hit.fraction;
    }
    return CXB_OK;
  });
}

}  // extern "C"
