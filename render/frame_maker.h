// Turns simulation state (a live simulation or a dumped snapshot) into rendered frames, and picks
// where the volume is splatted: on the GPU, straight into the GL texture, when the state lives on
// a CUDA device and the GL context is the NVIDIA EGL device; otherwise on the CPU from a snapshot.
#pragma once

#include <memory>
#include <optional>

#include "core/error.h"
#include "core/render_spec.h"
#include "core/simulation.h"
#include "render/device_volume.h"
#include "render/renderer.h"
#include "render/snapshot_particles.h"

namespace gs::render {

class FrameMaker {
 public:
  // The setup gives the splat radius h, the rest spacing and the temperature of a body without
  // heat; render, camera and light how frames look.
  FrameMaker(const SimulationSetup& setup, const RenderSpec& render, const CameraSpec& camera,
             const LightSpec& light);
  ~FrameMaker();
  Image render(const Simulation& sim);
  Image render(const Snapshot& snapshot);
  // Pipelined (FrameRenderer::submit): issues the frame of sim's state and returns the frame
  // submitted before it; finish() returns the last one. Same images as render().
  std::optional<Image> submit(const Simulation& sim);
  std::optional<Image> finish() { return renderer_.finish(); }
  const FrameRenderer& renderer() const { return renderer_; }
  // "cuda" when frames are splatted on the GPU, "cpu" otherwise (known after the first frame).
  const char* volume_path() const { return device_volume_ ? "cuda" : "cpu"; }

 private:
  // The GPU volume for sim's frames, or null: made on the first frame where it can be.
  DeviceVolume* device_volume(const Simulation& sim);
  // A failed GPU frame: rethrows, unless it is the first (no interop), which drops the GPU volume.
  void device_frame_failed(const RunError& error);
  ParticlesView host_view(const Snapshot& snapshot);

  double support_radius_;       // [m] h, the splat radius
  double spacing_;              // [m] rest lattice spacing
  double uniform_temperature_;  // [degC] what a state without temperatures glows at
  CameraSpec camera_;
  LightSpec light_;
  FrameRenderer renderer_;
  std::unique_ptr<DeviceVolume> device_volume_;
  bool device_volume_tried_ = false;
  long long device_frames_ = 0;
  SnapshotParticles particles_;  // float copies of the snapshot being drawn
};

}  // namespace gs::render
