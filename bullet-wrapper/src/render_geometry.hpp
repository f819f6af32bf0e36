// render_geometry.hpp -- the triangles that stand for a collision shape when it is drawn.
#ifndef CXB_RENDER_GEOMETRY_HPP
#define CXB_RENDER_GEOMETRY_HPP

#include "physics_objects.hpp"

namespace cxb {

// SHAPE's own triangles in its frame, made once (compounds have none of their
// own: their children are drawn at their child transforms).
const RenderGeometry &render_geometry(Shape &shape);

}  // namespace cxb

#endif  // CXB_RENDER_GEOMETRY_HPP
