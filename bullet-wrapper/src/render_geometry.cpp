// render_geometry.cpp -- tessellating collision shapes (coarsely) into triangles for the renderer.
#include "render_geometry.hpp"

#include <LinearMath/btConvexHullComputer.h>
#include <LinearMath/btGeometryUtil.h>

namespace cxb {
namespace {

// Around-the-axis segments of round shapes: coarse, since perception only
// counts pixels.
const int round_segments = 16;
const int sphere_rings = 8;
// Half the side of the square drawn for a plane.
const double plane_half_size = 50.0;

void add_triangle(RenderGeometry *geometry, const btVector3 &a, const btVector3 &b,
                  const btVector3 &c) {
  btVector3 normal = (b - a).cross(c - a);
  if (normal.length2() < 1e-30) return;
  normal.normalize();
  for (const btVector3 *corner : {&a, &b, &c})
    for (int axis = 0; axis < 3; ++axis) {
      geometry->positions.push_back(static_cast<float>((*corner)[axis]));
      geometry->normals.push_back(static_cast<float>(normal[axis]));
    }
}

void add_quad(RenderGeometry *geometry, const btVector3 &a, const btVector3 &b, const btVector3 &c,
              const btVector3 &d) {
  add_triangle(geometry, a, b, c);
  add_triangle(geometry, a, c, d);
}

void tessellate_box(const btVector3 &half, RenderGeometry *geometry) {
  auto corner = [&](int x, int y, int z) {
    return btVector3(x ? half.x() : -half.x(), y ? half.y() : -half.y(), z ? half.z() : -half.z());
  };
  add_quad(geometry, corner(0, 0, 0), corner(0, 1, 0), corner(1, 1, 0), corner(1, 0, 0));
  add_quad(geometry, corner(0, 0, 1), corner(1, 0, 1), corner(1, 1, 1), corner(0, 1, 1));
  add_quad(geometry, corner(0, 0, 0), corner(1, 0, 0), corner(1, 0, 1), corner(0, 0, 1));
  add_quad(geometry, corner(0, 1, 0), corner(0, 1, 1), corner(1, 1, 1), corner(1, 1, 0));
  add_quad(geometry, corner(0, 0, 0), corner(0, 0, 1), corner(0, 1, 1), corner(0, 1, 0));
  add_quad(geometry, corner(1, 0, 0), corner(1, 1, 0), corner(1, 1, 1), corner(1, 0, 1));
}

btVector3 ring_point(double radius, int segment, double z) {
  double angle = 2 * SIMD_PI * segment / round_segments;
  return btVector3(radius * std::cos(angle), radius * std::sin(angle), z);
}

void tessellate_cylinder(double radius, double half_length, RenderGeometry *geometry) {
  btVector3 top(0, 0, half_length), bottom(0, 0, -half_length);
  for (int s = 0; s < round_segments; ++s) {
    btVector3 a = ring_point(radius, s, -half_length), b = ring_point(radius, s + 1, -half_length);
    btVector3 c = ring_point(radius, s + 1, half_length), d = ring_point(radius, s, half_length);
    add_quad(geometry, a, b, c, d);
    add_triangle(geometry, top, d, c);
    add_triangle(geometry, bottom, b, a);
  }
}

// A sphere of RADIUS whose upper half is lifted by LIFT and lower half
// lowered by it, joined by a cylinder's side (a capsule; a sphere for LIFT 0).
void tessellate_rounded(double radius, double lift, RenderGeometry *geometry) {
  auto point = [&](int ring, int segment, double shift) {
    double polar = SIMD_PI * ring / sphere_rings;
    btVector3 p = ring_point(radius * std::sin(polar), segment, radius * std::cos(polar) + shift);
    return p;
  };
  for (int ring = 0; ring < sphere_rings; ++ring) {
    double shift = ring < sphere_rings / 2 ? lift : -lift;
    for (int s = 0; s < round_segments; ++s)
      add_quad(geometry, point(ring, s, shift), point(ring + 1, s, shift),
               point(ring + 1, s + 1, shift), point(ring, s + 1, shift));
  }
  if (lift > 0)
    for (int s = 0; s < round_segments; ++s)
      add_quad(geometry, ring_point(radius, s, -lift), ring_point(radius, s + 1, -lift),
               ring_point(radius, s + 1, lift), ring_point(radius, s, lift));
}

void tessellate_plane(const btStaticPlaneShape &plane, RenderGeometry *geometry) {
  btVector3 normal = plane.getPlaneNormal();
  btVector3 centre = normal * plane.getPlaneConstant();
  btVector3 u, v;
  btPlaneSpace1(normal, u, v);
  u *= plane_half_size;
  v *= plane_half_size;
  add_quad(geometry, centre - u - v, centre + u - v, centre + u + v, centre - u + v);
}

void tessellate_hull(const std::vector<double> &points, RenderGeometry *geometry) {
  btConvexHullComputer hull;
  hull.compute(points.data(), 3 * sizeof(double), static_cast<int>(points.size() / 3), 0, 0);
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge *first = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge *edge = first->getNextEdgeOfFace();
    btVector3 origin = hull.vertices[first->getSourceVertex()];
    while (edge->getTargetVertex() != first->getSourceVertex()) {
      add_triangle(geometry, origin, hull.vertices[edge->getSourceVertex()],
                   hull.vertices[edge->getTargetVertex()]);
      edge = edge->getNextEdgeOfFace();
    }
  }
}

void tessellate_mesh(const Mesh &mesh, RenderGeometry *geometry) {
  auto vertex = [&](int index) {
    return btVector3(mesh.vertices[3 * index], mesh.vertices[3 * index + 1],
                     mesh.vertices[3 * index + 2]);
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    add_triangle(geometry, vertex(mesh.indices[t]), vertex(mesh.indices[t + 1]),
                 vertex(mesh.indices[t + 2]));
}

void tessellate(Shape &shape, RenderGeometry *geometry) {
  switch (shape.type) {
    case ShapeType::box:
      tessellate_box(static_cast<btBoxShape *>(shape.collision.get())->getHalfExtentsWithMargin(),
                     geometry);
      break;
    case ShapeType::sphere:
      tessellate_rounded(static_cast<btSphereShape *>(shape.collision.get())->getRadius(), 0,
                         geometry);
      break;
    case ShapeType::cylinder: {
      btVector3 half =
          static_cast<btCylinderShape *>(shape.collision.get())->getHalfExtentsWithMargin();
      tessellate_cylinder(half.x(), half.z(), geometry);
      break;
    }
    case ShapeType::capsule: {
      auto *capsule = static_cast<btCapsuleShape *>(shape.collision.get());
      tessellate_rounded(capsule->getRadius(), capsule->getHalfHeight(), geometry);
      break;
    }
    case ShapeType::plane:
      tessellate_plane(*static_cast<btStaticPlaneShape *>(shape.collision.get()), geometry);
      break;
    case ShapeType::convex_hull:
      tessellate_hull(shape.hull_points, geometry);
      break;
    case ShapeType::triangle_mesh:
      tessellate_mesh(*shape.mesh, geometry);
      break;
    case ShapeType::compound:
      break;
  }
}

}  // namespace

const RenderGeometry &render_geometry(Shape &shape) {
  std::call_once(shape.render_geometry_once, [&]() { tessellate(shape, &shape.render_geometry); });
  return shape.render_geometry;
}

}  // namespace cxb
