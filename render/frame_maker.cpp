#include "render/frame_maker.h"

#include <cstdio>

namespace gs::render {

FrameMaker::FrameMaker(const SimulationSetup& setup, const RenderSpec& render,
                       const CameraSpec& camera, const LightSpec& light)
    : support_radius_(support_radius(setup)),
      spacing_(setup.body.spacing),
      uniform_temperature_(setup.body.temperature),
      camera_(camera),
      light_(light),
      renderer_(render) {}

FrameMaker::~FrameMaker() = default;

DeviceVolume* FrameMaker::device_volume(const Simulation& sim) {
  if (!device_volume_tried_) {
    device_volume_tried_ = true;
    // CUDA-GL interop needs the GL context on the NVIDIA device itself.
    if (renderer_.gl_provider().rfind("egl device", 0) == 0)
      device_volume_ = make_device_volume(sim, support_radius_, spacing_, uniform_temperature_);
  }
  return device_volume_.get();
}

void FrameMaker::device_frame_failed(const RunError& error) {
  // A driver without interop fails on the first frame: say so once and splat on the host.
  if (device_frames_ > 0) throw error;
  std::fprintf(stderr, "glasssim: GPU volume unavailable (%s); splatting on the CPU\n",
               error.what());
  device_volume_.reset();
}

ParticlesView FrameMaker::host_view(const Snapshot& snapshot) {
  return particles_.view(snapshot, support_radius_, spacing_, uniform_temperature_);
}

Image FrameMaker::render(const Simulation& sim) {
  if (DeviceVolume* volume = device_volume(sim)) {
    try {
      Image image = renderer_.render(*volume, camera_at(camera_, sim.time()), camera_,
                                     light_at(light_, sim.time()), light_);
      ++device_frames_;
      return image;
    } catch (const RunError& e) {
      device_frame_failed(e);
    }
  }
  return render(sim.snapshot());
}

Image FrameMaker::render(const Snapshot& snapshot) {
  return renderer_.render(host_view(snapshot), camera_at(camera_, snapshot.time), camera_,
                          light_at(light_, snapshot.time), light_);
}

std::optional<Image> FrameMaker::submit(const Simulation& sim) {
  const double t = sim.time();
  if (DeviceVolume* volume = device_volume(sim)) {
    try {
      std::optional<Image> image =
          renderer_.submit(*volume, camera_at(camera_, t), camera_, light_at(light_, t), light_);
      ++device_frames_;
      return image;
    } catch (const RunError& e) {
      device_frame_failed(e);
    }
  }
  const Snapshot snapshot = sim.snapshot();
  return renderer_.submit(host_view(snapshot), camera_at(camera_, snapshot.time), camera_,
                          light_at(light_, snapshot.time), light_);
}

}  // namespace gs::render
