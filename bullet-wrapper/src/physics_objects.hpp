// physics_objects.hpp -- the objects behind physics handles (worlds, shapes, meshes, bodies) and their lookups.
#ifndef CXB_PHYSICS_OBJECTS_HPP
#define CXB_PHYSICS_OBJECTS_HPP

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "cram_xform_bullet.h"
#include "error.hpp"
#include "handles.hpp"

namespace cxb {

// Triangles ready to draw: 9 floats of positions and 9 of normals per triangle.
struct RenderGeometry {
  std::vector<float> positions;
  std::vector<float> normals;
  size_t triangle_count() const { return positions.size() / 9; }
};

// A triangle mesh as loaded from a file, already scaled.
struct Mesh {
  std::string path;
  std::vector<double> vertices;  // x y z per vertex
  std::vector<int> indices;      // 3 per triangle
  double aabb[6] = {0, 0, 0, 0, 0, 0};
};

struct MeshEntry {
  std::shared_ptr<Mesh> mesh;
};

enum class ShapeType { box, sphere, cylinder, capsule, plane, convex_hull, compound, triangle_mesh };

struct Shape {
  ShapeType type = ShapeType::box;
  std::unique_ptr<btCollisionShape> collision;
  // Compounds: the children, in the order of the compound's child indices.
  std::vector<std::shared_ptr<Shape>> children;
  // Triangle meshes: the mesh whose arrays Bullet's interface points into.
  std::shared_ptr<Mesh> mesh;
  std::unique_ptr<btTriangleIndexVertexArray> mesh_interface;
  // Convex hulls: the hull's points (the renderer triangulates their hull).
  std::vector<double> hull_points;
  // How many bodies use this shape directly or through compounds.
  std::mutex users_mutex;
  int users = 0;
  // The triangles the renderer draws, made on first use.
  std::once_flag render_geometry_once;
  RenderGeometry render_geometry;

  void add_user(int delta);
  bool in_use();
};

struct ShapeEntry {
  std::shared_ptr<Shape> shape;
};

struct World;

struct Body {
  cxb_handle handle = 0;
  World *world = nullptr;
  std::shared_ptr<Shape> shape;
  std::unique_ptr<btRigidBody> rigid_body;
  int32_t kind = CXB_BODY_STATIC;
  double mass = 0;
  bool filter_set = false;  // group and mask given by the caller
  int32_t group = CXB_STATIC_GROUP;
  int32_t mask = CXB_ALL_GROUPS ^ CXB_STATIC_GROUP;
  // Rendering.
  int32_t object_id = 0;
  float color[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  bool visible = true;

  ~Body();
  // Puts the body into its world with its group and mask.
  void add_to_world();
  void remove_from_world();
  // Sets Bullet's flags, mass and inertia for KIND; the body must be out of the world.
  void apply_kind(int32_t new_kind);
};

// Bullet's dispatcher skips pairs of two resting bodies, which the simulation
// need not update but a query must see: queries set answer_queries.
struct QueryDispatcher : btCollisionDispatcher {
  bool answer_queries = false;

  explicit QueryDispatcher(btCollisionConfiguration *configuration)
      : btCollisionDispatcher(configuration) {}

  bool needsCollision(const btCollisionObject *body0, const btCollisionObject *body1) override {
    if (answer_queries) return body0->checkCollideWith(body1) && body1->checkCollideWith(body0);
    return btCollisionDispatcher::needsCollision(body0, body1);
  }
};

// Makes WORLD's dispatcher answer queries while it lives.
struct QueryScope {
  QueryDispatcher &dispatcher;
  explicit QueryScope(QueryDispatcher &query_dispatcher) : dispatcher(query_dispatcher) {
    dispatcher.answer_queries = true;
  }
  ~QueryScope() { dispatcher.answer_queries = false; }
};

// Small pools: worlds are made and dropped often, and pools grow on demand.
struct SmallPools : btDefaultCollisionConstructionInfo {
  SmallPools() {
    m_defaultMaxPersistentManifoldPoolSize = 256;
    m_defaultMaxCollisionAlgorithmPoolSize = 256;
  }
};

struct World {
  cxb_handle handle = 0;
  btDefaultCollisionConfiguration configuration{SmallPools()};
  QueryDispatcher dispatcher{&configuration};
  std::unique_ptr<btBroadphaseInterface> broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics;
  std::vector<Body *> bodies;  // in creation order

  World();
  ~World();
};

extern HandleTable<World> world_table;
extern HandleTable<ShapeEntry> shape_table;
extern HandleTable<MeshEntry> mesh_table;
extern HandleTable<Body> body_table;

// Lookups that leave the failure message when HANDLE is not what is expected.
World *find_world(const char *where, cxb_handle handle);
std::shared_ptr<Shape> find_shape(const char *where, cxb_handle handle);
std::shared_ptr<Mesh> find_mesh(const char *where, cxb_handle handle);
Body *find_body(const char *where, cxb_handle handle);

// Fails with CXB_INVALID_HANDLE naming WHERE and HANDLE.
cxb_status invalid_handle(const char *where, const char *kind, cxb_handle handle);

// Reads the pose at POSE (7 doubles); false (with the message set) when it
// holds a NaN, an infinity or a zero quaternion.
bool read_pose(const char *where, const double *pose, btTransform *out);
void write_pose(const btTransform &transform, double *out);
bool finite_values(const double *values, int count);

inline void write_vector(const btVector3 &vector, double *out) {
  out[0] = vector.x();
  out[1] = vector.y();
  out[2] = vector.z();
}

// The body behind a Bullet collision object (every object in our worlds is one).
inline Body *body_of(const btCollisionObject *object) {
  return static_cast<Body *>(object->getUserPointer());
}

}  // namespace cxb

#endif  // CXB_PHYSICS_OBJECTS_HPP
