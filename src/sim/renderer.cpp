#include "sim/renderer.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace bimanip::sim {
namespace {

[[noreturn]] void egl_fail(const char* what) {
  throw std::runtime_error(std::string("headless rendering: ") + what + " failed (EGL error 0x" +
                           [] {
                             char buf[16];
                             std::snprintf(buf, sizeof buf, "%x", eglGetError());
                             return std::string(buf);
                           }() +
                           "); is Mesa's EGL installed (libegl-mesa0 libgl1-mesa-dri)?");
}

EGLDisplay surfaceless_display() {
  static EGLDisplay display = [] {
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_display == nullptr) egl_fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
    EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY) egl_fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
    EGLint major = 0, minor = 0;
    if (eglInitialize(d, &major, &minor) != EGL_TRUE) egl_fail("eglInitialize");
    return d;
  }();
  return display;
}

}  // namespace

Renderer::Renderer(const mjModel* m, int width, int height) : width_(width), height_(height) {
  EGLDisplay display = surfaceless_display();
  const EGLint config_attribs[] = {EGL_RED_SIZE,
                                   8,
                                   EGL_GREEN_SIZE,
                                   8,
                                   EGL_BLUE_SIZE,
                                   8,
                                   EGL_DEPTH_SIZE,
                                   24,
                                   EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT,
                                   EGL_SURFACE_TYPE,
                                   EGL_PBUFFER_BIT,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(display, config_attribs, &config, 1, &count) != EGL_TRUE || count < 1) {
    egl_fail("eglChooseConfig");
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) egl_fail("eglBindAPI(EGL_OPENGL_API)");
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) egl_fail("eglCreateContext");
  display_ = display;
  context_ = context;
  make_current();
  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, 2000);
  mjr_defaultContext(&gpu_);
  mjr_makeContext(m, &gpu_, mjFONTSCALE_50);
  mjr_setBuffer(mjFB_OFFSCREEN, &gpu_);
  if (gpu_.offWidth < width || gpu_.offHeight < height) {
    throw std::runtime_error("headless rendering: off-screen buffer smaller than the image");
  }
}

Renderer::~Renderer() {
  // No throwing here: if the context cannot be made current, the GPU resources die with it.
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE)
    mjr_freeContext(&gpu_);
  mjv_freeScene(&scene_);
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
}

void Renderer::make_current() const {
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
    egl_fail("eglMakeCurrent (surfaceless)");
  }
}

void Renderer::render(const mjModel* m, mjData* d, int camera_id, std::vector<std::uint8_t>& rgb) {
  render(m, d, camera_id, width_, height_, rgb);
}

void Renderer::render(const mjModel* m, mjData* d, int camera_id, int width, int height,
                      std::vector<std::uint8_t>& rgb, const std::string& caption) {
  if (width < 1 || height < 1 || width > gpu_.offWidth || height > gpu_.offHeight) {
    throw std::invalid_argument("headless rendering: " + std::to_string(width) + "x" +
                                std::to_string(height) + " does not fit the " +
                                std::to_string(gpu_.offWidth) + "x" +
                                std::to_string(gpu_.offHeight) + " off-screen buffer");
  }
  make_current();
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = camera_id;
  mjv_updateScene(m, d, &option_, nullptr, &camera, mjCAT_ALL, &scene_);
  const mjrRect viewport{0, 0, width, height};
  mjr_setBuffer(mjFB_OFFSCREEN, &gpu_);
  mjr_render(viewport, &scene_, &gpu_);
  if (!caption.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, caption.c_str(), nullptr, &gpu_);
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  flipped_.resize(row * height);
  mjr_readPixels(flipped_.data(), nullptr, viewport, &gpu_);
  rgb.resize(flipped_.size());
  for (int y = 0; y < height; ++y) {  // OpenGL's first row is the bottom one
    std::memcpy(rgb.data() + y * row, flipped_.data() + (height - 1 - y) * row, row);
  }
}

}  // namespace bimanip::sim
