// The density and temperature volumes built by CUDA from a simulation's device state
// (Simulation::device_state), written into the renderer's GL texture through CUDA-GL interop.
#pragma once

#include <memory>

#include "core/simulation.h"
#include "render/device_volume.h"

namespace gs::render {

// `sim` must outlive the volume and keep its state on a CUDA device (device_state().on_device());
// h is the splat radius and spacing the rest lattice spacing, as in ParticlesView. A state without
// temperatures (heat off) glows at `uniform_temperature` [degC], as render/frame_maker.cpp gives the
// host path the body's temperature. Throws RunError when the state is not on a device.
std::unique_ptr<DeviceVolume> make_cuda_volume(const Simulation& sim, double support_radius,
                                               double spacing, double uniform_temperature);

}  // namespace gs::render
