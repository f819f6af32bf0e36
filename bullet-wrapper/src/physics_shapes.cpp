// physics_shapes.cpp -- collision shapes: primitives, planes, convex hulls and compounds.
#include "float_traps.hpp"
#include "physics_objects.hpp"
#include "physics_shapes.hpp"

namespace cxb {

// Convex hulls keep their margin small: Bullet adds it outside the hull's
// points, and objects standing on tables must not hover.
const double convex_hull_margin = 0.001;

void Shape::add_user(int delta) {
  std::lock_guard<std::mutex> lock(users_mutex);
  users += delta;
  for (const std::shared_ptr<Shape> &child : children) child->add_user(delta);
}

bool Shape::in_use() {
  std::lock_guard<std::mutex> lock(users_mutex);
  return users > 0;
}

cxb_status insert_shape(const char *where, std::shared_ptr<Shape> shape, cxb_handle *out_shape) {
  if (!out_shape) return fail(CXB_INVALID_ARGUMENT, "%s: out_shape is null", where);
  auto entry = std::make_unique<ShapeEntry>();
  entry->shape = std::move(shape);
  *out_shape = shape_table.insert(std::move(entry));
  return CXB_OK;
}

std::shared_ptr<Shape> make_convex_hull(const double *points, int count) {
  auto shape = std::make_shared<Shape>();
  shape->type = ShapeType::convex_hull;
  auto hull = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < count; ++i)
    hull->addPoint(btVector3(points[3 * i], points[3 * i + 1], points[3 * i + 2]), false);
  hull->setMargin(convex_hull_margin);
  hull->recalcLocalAabb();
  shape->hull_points.assign(points, points + 3 * count);
  shape->collision = std::move(hull);
  return shape;
}

namespace {

bool positive(double value) { return std::isfinite(value) && value > 0; }

cxb_status make_primitive(const char *where, ShapeType type, btCollisionShape *collision,
                          cxb_handle *out_shape) {
  auto shape = std::make_shared<Shape>();
  shape->type = type;
  shape->collision.reset(collision);
  return insert_shape(where, std::move(shape), out_shape);
}

bool contains(const Shape &shape, const Shape *part) {
  if (&shape == part) return true;
  for (const std::shared_ptr<Shape> &child : shape.children)
    if (contains(*child, part)) return true;
  return false;
}

}  // namespace

}  // namespace cxb

using namespace cxb;

extern "C" {

CXB_API cxb_status cxb_shape_create_box(const double *half_extents, cxb_handle *out_shape) {
  return guarded("cxb_shape_create_box", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    if (!half_extents || !positive(half_extents[0]) || !positive(half_extents[1]) ||
        !positive(half_extents[2]))
      return fail(CXB_INVALID_ARGUMENT, "cxb_shape_create_box: half extents must be positive");
    return make_primitive(
        "cxb_shape_create_box", ShapeType::box,
        new btBoxShape(btVector3(half_extents[0], half_extents[1], half_extents[2])), out_shape);
  });
}

CXB_API cxb_status cxb_shape_create_sphere(double radius, cxb_handle *out_shape) {
  return guarded("cxb_shape_create_sphere", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    if (!positive(radius))
      return fail(CXB_INVALID_ARGUMENT, "cxb_shape_create_sphere: the radius %g must be positive",
                  radius);
    return make_primitive("cxb_shape_create_sphere", ShapeType::sphere, new btSphereShape(radius),
                          out_shape);
  });
}

CXB_API cxb_status cxb_shape_create_cylinder(double radius, double length, cxb_handle *out_shape) {
  return guarded("cxb_shape_create_cylinder", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    if (!positive(radius) || !positive(length))
      return fail(CXB_INVALID_ARGUMENT,
                  "cxb_shape_create_cylinder: radius %g and length %g must be positive", radius,
                  length);
    return make_primitive("cxb_shape_create_cylinder", ShapeType::cylinder,
                          new btCylinderShapeZ(btVector3(radius, radius, length / 2)), out_shape);
  });
}

CXB_API cxb_status cxb_shape_create_capsule(double radius, double length, cxb_handle *out_shape) {
  return guarded("cxb_shape_create_capsule", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    if (!positive(radius) || !(std::isfinite(length) && length >= 0))
      return fail(CXB_INVALID_ARGUMENT,
                  "cxb_shape_create_capsule: radius %g must be positive and length %g not negative",
                  radius, length);
    return make_primitive("cxb_shape_create_capsule", ShapeType::capsule,
                          new btCapsuleShapeZ(radius, length), out_shape);
  });
}

CXB_API cxb_status cxb_shape_create_plane(const double *normal, double constant,
                                          cxb_handle *out_shape) {
  return guarded("cxb_shape_create_plane", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    if (!normal || !finite_values(normal, 3) || !std::isfinite(constant))
      return fail(CXB_INVALID_ARGUMENT, "cxb_shape_create_plane: the normal or constant is not finite");
    btVector3 direction(normal[0], normal[1], normal[2]);
    if (direction.length2() < 1e-24)
      return fail(CXB_INVALID_ARGUMENT, "cxb_shape_create_plane: the normal is zero");
    return make_primitive("cxb_shape_create_plane", ShapeType::plane,
                          new btStaticPlaneShape(direction.normalized(), constant), out_shape);
  });
}

CXB_API cxb_status cxb_shape_create_convex_hull(const double *points, int32_t count,
                                                cxb_handle *out_shape) {
  return guarded("cxb_shape_create_convex_hull", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    if (!points || count < 1)
      return fail(CXB_INVALID_ARGUMENT,
                  "cxb_shape_create_convex_hull: needs at least one point (got %d)", count);
    if (!finite_values(points, 3 * count))
      return fail(CXB_INVALID_ARGUMENT, "cxb_shape_create_convex_hull: a point is not finite");
    return insert_shape("cxb_shape_create_convex_hull", make_convex_hull(points, count), out_shape);
  });
}

CXB_API cxb_status cxb_shape_create_compound(cxb_handle *out_shape) {
  return guarded("cxb_shape_create_compound", [&]() -> cxb_status {
    auto shape = std::make_shared<Shape>();
    shape->type = ShapeType::compound;
    shape->collision = std::make_unique<btCompoundShape>();
    return insert_shape("cxb_shape_create_compound", std::move(shape), out_shape);
  });
}

CXB_API cxb_status cxb_shape_compound_add(cxb_handle compound_handle, cxb_handle child_handle,
                                          const double *pose) {
  return guarded("cxb_shape_compound_add", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_shape_compound_add";
    std::shared_ptr<Shape> compound = find_shape(where, compound_handle);
    if (!compound) return CXB_INVALID_HANDLE;
    std::shared_ptr<Shape> child = find_shape(where, child_handle);
    if (!child) return CXB_INVALID_HANDLE;
    if (compound->type != ShapeType::compound)
      return fail(CXB_INVALID_ARGUMENT, "%s: shape %#llx is not a compound", where,
                  static_cast<unsigned long long>(compound_handle));
    if (child->type == ShapeType::plane)
      return fail(CXB_INVALID_ARGUMENT, "%s: a plane cannot be part of a compound", where);
    if (contains(*child, compound.get()))
      return fail(CXB_INVALID_ARGUMENT, "%s: the child contains the compound itself", where);
    if (compound->in_use())
      return fail(CXB_INVALID_ARGUMENT, "%s: the compound is already used by a body", where);
    btTransform transform;
    if (!read_pose(where, pose, &transform)) return CXB_INVALID_ARGUMENT;
    static_cast<btCompoundShape *>(compound->collision.get())
        ->addChildShape(transform, child->collision.get());
    compound->children.push_back(child);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_shape_get_aabb(cxb_handle shape_handle, const double *pose, double *out_aabb) {
  return guarded("cxb_shape_get_aabb", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    std::shared_ptr<Shape> shape = find_shape("cxb_shape_get_aabb", shape_handle);
    if (!shape) return CXB_INVALID_HANDLE;
    btTransform transform;
    if (!read_pose("cxb_shape_get_aabb", pose, &transform)) return CXB_INVALID_ARGUMENT;
    if (!out_aabb) return fail(CXB_INVALID_ARGUMENT, "cxb_shape_get_aabb: out_aabb is null");
    btVector3 minimum, maximum;
    shape->collision->getAabb(transform, minimum, maximum);
    write_vector(minimum, out_aabb);
    write_vector(maximum, out_aabb + 3);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_shape_destroy(cxb_handle shape_handle) {
  return guarded("cxb_shape_destroy", [&]() -> cxb_status {
    if (!shape_table.take(shape_handle))
      return invalid_handle("cxb_shape_destroy", "shape", shape_handle);
    return CXB_OK;
  });
}

}  // extern "C"
