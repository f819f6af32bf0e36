// physics_shapes.hpp -- making shapes and handing out their handles (shared by shapes and meshes).
#ifndef CXB_PHYSICS_SHAPES_HPP
#define CXB_PHYSICS_SHAPES_HPP

#include "physics_objects.hpp"

namespace cxb {

// A new handle for SHAPE in *OUT_SHAPE.
cxb_status insert_shape(const char *where, std::shared_ptr<Shape> shape, cxb_handle *out_shape);

// A convex hull shape of COUNT points (3 doubles each).
std::shared_ptr<Shape> make_convex_hull(const double *points, int count);

}  // namespace cxb

#endif  // CXB_PHYSICS_SHAPES_HPP
