// rendering.cpp -- off-screen rendering of a world with OSMesa: RGB, depth, segmentation and visibility.
#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <set>

#include "float_traps.hpp"
#include "physics_objects.hpp"
#include "render_geometry.hpp"

namespace cxb {
namespace {

const int32_t max_image_side = 4096;
const int32_t max_object_id = (1 << 24) - 1;

struct Camera {
  btTransform pose;
  double field_of_view = 1;
  double near_plane = 0.01;
  double far_plane = 100;
};

struct Renderer {
  int32_t width = 0, height = 0;
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's colour buffer, RGBA
  std::mutex mutex;
  std::vector<uint8_t> rgb;
  std::vector<float> depth;
  std::vector<int32_t> segmentation;
  bool has_rgb = false, has_depth = false, has_segmentation = false;
  int32_t bodies_drawn = 0;
  int64_t triangles_drawn = 0;

  ~Renderer() {
    if (context) OSMesaDestroyContext(context);
  }
};

HandleTable<Renderer> renderer_table(HandleKind::renderer);

enum class Pass { colour, segmentation };

// A plane n . p + d >= 0 on the inside of the view.
struct ViewPlane {
  btVector3 normal;
  double offset;
};

bool read_camera(const char *where, const double *values, Camera *out) {
  if (!values) {
    fail(CXB_INVALID_ARGUMENT, "%s: the camera is a null pointer", where);
    return false;
  }
  if (!read_pose(where, values, &out->pose)) return false;
  out->field_of_view = values[7];
  out->near_plane = values[8];
  out->far_plane = values[9];
  if (!finite_values(values + 7, 3) || !(out->field_of_view > 0 && out->field_of_view < SIMD_PI) ||
      !(out->near_plane > 0 && out->far_plane > out->near_plane)) {
    fail(CXB_INVALID_ARGUMENT,
         "%s: the camera's field of view %g must be in (0, pi) and its clipping distances %g < %g "
         "positive",
         where, values[7], values[8], values[9]);
    return false;
  }
  return true;
}

Renderer *find_renderer(const char *where, cxb_handle handle) {
  Renderer *renderer = renderer_table.find(handle);
  if (!renderer) invalid_handle(where, "renderer", handle);
  return renderer;
}

bool make_current(const char *where, Renderer *renderer) {
  if (OSMesaMakeCurrent(renderer->context, renderer->buffer.data(), GL_UNSIGNED_BYTE,
                        renderer->width, renderer->height))
    return true;
  fail(CXB_RENDER_ERROR, "%s: OSMesa cannot make the renderer's context current", where);
  return false;
}

std::vector<ViewPlane> view_planes(const Camera &camera, double aspect) {
  double tan_vertical = std::tan(camera.field_of_view / 2);
  double tan_horizontal = tan_vertical * aspect;
  const btMatrix3x3 &rotation = camera.pose.getBasis();
  const btVector3 &eye = camera.pose.getOrigin();
  std::vector<ViewPlane> planes;
  auto add = [&](const btVector3 &local_normal, double local_offset) {
    btVector3 normal = rotation * local_normal;
    planes.push_back(ViewPlane{normal, local_offset - normal.dot(eye)});
  };
  add(btVector3(1, 0, 0), -camera.near_plane);
  add(btVector3(-1, 0, 0), camera.far_plane);
  add(btVector3(tan_horizontal, -1, 0), 0);
  add(btVector3(tan_horizontal, 1, 0), 0);
  add(btVector3(tan_vertical, 0, -1), 0);
  add(btVector3(tan_vertical, 0, 1), 0);
  return planes;
}

bool may_be_seen(const std::vector<ViewPlane> &planes, const btVector3 &minimum,
                 const btVector3 &maximum) {
  for (const ViewPlane &plane : planes) {
    btVector3 farthest(plane.normal.x() > 0 ? maximum.x() : minimum.x(),
                       plane.normal.y() > 0 ? maximum.y() : minimum.y(),
                       plane.normal.z() > 0 ? maximum.z() : minimum.z());
    if (plane.normal.dot(farthest) + plane.offset < 0) return false;
  }
  return true;
}

void load_transform(const btTransform &transform) {
  double matrix[16];
  transform.getOpenGLMatrix(matrix);
  glMultMatrixd(matrix);
}

int64_t draw_shape(Shape &shape, Pass pass) {
  int64_t triangles = 0;
  if (shape.type == ShapeType::compound) {
    auto *compound = static_cast<btCompoundShape *>(shape.collision.get());
    for (size_t i = 0; i < shape.children.size(); ++i) {
      glPushMatrix();
      load_transform(compound->getChildTransform(static_cast<int>(i)));
      triangles += draw_shape(*shape.children[i], pass);
      glPopMatrix();
    }
    return triangles;
  }
  const RenderGeometry &geometry = render_geometry(shape);
  if (geometry.positions.empty()) return 0;
  glVertexPointer(3, GL_FLOAT, 0, geometry.positions.data());
  if (pass == Pass::colour) glNormalPointer(GL_FLOAT, 0, geometry.normals.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(geometry.positions.size() / 3));
  return static_cast<int64_t>(geometry.triangle_count());
}

void set_up_pass(Renderer *renderer, const Camera &camera, Pass pass) {
  glViewport(0, 0, renderer->width, renderer->height);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnableClientState(GL_VERTEX_ARRAY);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  double top = camera.near_plane * std::tan(camera.field_of_view / 2);
  double right = top * renderer->width / renderer->height;
  glFrustum(-right, right, -top, top, camera.near_plane, camera.far_plane);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  if (pass == Pass::colour) {
    glClearColor(0.82f, 0.86f, 0.9f, 1.0f);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    const GLfloat ambient[4] = {0.35f, 0.35f, 0.35f, 1.0f};
    const GLfloat diffuse[4] = {0.75f, 0.75f, 0.75f, 1.0f};
    const GLfloat from_viewer[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, from_viewer);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DITHER);
  } else {
    glClearColor(0, 0, 0, 0);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisable(GL_LIGHTING);
    glDisable(GL_DITHER);
    glShadeModel(GL_FLAT);
  }
  // OpenGL's eye looks along -z with +y up; the camera along +x with +z up.
  btTransform camera_to_eye(btMatrix3x3(0, -1, 0, 0, 0, 1, -1, 0, 0));
  load_transform(camera_to_eye * camera.pose.inverse());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

// Draws the bodies of WORLD the camera may see (only those of ONLY_OBJECT_ID when > 0).
void draw_bodies(Renderer *renderer, World *world, const Camera &camera, Pass pass,
                 int32_t only_object_id) {
  std::vector<ViewPlane> planes =
      view_planes(camera, static_cast<double>(renderer->width) / renderer->height);
  for (Body *body : world->bodies) {
    if (!body->visible || (only_object_id > 0 && body->object_id != only_object_id)) continue;
    btRigidBody *rigid_body = body->rigid_body.get();
    if (body->shape->type != ShapeType::plane) {
      btVector3 minimum, maximum;
      rigid_body->getAabb(minimum, maximum);
      if (!may_be_seen(planes, minimum, maximum)) continue;
    }
    if (pass == Pass::colour) {
      glColor4fv(body->color);
    } else {
      int32_t id = body->object_id;
      glColor3ub(static_cast<GLubyte>(id & 0xff), static_cast<GLubyte>((id >> 8) & 0xff),
                 static_cast<GLubyte>((id >> 16) & 0xff));
    }
    glPushMatrix();
    load_transform(rigid_body->getWorldTransform());
    renderer->triangles_drawn += draw_shape(*body->shape, pass);
    glPopMatrix();
    ++renderer->bodies_drawn;
  }
  glFinish();
}

// Reads the colour buffer top row first into RGB, or into object ids.
void read_colour(Renderer *renderer, Pass pass) {
  int32_t width = renderer->width, height = renderer->height;
  std::vector<unsigned char> pixels(static_cast<size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  if (pass == Pass::colour) {
    renderer->rgb.resize(static_cast<size_t>(width) * height * 3);
  } else {
    renderer->segmentation.resize(static_cast<size_t>(width) * height);
  }
  for (int32_t row = 0; row < height; ++row) {
    const unsigned char *source = pixels.data() + static_cast<size_t>(height - 1 - row) * width * 4;
    for (int32_t column = 0; column < width; ++column) {
      const unsigned char *pixel = source + 4 * column;
      size_t index = static_cast<size_t>(row) * width + column;
      if (pass == Pass::colour) {
        std::copy(pixel, pixel + 3, renderer->rgb.begin() + 3 * index);
      } else {
        renderer->segmentation[index] = pixel[0] | (pixel[1] << 8) | (pixel[2] << 16);
      }
    }
  }
}

void read_depth(Renderer *renderer, const Camera &camera) {
  int32_t width = renderer->width, height = renderer->height;
  std::vector<float> raw(static_cast<size_t>(width) * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, raw.data());
  renderer->depth.resize(raw.size());
  double near_plane = camera.near_plane, far_plane = camera.far_plane;
  for (int32_t row = 0; row < height; ++row)
    for (int32_t column = 0; column < width; ++column) {
      float value = raw[static_cast<size_t>(height - 1 - row) * width + column];
      double ndc = 2.0 * value - 1.0;
      renderer->depth[static_cast<size_t>(row) * width + column] =
          value >= 1.0f ? 0.0f
                        : static_cast<float>(2.0 * near_plane * far_plane /
                                             (far_plane + near_plane - ndc * (far_plane - near_plane)));
    }
}

void render(Renderer *renderer, World *world, const Camera &camera, int32_t outputs,
            int32_t only_object_id) {
  renderer->has_rgb = renderer->has_depth = renderer->has_segmentation = false;
  bool depth_read = false;
  if (outputs & CXB_RENDER_RGB) {
    set_up_pass(renderer, camera, Pass::colour);
    draw_bodies(renderer, world, camera, Pass::colour, only_object_id);
    read_colour(renderer, Pass::colour);
    renderer->has_rgb = true;
    if (outputs & CXB_RENDER_DEPTH) {
      read_depth(renderer, camera);
      depth_read = true;
    }
  }
  if ((outputs & CXB_RENDER_SEGMENTATION) || ((outputs & CXB_RENDER_DEPTH) && !depth_read)) {
    set_up_pass(renderer, camera, Pass::segmentation);
    draw_bodies(renderer, world, camera, Pass::segmentation, only_object_id);
    if (outputs & CXB_RENDER_SEGMENTATION) {
      read_colour(renderer, Pass::segmentation);
      renderer->has_segmentation = true;
    }
    if (!depth_read && (outputs & CXB_RENDER_DEPTH)) read_depth(renderer, camera);
  }
  renderer->has_depth = (outputs & CXB_RENDER_DEPTH) != 0;
}

// The camera at CAMERA's position looking at TARGET, +z kept up where it can be.
Camera looking_at(const Camera &camera, const btVector3 &target) {
  Camera centred = camera;
  btVector3 eye = camera.pose.getOrigin();
  btVector3 forward = target - eye;
  if (forward.length2() < 1e-18) return centred;
  forward.normalize();
  btVector3 up(0, 0, 1);
  if (std::fabs(forward.dot(up)) > 0.999) up = btVector3(1, 0, 0);
  btVector3 left = up.cross(forward).normalized();
  btVector3 top = forward.cross(left);
  centred.pose.setBasis(btMatrix3x3(forward.x(), left.x(), top.x(), forward.y(), left.y(), top.y(),
                                    forward.z(), left.z(), top.z()));
  return centred;
}

// The centre of the bounding box of the bodies with OBJECT_ID; false when none is visible.
bool object_centre(World *world, int32_t object_id, btVector3 *out) {
  bool found = false;
  btVector3 low, high;
  for (Body *body : world->bodies) {
    if (!body->visible || body->object_id != object_id) continue;
    btVector3 minimum, maximum;
    body->rigid_body->getAabb(minimum, maximum);
    if (!found) {
      low = minimum;
      high = maximum;
      found = true;
    } else {
      low.setMin(minimum);
      high.setMax(maximum);
    }
  }
  if (found) *out = (low + high) / 2;
  return found;
}

cxb_status check_world_and_renderer(const char *where, cxb_handle renderer_handle,
                                    cxb_handle world_handle, Renderer **renderer, World **world) {
  *renderer = find_renderer(where, renderer_handle);
  if (!*renderer) return CXB_INVALID_HANDLE;
  *world = find_world(where, world_handle);
  if (!*world) return CXB_INVALID_HANDLE;
  return CXB_OK;
}

}  // namespace
}  // namespace cxb

using namespace cxb;

extern "C" {

CXB_API cxb_status cxb_body_set_object_id(cxb_handle body_handle, int32_t object_id) {
  return guarded("cxb_body_set_object_id", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_set_object_id", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (object_id < 0 || object_id > max_object_id)
      return fail(CXB_INVALID_ARGUMENT, "cxb_body_set_object_id: %d is not in 0 .. %d", object_id,
                  max_object_id);
    body->object_id = object_id;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_get_object_id(cxb_handle body_handle, int32_t *out_object_id) {
  return guarded("cxb_body_get_object_id", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_get_object_id", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!out_object_id) return fail(CXB_INVALID_ARGUMENT, "cxb_body_get_object_id: a null pointer");
    *out_object_id = body->object_id;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_set_color(cxb_handle body_handle, const double *rgba) {
  return guarded("cxb_body_set_color", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_set_color", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    if (!rgba || !finite_values(rgba, 4))
      return fail(CXB_INVALID_ARGUMENT, "cxb_body_set_color: the colour is null or not finite");
    for (int i = 0; i < 4; ++i)
      body->color[i] = static_cast<float>(std::min(1.0, std::max(0.0, rgba[i])));
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_body_set_visible(cxb_handle body_handle, int32_t visible) {
  return guarded("cxb_body_set_visible", [&]() -> cxb_status {
    Body *body = find_body("cxb_body_set_visible", body_handle);
    if (!body) return CXB_INVALID_HANDLE;
    body->visible = visible != 0;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_renderer_create(int32_t width, int32_t height, cxb_handle *out_renderer) {
  return guarded("cxb_renderer_create", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    if (!out_renderer) return fail(CXB_INVALID_ARGUMENT, "cxb_renderer_create: out_renderer is null");
    if (width < 1 || height < 1 || width > max_image_side || height > max_image_side)
      return fail(CXB_INVALID_ARGUMENT, "cxb_renderer_create: the size %dx%d is not in 1 .. %d",
                  width, height, max_image_side);
    auto renderer = std::make_unique<Renderer>();
    renderer->width = width;
    renderer->height = height;
    renderer->buffer.resize(static_cast<size_t>(width) * height * 4);
    renderer->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!renderer->context)
      return fail(CXB_RENDER_ERROR, "cxb_renderer_create: OSMesa cannot create a context");
    if (!make_current("cxb_renderer_create", renderer.get())) return CXB_RENDER_ERROR;
    *out_renderer = renderer_table.insert(std::move(renderer));
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_renderer_destroy(cxb_handle renderer_handle) {
  return guarded("cxb_renderer_destroy", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    std::unique_ptr<Renderer> renderer = renderer_table.take(renderer_handle);
    if (!renderer) return invalid_handle("cxb_renderer_destroy", "renderer", renderer_handle);
    std::lock_guard<std::mutex> lock(renderer->mutex);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_renderer_size(cxb_handle renderer_handle, int32_t *out_width,
                                     int32_t *out_height) {
  return guarded("cxb_renderer_size", [&]() -> cxb_status {
    Renderer *renderer = find_renderer("cxb_renderer_size", renderer_handle);
    if (!renderer) return CXB_INVALID_HANDLE;
    if (!out_width || !out_height) return fail(CXB_INVALID_ARGUMENT, "cxb_renderer_size: a null pointer");
    *out_width = renderer->width;
    *out_height = renderer->height;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_renderer_render(cxb_handle renderer_handle, cxb_handle world_handle,
                                       const double *camera_values, int32_t outputs,
                                       int32_t only_object_id) {
  return guarded("cxb_renderer_render", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_renderer_render";
    Renderer *renderer;
    World *world;
    cxb_status status = check_world_and_renderer(where, renderer_handle, world_handle, &renderer, &world);
    if (status != CXB_OK) return status;
    Camera camera;
    if (!read_camera(where, camera_values, &camera)) return CXB_INVALID_ARGUMENT;
    if (outputs & ~(CXB_RENDER_RGB | CXB_RENDER_DEPTH | CXB_RENDER_SEGMENTATION))
      return fail(CXB_INVALID_ARGUMENT, "%s: outputs %d has unknown bits", where, outputs);
    std::lock_guard<std::mutex> lock(renderer->mutex);
    if (!make_current(where, renderer)) return CXB_RENDER_ERROR;
    renderer->bodies_drawn = 0;
    renderer->triangles_drawn = 0;
    render(renderer, world, camera, outputs, only_object_id);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_renderer_read_rgb(cxb_handle renderer_handle, uint8_t *out_rgb) {
  return guarded("cxb_renderer_read_rgb", [&]() -> cxb_status {
    Renderer *renderer = find_renderer("cxb_renderer_read_rgb", renderer_handle);
    if (!renderer) return CXB_INVALID_HANDLE;
    std::lock_guard<std::mutex> lock(renderer->mutex);
    if (!out_rgb || !renderer->has_rgb)
      return fail(CXB_INVALID_ARGUMENT, "cxb_renderer_read_rgb: a null pointer, or no RGB image rendered");
    std::copy(renderer->rgb.begin(), renderer->rgb.end(), out_rgb);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_renderer_read_depth(cxb_handle renderer_handle, float *out_depth) {
  return guarded("cxb_renderer_read_depth", [&]() -> cxb_status {
    Renderer *renderer = find_renderer("cxb_renderer_read_depth", renderer_handle);
    if (!renderer) return CXB_INVALID_HANDLE;
    std::lock_guard<std::mutex> lock(renderer->mutex);
    if (!out_depth || !renderer->has_depth)
      return fail(CXB_INVALID_ARGUMENT, "cxb_renderer_read_depth: a null pointer, or no depth image rendered");
    std::copy(renderer->depth.begin(), renderer->depth.end(), out_depth);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_renderer_read_segmentation(cxb_handle renderer_handle,
                                                  int32_t *out_segmentation) {
  return guarded("cxb_renderer_read_segmentation", [&]() -> cxb_status {
    Renderer *renderer = find_renderer("cxb_renderer_read_segmentation", renderer_handle);
    if (!renderer) return CXB_INVALID_HANDLE;
    std::lock_guard<std::mutex> lock(renderer->mutex);
    if (!out_segmentation || !renderer->has_segmentation)
      return fail(CXB_INVALID_ARGUMENT,
                  "cxb_renderer_read_segmentation: a null pointer, or no segmentation rendered");
    std::copy(renderer->segmentation.begin(), renderer->segmentation.end(), out_segmentation);
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_renderer_statistics(cxb_handle renderer_handle, int32_t *out_bodies,
                                           int64_t *out_triangles) {
  return guarded("cxb_renderer_statistics", [&]() -> cxb_status {
    Renderer *renderer = find_renderer("cxb_renderer_statistics", renderer_handle);
    if (!renderer) return CXB_INVALID_HANDLE;
    if (!out_bodies || !out_triangles)
      return fail(CXB_INVALID_ARGUMENT, "cxb_renderer_statistics: a null pointer");
    std::lock_guard<std::mutex> lock(renderer->mutex);
    *out_bodies = renderer->bodies_drawn;
    *out_triangles = renderer->triangles_drawn;
    return CXB_OK;
  });
}

CXB_API cxb_status cxb_renderer_object_visibility(cxb_handle renderer_handle, cxb_handle world_handle,
                                                  const double *camera_values, int32_t object_id,
                                                  int32_t capacity, int32_t *out_occluders,
                                                  cxb_visibility *out_visibility) {
  return guarded("cxb_renderer_object_visibility", [&]() -> cxb_status {
    MaskedFloatTraps masked;
    const char *where = "cxb_renderer_object_visibility";
    Renderer *renderer;
    World *world;
    cxb_status status = check_world_and_renderer(where, renderer_handle, world_handle, &renderer, &world);
    if (status != CXB_OK) return status;
    Camera camera;
    if (!read_camera(where, camera_values, &camera)) return CXB_INVALID_ARGUMENT;
    if (object_id < 1 || object_id > max_object_id)
      return fail(CXB_INVALID_ARGUMENT, "%s: the object id %d is not in 1 .. %d", where, object_id,
                  max_object_id);
    if (!out_visibility || capacity < 0 || (capacity > 0 && !out_occluders))
      return fail(CXB_INVALID_ARGUMENT, "%s: a null pointer or a negative capacity", where);
    std::lock_guard<std::mutex> lock(renderer->mutex);
    if (!make_current(where, renderer)) return CXB_RENDER_ERROR;
    renderer->bodies_drawn = 0;
    renderer->triangles_drawn = 0;
    render(renderer, world, camera, CXB_RENDER_SEGMENTATION, 0);
    std::vector<int32_t> scene = renderer->segmentation;
    render(renderer, world, camera, CXB_RENDER_SEGMENTATION, object_id);
    const std::vector<int32_t> &alone = renderer->segmentation;
    int32_t width = renderer->width, height = renderer->height;
    int64_t visible = 0, in_view = 0;
    bool touches_border = false;
    std::set<int32_t> occluders;
    for (int32_t row = 0; row < height; ++row)
      for (int32_t column = 0; column < width; ++column) {
        size_t index = static_cast<size_t>(row) * width + column;
        if (scene[index] == object_id) ++visible;
        if (alone[index] != object_id) continue;
        ++in_view;
        if (row == 0 || column == 0 || row == height - 1 || column == width - 1) touches_border = true;
        if (scene[index] != object_id && scene[index] != 0) occluders.insert(scene[index]);
      }
    int64_t object_pixels = in_view;
    btVector3 centre;
    if ((touches_border || in_view == 0) && object_centre(world, object_id, &centre)) {
      render(renderer, world, looking_at(camera, centre), CXB_RENDER_SEGMENTATION, object_id);
      int64_t centred = std::count(renderer->segmentation.begin(), renderer->segmentation.end(),
                                   object_id);
      object_pixels = std::max(object_pixels, centred);
    }
    renderer->segmentation = scene;
    int32_t written = 0;
    for (int32_t occluder : occluders)
      if (written < capacity) out_occluders[written++] = occluder;
    out_visibility->visible_pixels = visible;
    out_visibility->object_pixels = object_pixels;
    out_visibility->occluder_count = static_cast<int32_t>(occluders.size());
    out_visibility->reserved = 0;
    return CXB_OK;
  });
}

}  // extern "C"
