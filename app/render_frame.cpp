#include "app/render_frame.h"

#include <cstdio>

#include "core/error.h"
#ifdef GLASSSIM_HAVE_CUDA
#include "render/cuda/cuda_volume.h"
#endif

namespace gs::app {
namespace {

double support_radius(const Scenario& s) {
  return s.body.spacing * s.physics.smoothing_length_ratio;
}

}  // namespace

FrameMaker::FrameMaker(const Scenario& scenario)
    : scenario_(scenario), renderer_(scenario.render) {}

FrameMaker::~FrameMaker() = default;

render::DeviceVolume* FrameMaker::device_volume([[maybe_unused]] const Simulation& sim) {
#ifdef GLASSSIM_HAVE_CUDA
  if (!device_volume_tried_) {
    device_volume_tried_ = true;
    // CUDA-GL interop needs the GL context on the NVIDIA device itself.
    if (sim.device_state().on_device() && renderer_.gl_provider().rfind("egl device", 0) == 0)
      device_volume_ = render::make_cuda_volume(sim, support_radius(scenario_),
                                                scenario_.body.spacing, scenario_.body.temperature);
  }
#endif
  return device_volume_.get();
}

void FrameMaker::device_frame_failed(const RunError& error) {
  // A driver without interop fails on the first frame: say so once and splat on the host.
  if (device_frames_ > 0) throw error;
  std::fprintf(stderr, "glasssim: GPU volume unavailable (%s); splatting on the CPU\n",
               error.what());
  device_volume_.reset();
}

render::ParticlesView FrameMaker::host_view(const Snapshot& snapshot) {
  return particles_.view(snapshot, support_radius(scenario_), scenario_.body.spacing,
                         scenario_.body.temperature);
}

render::Image FrameMaker::render(const Simulation& sim) {
  if (render::DeviceVolume* volume = device_volume(sim)) {
    try {
      render::Image image = renderer_.render(
          *volume, render::camera_at(scenario_.camera, sim.time()), scenario_.camera,
          render::light_at(scenario_.light, sim.time()), scenario_.light);
      ++device_frames_;
      return image;
    } catch (const RunError& e) {
      device_frame_failed(e);
    }
  }
  return render(sim.snapshot());
}

render::Image FrameMaker::render(const Snapshot& snapshot) {
  return renderer_.render(host_view(snapshot), render::camera_at(scenario_.camera, snapshot.time),
                          scenario_.camera, render::light_at(scenario_.light, snapshot.time),
                          scenario_.light);
}

std::optional<render::Image> FrameMaker::submit(const Simulation& sim) {
  const double t = sim.time();
  if (render::DeviceVolume* volume = device_volume(sim)) {
    try {
      std::optional<render::Image> image =
          renderer_.submit(*volume, render::camera_at(scenario_.camera, t), scenario_.camera,
                           render::light_at(scenario_.light, t), scenario_.light);
      ++device_frames_;
      return image;
    } catch (const RunError& e) {
      device_frame_failed(e);
    }
  }
  const Snapshot snapshot = sim.snapshot();
  return renderer_.submit(host_view(snapshot), render::camera_at(scenario_.camera, snapshot.time),
                          scenario_.camera, render::light_at(scenario_.light, snapshot.time),
                          scenario_.light);
}

}  // namespace gs::app
