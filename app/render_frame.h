// Turns simulation state (a live simulation or a dumped snapshot) into a rendered frame.
#pragma once

#include <memory>
#include <optional>

#include "core/error.h"
#include "core/simulation.h"
#include "io/scenario.h"
#include "render/device_volume.h"
#include "render/renderer.h"
#include "render/snapshot_particles.h"

namespace gs::app {

// Frames of a simulation whose state is on a CUDA device are splatted there, into the GL texture,
// when the GL context is the NVIDIA EGL device; otherwise from a snapshot on the host.
class FrameMaker {
 public:
  explicit FrameMaker(const Scenario& scenario);
  ~FrameMaker();
  render::Image render(const Simulation& sim);
  render::Image render(const Snapshot& snapshot);
  // Pipelined (FrameRenderer::submit): issues the frame of sim's state and returns the frame
  // submitted before it; finish() returns the last one. Same images as render().
  std::optional<render::Image> submit(const Simulation& sim);
  std::optional<render::Image> finish() { return renderer_.finish(); }
  const render::FrameRenderer& renderer() const { return renderer_; }
  // "cuda" when frames are splatted on the GPU, "cpu" otherwise (known after the first frame).
  const char* volume_path() const { return device_volume_ ? "cuda" : "cpu"; }

 private:
  // The GPU volume for sim's frames, or null: made on the first frame where it can be.
  render::DeviceVolume* device_volume(const Simulation& sim);
  // A failed GPU frame: rethrows, unless it is the first (no interop), which drops the GPU volume.
  void device_frame_failed(const RunError& error);
  render::ParticlesView host_view(const Snapshot& snapshot);

  const Scenario& scenario_;
  render::FrameRenderer renderer_;
  std::unique_ptr<render::DeviceVolume> device_volume_;
  bool device_volume_tried_ = false;
  long long device_frames_ = 0;
  render::SnapshotParticles particles_;  // float copies of the snapshot being drawn
};

}  // namespace gs::app
