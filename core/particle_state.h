// Particle state as structure of arrays. ParticleView is the non-owning view that per-particle
// functions take by value (host and device); HostParticles owns the arrays on the host and
// allocates only the fields the enabled modules need ("model only what the scene requires").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/gs_hd.h"

namespace gs {

// Per-particle flag bits (ParticleView::flags).
namespace flag {
inline constexpr std::uint32_t kFixed = 1u << 0;     // held by the holder: never moves
inline constexpr std::uint32_t kFrozen = 1u << 1;    // VFT viscosity above freeze: rigid this step
inline constexpr std::uint32_t kSurface = 1u << 2;   // rho <= surface_density_ratio * rho0
inline constexpr std::uint32_t kGripped = 1u << 3;   // held by tweezers `tool_of(flags)`
inline constexpr std::uint32_t kAdjacent = 1u << 4;  // in a tweezers' attraction band
inline constexpr std::uint32_t kClamped = 1u << 5;   // VFT viscosity clamped to [min, max]
inline constexpr int kToolShift = 8;                 // bits 8-9: index of the gripping tweezers
inline constexpr std::uint32_t kToolMask = 3u << kToolShift;
}  // namespace flag

GS_HD GS_INLINE int tool_of(std::uint32_t flags) {
  return static_cast<int>((flags & flag::kToolMask) >> flag::kToolShift);
}

// Which optional fields exist. Position, velocity, density, pressure, acceleration, flags and id
// always exist.
struct ParticleFields {
  bool temperature = false;  // heat or temperature-dependent viscosity
  bool viscosity = false;    // VFT viscosity
  bool color = false;        // surface tension colour field
};

template <typename Real>
struct ParticleView {
  int n = 0;                         // particle count
  Real* x = nullptr;                 // [m] (n) position
  Real* y = nullptr;                 // [m] (n)
  Real* z = nullptr;                 // [m] (n)
  Real* vx = nullptr;                // [m/s] (n) velocity
  Real* vy = nullptr;                // [m/s] (n)
  Real* vz = nullptr;                // [m/s] (n)
  Real* density = nullptr;           // [kg/m^3] (n)
  Real* pressure = nullptr;          // [Pa] (n)
  Real* viscosity = nullptr;         // [Pa s] (n) after clamping; null without viscosity
  Real* temperature = nullptr;       // [degC] (n); null without heat and viscosity
  Real* temperature_next = nullptr;  // [degC] (n) next step's temperature; null without heat
  Real* color = nullptr;             // [-] (n) colour field C (2.21); null without surface tension
  Real* ax = nullptr;                // [m/s^2] (n) acceleration accumulator
  Real* ay = nullptr;                // [m/s^2] (n)
  Real* az = nullptr;                // [m/s^2] (n)
  std::uint32_t* flags = nullptr;    // [-] (n) flag:: bits
  std::int32_t* id = nullptr;        // [-] (n) index in the initial lattice
};

// Host-owned arrays; unused optional fields stay empty and their view pointers null.
template <typename Real>
class HostParticles {
 public:
  HostParticles() = default;
  HostParticles(int n, ParticleFields fields, bool heat);

  ParticleView<Real> view();
  int count() const { return n_; }
  // Names of the allocated arrays, e.g. {"x", ..., "temperature"}, for tests and reports.
  std::vector<std::string> allocated() const;

 private:
  int n_ = 0;
  std::vector<Real> x_, y_, z_, vx_, vy_, vz_, density_, pressure_, viscosity_, temperature_,
      temperature_next_, color_, ax_, ay_, az_;
  std::vector<std::uint32_t> flags_;
  std::vector<std::int32_t> id_;
};

}  // namespace gs
