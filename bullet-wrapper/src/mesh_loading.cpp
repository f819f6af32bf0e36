// mesh_loading.cpp -- triangle meshes read through assimp, and the shapes made of them.
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <LinearMath/btConvexHullComputer.h>
#include <assimp/Importer.hpp>
#include <sys/stat.h>

#include <algorithm>

#include "float_traps.hpp"
#include "physics_objects.hpp"
#include "physics_shapes.hpp"

namespace cxb {
namespace {

bool regular_file_exists(const char *path) {
  struct stat status;
  return stat(path, &status) == 0 && S_ISREG(status.st_mode);
}

// Appends every triangle of NODE and its children, in the scene's frame.
void collect_triangles(const aiScene *scene, const aiNode *node, const aiMatrix4x4 &parent,
                       const double *scale, Mesh *mesh) {
  aiMatrix4x4 transform = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh *source = scene->mMeshes[node->mMeshes[m]];
    int base = static_cast<int>(mesh->vertices.size() / 3);
    for (unsigned v = 0; v < source->mNumVertices; ++v) {
      aiVector3D point = transform * source->mVertices[v];
      mesh->vertices.push_back(point.x * scale[0]);
      mesh->vertices.push_back(point.y * scale[1]);
      mesh->vertices.push_back(point.z * scale[2]);
    }
    for (unsigned f = 0; f < source->mNumFaces; ++f) {
      const aiFace &face = source->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int corner = 0; corner < 3; ++corner)
        mesh->indices.push_back(base + static_cast<int>(face.mIndices[corner]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect_triangles(scene, node->mChildren[c], transform, scale, mesh);
}

void compute_aabb(Mesh *mesh) {
  for (int axis = 0; axis < 3; ++axis) {
    mesh->aabb[axis] = mesh->vertices.empty() ? 0 : mesh->vertices[axis];
    mesh->aabb[axis + 3] = mesh->aabb[axis];
  }
  for (size_t i = 0; i < mesh->vertices.size(); i += 3)
    for (int axis = 0; axis < 3; ++axis) {
      mesh->aabb[axis] = std::min(mesh->aabb[axis], mesh->vertices[i + axis]);
      mesh->aabb[axis + 3] = std::max(mesh->aabb[axis + 3], mesh->vertices[i + axis]);
    }
}

}  // namespace
}  // namespace cxb

using namespace cxb;

extern "C" {

CXB_API cxb_status cxb_mesh_load(const char *path, const double *scale, cxb_handle *out_mesh) {
  return guarded("cxb_mesh_load", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    if (!path || !out_mesh)
      return fail(CXB_INVALID_ARGUMENT, "cxb_mesh_load: path or out_mesh is null");
    const double unit_scale[3] = {1, 1, 1};
    const double *factors = scale ? scale : unit_scale;
    if (!finite_values(factors, 3) || factors[0] == 0 || factors[1] == 0 || factors[2] == 0)
      return fail(CXB_INVALID_ARGUMENT, "cxb_mesh_load: the scale of %s is zero or not finite", path);
    if (!regular_file_exists(path))
      return fail(CXB_FILE_ERROR, "cxb_mesh_load: the mesh file %s does not exist", path);
    Assimp::Importer importer;
    // Vertices stay in the file's own frame: a URDF places them in its link.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene *scene = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode)
      return fail(CXB_PARSE_ERROR, "cxb_mesh_load: assimp cannot read the mesh file %s: %s", path,
                  importer.GetErrorString());
    auto mesh = std::make_shared<Mesh>();
    mesh->path = path;
    collect_triangles(scene, scene->mRootNode, aiMatrix4x4(), factors, mesh.get());
    if (mesh->indices.empty())
      return fail(CXB_PARSE_ERROR, "cxb_mesh_load: the mesh file %s has no triangles", path);
    compute_aabb(mesh.get());
    auto entry = std::make_unique<MeshEntry>();
    entry->mesh = std::move(mesh);
    *out_mesh = mesh_table.insert(std::move(entry));
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_mesh_destroy(cxb_handle mesh_handle) {
  return guarded("cxb_mesh_destroy", [&]() -> cxb_status {
    if (!mesh_table.take(mesh_handle)) return invalid_handle("cxb_mesh_destroy", "mesh", mesh_handle);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_mesh_counts(cxb_handle mesh_handle, int32_t *out_vertex_count,
                                   int32_t *out_triangle_count) {
  return guarded("cxb_mesh_counts", [&]() -> cxb_status {
    std::shared_ptr<Mesh> mesh = find_mesh("cxb_mesh_counts", mesh_handle);
    if (!mesh) return CXB_INVALID_HANDLE;
    if (!out_vertex_count || !out_triangle_count)
      return fail(CXB_INVALID_ARGUMENT, "cxb_mesh_counts: a null out pointer");
    *out_vertex_count = static_cast<int32_t>(mesh->vertices.size() / 3);
    *out_triangle_count = static_cast<int32_t>(mesh->indices.size() / 3);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_mesh_data(cxb_handle mesh_handle, double *out_vertices, int32_t *out_indices) {
  return guarded("cxb_mesh_data", [&]() -> cxb_status {
    std::shared_ptr<Mesh> mesh = find_mesh("cxb_mesh_data", mesh_handle);
    if (!mesh) return CXB_INVALID_HANDLE;
    if (out_vertices) std::copy(mesh->vertices.begin(), mesh->vertices.end(), out_vertices);
    if (out_indices) std::copy(mesh->indices.begin(), mesh->indices.end(), out_indices);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_mesh_get_aabb(cxb_handle mesh_handle, double *out_aabb) {
  return guarded("cxb_mesh_get_aabb", [&]() -> cxb_status {
    std::shared_ptr<Mesh> mesh = find_mesh("cxb_mesh_get_aabb", mesh_handle);
    if (!mesh) return CXB_INVALID_HANDLE;
    if (!out_aabb) return fail(CXB_INVALID_ARGUMENT, "cxb_mesh_get_aabb: out_aabb is null");
    std::copy(mesh->aabb, mesh->aabb + 6, out_aabb);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_shape_create_triangle_mesh(cxb_handle mesh_handle, cxb_handle *out_shape) {
  return guarded("cxb_shape_create_triangle_mesh", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    std::shared_ptr<Mesh> mesh = find_mesh("cxb_shape_create_triangle_mesh", mesh_handle);
    if (!mesh) return CXB_INVALID_HANDLE;
    auto shape = std::make_shared<Shape>();
    shape->type = ShapeType::triangle_mesh;
    shape->mesh = mesh;
    btIndexedMesh part;
    part.m_numTriangles = static_cast<int>(mesh->indices.size() / 3);
    part.m_triangleIndexBase = reinterpret_cast<const unsigned char *>(mesh->indices.data());
    part.m_triangleIndexStride = 3 * sizeof(int);
    part.m_numVertices = static_cast<int>(mesh->vertices.size() / 3);
    part.m_vertexBase = reinterpret_cast<const unsigned char *>(mesh->vertices.data());
    part.m_vertexStride = 3 * sizeof(double);
    part.m_indexType = PHY_INTEGER;
    part.m_vertexType = PHY_DOUBLE;
    shape->mesh_interface = std::make_unique<btTriangleIndexVertexArray>();
    shape->mesh_interface->addIndexedMesh(part, PHY_INTEGER);
    shape->collision = std::make_unique<btBvhTriangleMeshShape>(shape->mesh_interface.get(), true);
    return insert_shape("cxb_shape_create_triangle_mesh", std::move(shape), out_shape);
  });
}

CXB_API cxb_status cxb_shape_create_mesh_hull(cxb_handle mesh_handle, cxb_handle *out_shape) {
  return guarded("cxb_shape_create_mesh_hull", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    std::shared_ptr<Mesh> mesh = find_mesh("cxb_shape_create_mesh_hull", mesh_handle);
    if (!mesh) return CXB_INVALID_HANDLE;
    btConvexHullComputer hull;
    int vertex_count = static_cast<int>(mesh->vertices.size() / 3);
    hull.compute(mesh->vertices.data(), 3 * sizeof(double), vertex_count, 0, 0);
    std::vector<double> points;
    if (hull.vertices.size() > 0) {
      for (int i = 0; i < hull.vertices.size(); ++i)
        for (int axis = 0; axis < 3; ++axis) points.push_back(hull.vertices[i][axis]);
    } else {
      // A flat or degenerate mesh has no hull of its own; its vertices are one.
      points = mesh->vertices;
    }
    return insert_shape("cxb_shape_create_mesh_hull",
                        make_convex_hull(points.data(), static_cast<int>(points.size() / 3)),
                        out_shape);
  });
}

}  // extern "C"
