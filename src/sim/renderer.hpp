#pragma once
// Off-screen rendering of the cell's cameras with EGL on Mesa's surfaceless platform: no
// display, no X server, works in CI. Private to sim/.

#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <vector>

namespace bimanip::sim {

class Renderer {
 public:
  // Creates the EGL context and MuJoCo's GPU resources; throws std::runtime_error naming the
  // EGL call that failed.
  Renderer(const mjModel* m, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders camera `camera_id` into 8-bit RGB, top row first, at the size given at construction.
  void render(const mjModel* m, mjData* d, int camera_id, std::vector<std::uint8_t>& rgb);
  // The same at width x height, at most the off-screen buffer's size (the constructor's),
  // `caption` written in the top left corner; throws std::invalid_argument naming both sizes if
  // larger.
  void render(const mjModel* m, mjData* d, int camera_id, int width, int height,
              std::vector<std::uint8_t>& rgb, const std::string& caption = {});

 private:
  void make_current() const;

  void* display_ = nullptr;
  void* context_ = nullptr;
  int width_, height_;
  mjvScene scene_{};
  mjvOption option_{};
  mjrContext gpu_{};
  std::vector<std::uint8_t> flipped_;
};

}  // namespace bimanip::sim
