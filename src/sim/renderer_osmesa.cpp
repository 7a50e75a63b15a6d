// The OSMesa backend: software OpenGL in memory, no display needed.
//
// libOSMesa is opened at run time (dlopen, RTLD_GLOBAL so that MuJoCo's GL
// loader finds OSMesaGetProcAddress), not linked: a machine without it still
// runs everything but rendering, and rendering says what is missing.
// BINPICK_OSMESA_LIBRARY overrides the library file.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "binpick/sim/renderer.hpp"

namespace binpick::sim {

const char* to_string(RenderBackend backend) {
  switch (backend) {
    case RenderBackend::kOsmesa: return "osmesa";
  }
  return "?";
}

CameraModel camera_model(const mjModel* model, const mjData* data, int camera_id, int width, int height) {
  CameraModel camera;
  const double fovy = model->cam_fovy[camera_id] * M_PI / 180.0;
  const double f = 0.5 * height / std::tan(0.5 * fovy);
  camera.intrinsics = Intrinsics{f, f, 0.5 * width - 0.5, 0.5 * height - 0.5, width, height};
  // MuJoCo cameras look along -z with y up; OpenCV's look along +z with y down.
  Eigen::Matrix3d R_world_mj;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_world_mj(r, c) = data->cam_xmat[9 * camera_id + 3 * r + c];
  camera.X_world_camera.linear() = R_world_mj * Eigen::Vector3d(1, -1, -1).asDiagonal();
  camera.X_world_camera.translation() = Eigen::Vector3d(data->cam_xpos + 3 * camera_id);
  return camera;
}

namespace {

// The OSMesa entry points binpick uses, resolved once per renderer.
struct OsmesaApi {
  decltype(&OSMesaCreateContextAttribs) create = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaGetProcAddress) proc_address = nullptr;
  const GLubyte* (*get_string)(GLenum) = nullptr;
  GLenum (*get_error)() = nullptr;
};

OsmesaApi load_osmesa() {
  const char* override_path = std::getenv("BINPICK_OSMESA_LIBRARY");
  const std::string library = override_path && *override_path ? override_path : "libOSMesa.so.8";
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle) {
    throw RenderError("osmesa: OSMesa is not available (" + library + ": " + dlerror() +
                      "); install libosmesa6 (tools/install_deps.sh does)");
  }
  OsmesaApi api;
  api.create = reinterpret_cast<decltype(api.create)>(dlsym(handle, "OSMesaCreateContextAttribs"));
  api.make_current = reinterpret_cast<decltype(api.make_current)>(dlsym(handle, "OSMesaMakeCurrent"));
  api.destroy = reinterpret_cast<decltype(api.destroy)>(dlsym(handle, "OSMesaDestroyContext"));
  api.proc_address = reinterpret_cast<decltype(api.proc_address)>(dlsym(handle, "OSMesaGetProcAddress"));
  if (!api.create || !api.make_current || !api.destroy || !api.proc_address) {
    throw RenderError("osmesa: " + library + " lacks the OSMesa entry points");
  }
  api.get_string = reinterpret_cast<decltype(api.get_string)>(api.proc_address("glGetString"));
  api.get_error = reinterpret_cast<decltype(api.get_error)>(api.proc_address("glGetError"));
  if (!api.get_string || !api.get_error) throw RenderError("osmesa: " + library + " lacks OpenGL entry points");
  return api;
}

// MuJoCo's renderer keeps per-model GPU state (mjrContext) and per-model
// scene buffers; both are rebuilt when the model changes.
class OsmesaRenderer final : public Renderer {
 public:
  OsmesaRenderer(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
      throw RenderError("osmesa: image size must be in [1, 8192] x [1, 8192]");
    }
    gl_api_ = load_osmesa();
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                              OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    context_ = gl_api_.create(attributes, nullptr);
    if (!context_) {
      throw RenderError(
          "osmesa: no OpenGL context could be made (is libosmesa6 installed? tools/install_deps.sh "
          "installs it)");
    }
    colour_buffer_.resize(static_cast<std::size_t>(width) * height * 4);
    make_current();
    const auto* renderer = reinterpret_cast<const char*>(gl_api_.get_string(GL_RENDERER));
    description_ = std::string("osmesa: ") + (renderer ? renderer : "unknown renderer");
    mjv_defaultScene(&scene_);
    mjv_defaultOption(&option_);
    mjr_defaultContext(&gl_);
  }

  ~OsmesaRenderer() override {
    make_current();
    if (model_) {
      mjr_freeContext(&gl_);
      mjv_freeScene(&scene_);
    }
    gl_api_.destroy(context_);
  }

  std::string description() const override { return description_; }
  int width() const override { return width_; }
  int height() const override { return height_; }

  Frame render(const mjModel* model, const mjData* data, int camera_id,
               const RenderRequest& request) override {
    if (camera_id < 0 || camera_id >= model->ncam) throw RenderError("osmesa: no camera " + std::to_string(camera_id));
    make_current();
    // Only colour images draw shadows (below).
    prepare(model, request.rgb);
    mjvCamera camera;
    mjv_defaultCamera(&camera);
    camera.type = mjCAMERA_FIXED;
    camera.fixedcamid = camera_id;
    // mjv_updateScene takes a non-const mjData but only reads it here.
    auto* d = const_cast<mjData*>(data);
    const mjrRect viewport{0, 0, width_, height_};
    Frame frame;

    if (request.depth || request.rgb) {
      const bool plain = !request.rgb;  // depth alone: no lighting effects
      if (plain) set_flags({mjRND_CULL_FACE});
      else set_flags({mjRND_CULL_FACE, mjRND_SHADOW, mjRND_SKYBOX});
      mjv_updateScene(model, d, &option_, nullptr, &camera, mjCAT_ALL, &scene_);
      if (plain) {
        // Depth needs no shading: no lights, no textures (software
        // rasterisation pays for every fragment lit and textured).
        scene_.nlight = 0;
        for (int g = 0; g < scene_.ngeom; ++g) scene_.geoms[g].texid = -1;
      }
      mjr_render(viewport, &scene_, &gl_);
      // The read-back buffers are kept between frames: fresh megabyte-sized
      // allocations cost more in page faults than the rendering itself.
      depth_buffer_.resize(request.depth ? pixels() : 0);
      rgb_buffer_.resize(request.rgb ? 3 * pixels() : 0);
      mjr_readPixels(request.rgb ? rgb_buffer_.data() : nullptr, request.depth ? depth_buffer_.data() : nullptr,
                     viewport, &gl_);
      check_gl("render");
      if (request.depth) frame.depth = to_metric_depth(model, depth_buffer_);
      if (request.rgb) {
        cv::Mat3b rgb(height_, width_, reinterpret_cast<cv::Vec3b*>(rgb_buffer_.data()));
        cv::Mat3b flipped;
        cv::flip(rgb, flipped, 0);  // OpenGL rows run bottom-up
        cv::cvtColor(flipped, frame.rgb, cv::COLOR_RGB2BGR);
      }
    }

    if (request.segmentation) {
      // Each geom drawn in colour segid + 1; segid indexes scene_.geoms.
      set_flags({mjRND_CULL_FACE, mjRND_SEGMENT, mjRND_IDCOLOR});
      mjv_updateScene(model, d, &option_, nullptr, &camera, mjCAT_ALL, &scene_);
      mjr_render(viewport, &scene_, &gl_);
      std::vector<std::uint8_t>& ids = rgb_buffer_;
      ids.resize(3 * pixels());
      mjr_readPixels(ids.data(), nullptr, viewport, &gl_);
      check_gl("segmentation");
      frame.segmentation = cv::Mat1i(height_, width_, -1);
      for (int r = 0; r < height_; ++r) {
        const std::uint8_t* row = ids.data() + 3 * static_cast<std::size_t>(height_ - 1 - r) * width_;
        for (int c = 0; c < width_; ++c) {
          const int segid = row[3 * c] + 256 * row[3 * c + 1] + 65536 * row[3 * c + 2] - 1;
          if (segid < 0 || segid >= scene_.ngeom) continue;
          const mjvGeom& g = scene_.geoms[segid];
          if (g.objtype == mjOBJ_GEOM && g.objid >= 0) frame.segmentation(r, c) = model->geom_bodyid[g.objid];
        }
      }
    }
    return frame;
  }

 private:
  std::size_t pixels() const { return static_cast<std::size_t>(width_) * height_; }

  // Every rendering flag, each render: these on, the rest off. A flag left
  // as the last render set it leaked from one image into the next (a
  // segmentation without back-face culling left the next depth frame
  // without it). The same faces are culled in depth, colour and
  // segmentation, so the three see the same surfaces.
  void set_flags(std::initializer_list<int> on) {
    for (int flag = 0; flag < mjNRNDFLAG; ++flag) scene_.flags[flag] = 0;
    for (const int flag : on) scene_.flags[flag] = 1;
  }

  void make_current() {
    if (!gl_api_.make_current(context_, colour_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw RenderError("osmesa: cannot make the OpenGL context current");
    }
  }

  // The GPU state is made without the shadow map until an image needs
  // shadows: the model's 4096 x 4096 map is a 64 MB buffer that llvmpipe
  // clears, 150 of the 215 ms of a new renderer's first depth frame.
  void prepare(const mjModel* model, bool shadows) {
    if (model == model_ && (has_shadows_ || !shadows)) return;
    if (model_) {
      mjr_freeContext(&gl_);
      mjv_freeScene(&scene_);
      model_ = nullptr;
    }
    // The offscreen buffer must hold the image: MuJoCo sizes it from the
    // model's <global offwidth offheight>.
    if (model->vis.global.offwidth < width_ || model->vis.global.offheight < height_) {
      throw RenderError("osmesa: the model's offscreen buffer (<visual><global offwidth offheight>) is " +
                        std::to_string(model->vis.global.offwidth) + " x " +
                        std::to_string(model->vis.global.offheight) + ", smaller than the " +
                        std::to_string(width_) + " x " + std::to_string(height_) + " image");
    }
    mjv_makeScene(model, &scene_, 10000);
    // A shallow copy of the model's struct (its arrays shared, nothing
    // written) tells mjr_makeContext the shadow map's size.
    mjModel sized = *model;
    if (!shadows) sized.vis.quality.shadowsize = 0;
    mjr_makeContext(&sized, &gl_, mjFONTSCALE_100);
    has_shadows_ = shadows;
    mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
    if (gl_.currentBuffer != mjFB_OFFSCREEN) throw RenderError("osmesa: no offscreen framebuffer");
    model_ = model;
  }

  // Depth along the optical axis from the OpenGL buffer d in [0, 1]:
  // z = n f / (f - d (f - n)) = A / (B - d) with A = n f / (f - n) and
  // B = f / (f - n), n and f the model's znear and zfar scaled by its extent.
  // Far-plane pixels (nothing seen) become 0. Single precision is ample
  // (1e-7 relative) and lets the loop vectorise.
  DepthImage to_metric_depth(const mjModel* model, const std::vector<float>& buffer) {
    const double extent = model->stat.extent;
    const double n = model->vis.map.znear * extent;
    const double f = model->vis.map.zfar * extent;
    const auto A = static_cast<float>(n * f / (f - n));
    const auto B = static_cast<float>(f / (f - n));
    // The previous frame's image is reused when nobody holds it any more:
    // a fresh megabyte costs page faults every frame.
    if (depth_out_.empty() || depth_out_.u == nullptr || depth_out_.u->refcount != 1) {
      depth_out_ = DepthImage(height_, width_);
    }
    DepthImage& depth = depth_out_;
    for (int r = 0; r < height_; ++r) {
      const float* in = buffer.data() + static_cast<std::size_t>(height_ - 1 - r) * width_;  // bottom-up
      float* out = depth[r];
      for (int c = 0; c < width_; ++c) out[c] = in[c] >= 1.0f ? 0.0f : A / (B - in[c]);
    }
    return depth;
  }

  void check_gl(const char* what) const {
    const GLenum error = gl_api_.get_error();
    if (error != GL_NO_ERROR) {
      throw RenderError(std::string("osmesa: OpenGL error ") + std::to_string(error) + " during " + what);
    }
  }

  int width_;
  int height_;
  OsmesaApi gl_api_;
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> colour_buffer_;
  std::vector<float> depth_buffer_;
  DepthImage depth_out_;
  std::vector<std::uint8_t> rgb_buffer_;
  std::string description_;
  const mjModel* model_ = nullptr;
  bool has_shadows_ = false;  ///< gl_ holds the model's shadow map
  mjvScene scene_{};
  mjvOption option_{};
  mjrContext gl_{};
};

}  // namespace

std::unique_ptr<Renderer> make_renderer(RenderBackend backend, int width, int height) {
  switch (backend) {
    case RenderBackend::kOsmesa: return std::make_unique<OsmesaRenderer>(width, height);
  }
  throw RenderError("unknown render backend");
}

}  // namespace binpick::sim
