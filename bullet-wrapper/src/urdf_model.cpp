// urdf_model.cpp -- parsing URDF with urdfdom into the flat description of the C API.
#include "urdf_model.hpp"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "bounding_primitives.hpp"
#include "console_capture.hpp"
#include "error.hpp"
#include "mesh_paths.hpp"

namespace cxb {

HandleTable<UrdfModel> urdf_models(HandleKind::urdf_model);

namespace {

void copy_pose(const urdf::Pose &pose, double *out) {
  out[0] = pose.position.x;
  out[1] = pose.position.y;
  out[2] = pose.position.z;
  double x = pose.rotation.x, y = pose.rotation.y, z = pose.rotation.z, w = pose.rotation.w;
  double norm = std::sqrt(x * x + y * y + z * z + w * w);
  if (!(norm > 0)) {
    x = y = z = 0;
    w = norm = 1;
  }
  out[3] = x / norm;
  out[4] = y / norm;
  out[5] = z / norm;
  out[6] = w / norm;
}

int32_t joint_type(int urdf_type) {
  switch (urdf_type) {
    case urdf::Joint::REVOLUTE: return CXB_JOINT_REVOLUTE;
    case urdf::Joint::CONTINUOUS: return CXB_JOINT_CONTINUOUS;
    case urdf::Joint::PRISMATIC: return CXB_JOINT_PRISMATIC;
    case urdf::Joint::FLOATING: return CXB_JOINT_FLOATING;
    case urdf::Joint::PLANAR: return CXB_JOINT_PLANAR;
    default: return CXB_JOINT_FIXED;
  }
}

struct Loader {
  std::string source;
  std::string base_directory;
  std::vector<std::string> search_path;
  UrdfModel *model;
  urdf::ModelInterfaceSharedPtr parsed;

  UrdfGeometry geometry(const urdf::GeometrySharedPtr &shape, const urdf::Pose &origin,
                        int32_t link, bool collision, int32_t index) {
    UrdfGeometry result;
    copy_pose(origin, result.origin);
    if (!shape) {
      // urdfdom accepts a visual without a shape only in broken files; a tiny
      // sphere keeps the indices of the link's geometries as written.
      result.type = CXB_GEOMETRY_SPHERE;
      return result;
    }
    switch (shape->type) {
      case urdf::Geometry::BOX: {
        auto box = std::static_pointer_cast<urdf::Box>(shape);
        result.type = CXB_GEOMETRY_BOX;
        result.size[0] = box->dim.x;
        result.size[1] = box->dim.y;
        result.size[2] = box->dim.z;
        break;
      }
      case urdf::Geometry::CYLINDER: {
        auto cylinder = std::static_pointer_cast<urdf::Cylinder>(shape);
        result.type = CXB_GEOMETRY_CYLINDER;
        result.size[0] = cylinder->radius;
        result.size[1] = cylinder->length;
        break;
      }
      case urdf::Geometry::SPHERE: {
        auto sphere = std::static_pointer_cast<urdf::Sphere>(shape);
        result.type = CXB_GEOMETRY_SPHERE;
        result.size[0] = sphere->radius;
        break;
      }
      case urdf::Geometry::MESH: {
        auto mesh = std::static_pointer_cast<urdf::Mesh>(shape);
        result.type = CXB_GEOMETRY_MESH;
        result.mesh_uri = mesh->filename;
        result.mesh_scale[0] = mesh->scale.x;
        result.mesh_scale[1] = mesh->scale.y;
        result.mesh_scale[2] = mesh->scale.z;
        MeshLookup lookup = resolve_mesh_path(mesh->filename, base_directory, search_path);
        result.mesh_file = lookup.file;
        result.mesh_found = lookup.found;
        if (!lookup.found) {
          UrdfMissingMesh missing;
          missing.uri = mesh->filename;
          for (const std::string &candidate : lookup.candidates) {
            if (!missing.looked_for.empty()) missing.looked_for += ':';
            missing.looked_for += candidate;
          }
          if (lookup.candidates.empty())
            missing.looked_for = "nowhere (no search path directory holds its package)";
          missing.link = link;
          missing.collision = collision;
          missing.index = index;
          model->missing_meshes.push_back(missing);
        }
        break;
      }
    }
    return result;
  }

  void add_link(const urdf::LinkConstSharedPtr &link, int32_t parent_joint) {
    int32_t index = static_cast<int32_t>(model->links.size());
    model->links.emplace_back();
    UrdfLink &flat = model->links.back();
    flat.name = link->name;
    flat.parent_joint = parent_joint;
    if (link->inertial) {
      flat.has_inertial = true;
      flat.mass = link->inertial->mass;
      copy_pose(link->inertial->origin, flat.inertial_origin);
      const urdf::Inertial &i = *link->inertial;
      double inertia[6] = {i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz};
      std::memcpy(flat.inertia, inertia, sizeof inertia);
    }
    std::vector<UrdfGeometry> visuals, collisions;
    for (const urdf::VisualSharedPtr &visual : link->visual_array) {
      if (!visual) continue;
      UrdfGeometry shape = geometry(visual->geometry, visual->origin, index, false,
                                    static_cast<int32_t>(visuals.size()));
      shape.name = visual->name;
      shape.material = visual->material_name;
      if (visual->material) {
        shape.has_color = true;
        const urdf::Color &color = visual->material->color;
        double rgba[4] = {color.r, color.g, color.b, color.a};
        std::memcpy(shape.color, rgba, sizeof rgba);
      }
      visuals.push_back(shape);
    }
    for (const urdf::CollisionSharedPtr &collision : link->collision_array) {
      if (!collision) continue;
      UrdfGeometry shape = geometry(collision->geometry, collision->origin, index, true,
                                    static_cast<int32_t>(collisions.size()));
      shape.name = collision->name;
      collisions.push_back(shape);
    }
    flat.visuals = std::move(visuals);
    flat.collisions = std::move(collisions);
    for (const urdf::JointSharedPtr &joint : link->child_joints) {
      int32_t joint_index = static_cast<int32_t>(model->joints.size());
      model->joints.emplace_back();
      UrdfJoint &flat_joint = model->joints.back();
      flat_joint.name = joint->name;
      flat_joint.type = joint_type(joint->type);
      flat_joint.parent_link = index;
      flat_joint.child_link = joint_index + 1;
      copy_pose(joint->parent_to_joint_origin_transform, flat_joint.origin);
      if (flat_joint.type != CXB_JOINT_FIXED) {
        double x = joint->axis.x, y = joint->axis.y, z = joint->axis.z;
        double norm = std::sqrt(x * x + y * y + z * z);
        if (norm > 0) {
          flat_joint.axis[0] = x / norm;
          flat_joint.axis[1] = y / norm;
          flat_joint.axis[2] = z / norm;
        }
      }
      if (joint->limits) {
        flat_joint.effort = joint->limits->effort;
        flat_joint.velocity = joint->limits->velocity;
        if (flat_joint.type == CXB_JOINT_REVOLUTE || flat_joint.type == CXB_JOINT_PRISMATIC) {
          flat_joint.has_limits = true;
          flat_joint.lower = joint->limits->lower;
          flat_joint.upper = joint->limits->upper;
        }
      }
      if (joint->mimic) {
        flat_joint.mimic_multiplier = joint->mimic->multiplier;
        flat_joint.mimic_offset = joint->mimic->offset;
        mimic_names[joint_index] = joint->mimic->joint_name;
      }
      add_link(parsed->getLink(joint->child_link_name), joint_index);
    }
  }

  std::map<int32_t, std::string> mimic_names;
};

std::string missing_mesh_report(const UrdfModel &model) {
  std::ostringstream report;
  report << "urdf " << model.source << ": " << model.missing_meshes.size()
         << (model.missing_meshes.size() == 1 ? " mesh file is" : " mesh files are")
         << " missing";
  for (const UrdfMissingMesh &missing : model.missing_meshes) {
    report << "\n  " << missing.uri << " (link " << model.links[missing.link].name << ", "
           << (missing.collision ? "collision" : "visual") << "), looked for "
           << missing.looked_for;
  }
  return report.str();
}

// Parses XML (named SOURCE in messages) into a new model in *OUT_MODEL.
cxb_status load(const std::string &xml, const std::string &source,
                const std::string &base_directory, const char *search_path,
                int32_t mesh_policy, cxb_handle *out_model) {
  if (mesh_policy < CXB_MESHES_REQUIRED || mesh_policy > CXB_MESHES_KEEP_MISSING)
    return fail(CXB_INVALID_ARGUMENT, "urdf %s: unknown mesh policy %d", source.c_str(),
                mesh_policy);
  Loader loader;
  {
    ConsoleCapture capture;
    loader.parsed = urdf::parseURDF(xml);
    if (!loader.parsed || !loader.parsed->getRoot()) {
      std::string said = capture.text();
      if (said.empty()) said = "urdfdom gave no reason";
      return fail(CXB_PARSE_ERROR, "urdf file %s does not parse: %s", source.c_str(),
                  said.c_str());
    }
  }
  auto model = std::make_unique<UrdfModel>();
  model->name = loader.parsed->getName();
  model->source = source;
  loader.source = source;
  loader.base_directory = base_directory;
  loader.search_path = split_search_path(search_path);
  loader.model = model.get();
  loader.add_link(loader.parsed->getRoot(), -1);
  for (const auto &[joint, master_name] : loader.mimic_names) {
    for (size_t j = 0; j < model->joints.size(); ++j)
      if (model->joints[j].name == master_name) model->joints[joint].mimic_joint = static_cast<int32_t>(j);
    if (model->joints[joint].mimic_joint < 0)
      return fail(CXB_PARSE_ERROR, "urdf file %s: joint %s mimics joint %s, which does not exist",
                  source.c_str(), model->joints[joint].name.c_str(), master_name.c_str());
  }
  if (!model->missing_meshes.empty()) {
    if (mesh_policy == CXB_MESHES_REQUIRED)
      return fail(CXB_FILE_ERROR, "%s", missing_mesh_report(*model).c_str());
    if (mesh_policy == CXB_MESHES_REPLACE_MISSING) replace_missing_meshes(*model);
  }
  *out_model = urdf_models.insert(std::move(model));
  return CXB_OK;
}

UrdfModel *find_model(cxb_handle handle, const char *function) {
  UrdfModel *model = urdf_models.find(handle);
  if (!model) fail(CXB_INVALID_HANDLE, "%s: %#llx is not a live urdf model", function,
                   static_cast<unsigned long long>(handle));
  return model;
}

cxb_status out_of_range(const char *function, const char *what, int32_t index, size_t count,
                        const UrdfModel &model) {
  return fail(CXB_NOT_FOUND, "%s: urdf %s has no %s %d (it has %zu)", function,
              model.source.c_str(), what, index, count);
}

void copy_geometry(const UrdfGeometry &geometry, cxb_urdf_geometry_info *out) {
  out->type = geometry.type;
  out->mesh_found = geometry.mesh_found;
  out->replaced = geometry.replaced;
  out->has_color = geometry.has_color;
  std::memcpy(out->origin, geometry.origin, sizeof out->origin);
  std::memcpy(out->size, geometry.size, sizeof out->size);
  std::memcpy(out->mesh_scale, geometry.mesh_scale, sizeof out->mesh_scale);
  std::memcpy(out->color, geometry.color, sizeof out->color);
  out->mesh_file = geometry.mesh_file.c_str();
  out->mesh_uri = geometry.mesh_uri.c_str();
  out->material = geometry.material.c_str();
  out->name = geometry.name.c_str();
}

}  // namespace
}  // namespace cxb

using cxb::fail;
using cxb::guarded;

extern "C" {

CXB_API cxb_status cxb_urdf_load_file(const char *path, const char *search_path,
                                      int32_t mesh_policy, cxb_handle *out_model) {
  return guarded("cxb_urdf_load_file", [&]() -> cxb_status {
    if (!path || !out_model) return fail(CXB_INVALID_ARGUMENT, "cxb_urdf_load_file: null argument");
    std::ifstream file(path, std::ios::binary);
    std::error_code error;
    if (!file || std::filesystem::is_directory(path, error))
      return fail(CXB_FILE_ERROR, "urdf file %s cannot be read: %s", path,
                  std::filesystem::exists(path, error) ? "not a readable file" : "it does not exist");
    std::ostringstream text;
    text << file.rdbuf();
    std::filesystem::path absolute = std::filesystem::absolute(path, error);
    std::string directory = (error ? std::filesystem::path(path) : absolute).parent_path().string();
    return cxb::load(text.str(), path, directory, search_path, mesh_policy, out_model);
  });
}

CXB_API cxb_status cxb_urdf_load_string(const char *xml, const char *source_name,
                                        const char *base_directory, const char *search_path,
                                        int32_t mesh_policy, cxb_handle *out_model) {
  return guarded("cxb_urdf_load_string", [&]() -> cxb_status {
    if (!xml || !out_model) return fail(CXB_INVALID_ARGUMENT, "cxb_urdf_load_string: null argument");
    return cxb::load(xml, source_name ? source_name : "<string>",
                     base_directory ? base_directory : "", search_path, mesh_policy, out_model);
  });
}

CXB_API cxb_status cxb_urdf_destroy(cxb_handle model) {
  return guarded("cxb_urdf_destroy", [&]() -> cxb_status {
    if (!cxb::urdf_models.take(model))
      return fail(CXB_INVALID_HANDLE, "cxb_urdf_destroy: %#llx is not a live urdf model",
                  static_cast<unsigned long long>(model));
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_urdf_name(cxb_handle handle, const char **out_name) {
  cxb::UrdfModel *model = cxb::find_model(handle, "cxb_urdf_name");
  if (!model) return CXB_INVALID_HANDLE;
  if (!out_name) return fail(CXB_INVALID_ARGUMENT, "cxb_urdf_name: out_name is null");
  *out_name = model->name.c_str();
  return CXB_OK;
}

CXB_API cxb_status cxb_urdf_source(cxb_handle handle, const char **out_source) {
  cxb::UrdfModel *model = cxb::find_model(handle, "cxb_urdf_source");
  if (!model) return CXB_INVALID_HANDLE;
  if (!out_source) return fail(CXB_INVALID_ARGUMENT, "cxb_urdf_source: out_source is null");
  *out_source = model->source.c_str();
  return CXB_OK;
}

CXB_API cxb_status cxb_urdf_counts(cxb_handle handle, int32_t *out_link_count,
                                   int32_t *out_joint_count, int32_t *out_missing_mesh_count) {
  cxb::UrdfModel *model = cxb::find_model(handle, "cxb_urdf_counts");
  if (!model) return CXB_INVALID_HANDLE;
  if (!out_link_count || !out_joint_count || !out_missing_mesh_count)
    return fail(CXB_INVALID_ARGUMENT, "cxb_urdf_counts: null out-pointer");
  *out_link_count = static_cast<int32_t>(model->links.size());
  *out_joint_count = static_cast<int32_t>(model->joints.size());
  *out_missing_mesh_count = static_cast<int32_t>(model->missing_meshes.size());
  return CXB_OK;
}

CXB_API cxb_status cxb_urdf_link(cxb_handle handle, int32_t index, cxb_urdf_link_info *out_link) {
  cxb::UrdfModel *model = cxb::find_model(handle, "cxb_urdf_link");
  if (!model) return CXB_INVALID_HANDLE;
  if (!out_link) return fail(CXB_INVALID_ARGUMENT, "cxb_urdf_link: out_link is null");
  if (index < 0 || static_cast<size_t>(index) >= model->links.size())
    return cxb::out_of_range("cxb_urdf_link", "link", index, model->links.size(), *model);
  const cxb::UrdfLink &link = model->links[index];
  out_link->name = link.name.c_str();
  out_link->parent_joint = link.parent_joint;
  out_link->visual_count = static_cast<int32_t>(link.visuals.size());
  out_link->collision_count = static_cast<int32_t>(link.collisions.size());
  out_link->has_inertial = link.has_inertial;
  out_link->mass = link.mass;
  std::memcpy(out_link->inertial_origin, link.inertial_origin, sizeof out_link->inertial_origin);
  std::memcpy(out_link->inertia, link.inertia, sizeof out_link->inertia);
  return CXB_OK;
}

CXB_API cxb_status cxb_urdf_joint(cxb_handle handle, int32_t index, cxb_urdf_joint_info *out_joint) {
  cxb::UrdfModel *model = cxb::find_model(handle, "cxb_urdf_joint");
  if (!model) return CXB_INVALID_HANDLE;
  if (!out_joint) return fail(CXB_INVALID_ARGUMENT, "cxb_urdf_joint: out_joint is null");
  if (index < 0 || static_cast<size_t>(index) >= model->joints.size())
    return cxb::out_of_range("cxb_urdf_joint", "joint", index, model->joints.size(), *model);
  const cxb::UrdfJoint &joint = model->joints[index];
  out_joint->name = joint.name.c_str();
  out_joint->type = joint.type;
  out_joint->parent_link = joint.parent_link;
  out_joint->child_link = joint.child_link;
  out_joint->has_limits = joint.has_limits;
  out_joint->mimic_joint = joint.mimic_joint;
  out_joint->reserved = 0;
  std::memcpy(out_joint->origin, joint.origin, sizeof out_joint->origin);
  std::memcpy(out_joint->axis, joint.axis, sizeof out_joint->axis);
  out_joint->lower = joint.lower;
  out_joint->upper = joint.upper;
  out_joint->effort = joint.effort;
  out_joint->velocity = joint.velocity;
  out_joint->mimic_multiplier = joint.mimic_joint >= 0 ? joint.mimic_multiplier : 0;
  out_joint->mimic_offset = joint.mimic_joint >= 0 ? joint.mimic_offset : 0;
  return CXB_OK;
}

CXB_API cxb_status cxb_urdf_missing_mesh(cxb_handle handle, int32_t index,
                                         cxb_urdf_missing_mesh_info *out_missing) {
  cxb::UrdfModel *model = cxb::find_model(handle, "cxb_urdf_missing_mesh");
  if (!model) return CXB_INVALID_HANDLE;
  if (!out_missing) return fail(CXB_INVALID_ARGUMENT, "cxb_urdf_missing_mesh: out_missing is null");
  if (index < 0 || static_cast<size_t>(index) >= model->missing_meshes.size())
    return cxb::out_of_range("cxb_urdf_missing_mesh", "missing mesh", index,
                             model->missing_meshes.size(), *model);
  const cxb::UrdfMissingMesh &missing = model->missing_meshes[index];
  out_missing->uri = missing.uri.c_str();
  out_missing->looked_for = missing.looked_for.c_str();
  out_missing->link = missing.link;
  out_missing->collision = missing.collision;
  out_missing->index = missing.index;
  out_missing->reserved = 0;
  return CXB_OK;
}

CXB_API cxb_status cxb_urdf_link_geometry(cxb_handle handle, int32_t link, int32_t collision,
                                          int32_t index, cxb_urdf_geometry_info *out_geometry) {
  cxb::UrdfModel *model = cxb::find_model(handle, "cxb_urdf_link_geometry");
  if (!model) return CXB_INVALID_HANDLE;
  if (!out_geometry)
    return fail(CXB_INVALID_ARGUMENT, "cxb_urdf_link_geometry: out_geometry is null");
  if (link < 0 || static_cast<size_t>(link) >= model->links.size())
    return cxb::out_of_range("cxb_urdf_link_geometry", "link", link, model->links.size(), *model);
  const cxb::UrdfLink &flat = model->links[link];
  const std::vector<cxb::UrdfGeometry> &geometries = collision ? flat.collisions : flat.visuals;
  if (index < 0 || static_cast<size_t>(index) >= geometries.size())
    return fail(CXB_NOT_FOUND, "cxb_urdf_link_geometry: link %s of urdf %s has no %s %d (it has %zu)",
                flat.name.c_str(), model->source.c_str(), collision ? "collision" : "visual",
                index, geometries.size());
  cxb::copy_geometry(geometries[index], out_geometry);
  return CXB_OK;
}

CXB_API cxb_status cxb_urdf_find_link(cxb_handle handle, const char *name, int32_t *out_index) {
  cxb::UrdfModel *model = cxb::find_model(handle, "cxb_urdf_find_link");
  if (!model) return CXB_INVALID_HANDLE;
  if (!name || !out_index) return fail(CXB_INVALID_ARGUMENT, "cxb_urdf_find_link: null argument");
  for (size_t i = 0; i < model->links.size(); ++i)
    if (model->links[i].name == name) {
      *out_index = static_cast<int32_t>(i);
      return CXB_OK;
    }
  return fail(CXB_NOT_FOUND, "urdf %s has no link named %s", model->source.c_str(), name);
}

CXB_API cxb_status cxb_urdf_find_joint(cxb_handle handle, const char *name, int32_t *out_index) {
  cxb::UrdfModel *model = cxb::find_model(handle, "cxb_urdf_find_joint");
  if (!model) return CXB_INVALID_HANDLE;
  if (!name || !out_index) return fail(CXB_INVALID_ARGUMENT, "cxb_urdf_find_joint: null argument");
  for (size_t i = 0; i < model->joints.size(); ++i)
    if (model->joints[i].name == name) {
      *out_index = static_cast<int32_t>(i);
      return CXB_OK;
    }
  return fail(CXB_NOT_FOUND, "urdf %s has no joint named %s", model->source.c_str(), name);
}

}  // extern "C"
