// A volume built on the GPU from particles that already live there (the CUDA backend's state) and
// written straight into the renderer's 3D texture, so a frame copies nothing through the host but
// the rendered pixels. render/cuda/cuda_volume.h makes one; FrameRenderer::render draws it.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/simulation.h"
#include "render/splat_volume.h"
#include "render/volume_builder.h"

namespace gs::render {

class DeviceVolume {
 public:
  virtual ~DeviceVolume() = default;
  // Fits the grid to the particles, splats them and writes the texels into `texture`: the GL name
  // of an RG32F 3D texture of resolution^3 texels, which the grid fills from its (0, 0, 0) corner
  // (texels beyond the grid are zero). `texture_id` is unique to that texture in the process (the
  // texture is registered with CUDA once per id). The GL context must be current on this thread.
  // Texture 0: splat only (download_texels reads the result).
  // Gives the same grid, texels and active box as build_volume and active_box on the host, up to
  // float summation order. Throws RunError for a non-finite position, naming the particle.
  virtual void build(unsigned texture, long long texture_id, int resolution, float active_threshold,
                     VolumeGrid& grid, VoxelBox& active) = 0;
  // [ms] the last build's phases, in order: GPU time between CUDA events (read after build()
  // waited), then the host's wall time for each of its steps.
  virtual std::vector<std::pair<std::string, double>> last_phases() const = 0;
  // The last build's texels of the grid, laid out as Volume::texels (waits for the GPU): for
  // checks.
  virtual std::vector<float> download_texels() const = 0;
};

// The GPU volume of sim's frames, or null where there is none: the state is not on a CUDA device,
// or the build has no CUDA (render/cuda/cuda_volume.cu defines this with CUDA,
// render/no_device_volume.cpp without). `sim` must outlive the volume; h is the splat radius,
// spacing the rest lattice spacing and uniform_temperature what a state without temperatures glows
// at, as in ParticlesView. The GL context must be current.
std::unique_ptr<DeviceVolume> make_device_volume(const Simulation& sim, double support_radius,
                                                 double spacing, double uniform_temperature);

}  // namespace gs::render
