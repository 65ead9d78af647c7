// The build without CUDA: there is no GPU volume, frames splat on the CPU (render/frame_maker.cpp).
#include "render/device_volume.h"

namespace gs::render {

std::unique_ptr<DeviceVolume> make_device_volume(const Simulation&, double, double, double) {
  return nullptr;
}

}  // namespace gs::render
