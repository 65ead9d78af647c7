// Particle state as structure of arrays, generated from the field table (core/particle_fields.h).
// ParticleView is the non-owning view that per-particle functions take by value (host and
// device); HostParticles owns the arrays on the host and allocates only the fields the enabled
// modules need ("model only what the scene requires").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/gs_hd.h"
#include "core/particle_fields.h"

namespace gs {

// Per-particle flag bits (ParticleView::flags).
namespace flag {
inline constexpr std::uint32_t kFixed = 1u << 0;     // held by the holder: never moves
inline constexpr std::uint32_t kFrozen = 1u << 1;    // VFT viscosity above freeze: rigid this step
inline constexpr std::uint32_t kSurface = 1u << 2;   // touches air (core/surface_particles.h)
inline constexpr std::uint32_t kGripped = 1u << 3;   // held by tweezers `tool_of(flags)`
inline constexpr std::uint32_t kAdjacent = 1u << 4;  // in a tweezers' attraction band
inline constexpr std::uint32_t kClamped = 1u << 5;   // VFT viscosity clamped to [min, max]
inline constexpr int kToolShift = 8;                 // bits 8-9: index of the gripping tweezers
inline constexpr std::uint32_t kToolMask = 3u << kToolShift;
inline constexpr int kMaterialShift = 10;  // bits 10-11: index of the particle's material
inline constexpr std::uint32_t kMaterialMask = 3u << kMaterialShift;
}  // namespace flag

// [-] distinct materials a setup may hold (flag::kMaterialMask).
inline constexpr int kMaxMaterials = 4;

GS_HD GS_INLINE int tool_of(std::uint32_t flags) {
  return static_cast<int>((flags & flag::kToolMask) >> flag::kToolShift);
}
GS_HD GS_INLINE int material_of(std::uint32_t flags) {
  return static_cast<int>((flags & flag::kMaterialMask) >> flag::kMaterialShift);
}
inline constexpr std::uint32_t material_bits(int material) {
  return static_cast<std::uint32_t>(material) << flag::kMaterialShift;
}

// Which optional fields exist. Position, velocity, density, pressure, acceleration, flags and id
// always exist.
struct ParticleFields {
  bool temperature = false;  // heat or temperature-dependent viscosity
  bool viscosity = false;    // VFT viscosity
  bool color = false;        // surface tension colour field (morris2000)
  bool normal = false;       // surface normals (akinci2013)
};

// Whether a field of the table (core/particle_fields.h) is allocated for these modules.
GS_HD GS_INLINE constexpr bool field_present(FieldNeed need, ParticleFields fields, bool heat) {
  switch (need) {
    case FieldNeed::kAlways:
      return true;
    case FieldNeed::kTemperature:
      return fields.temperature;
    case FieldNeed::kViscosity:
      return fields.viscosity;
    case FieldNeed::kHeat:
      return fields.temperature && heat;
    case FieldNeed::kSurfaceTension:
      return fields.color;
    case FieldNeed::kSurfaceNormal:
      return fields.normal;
  }
  return false;
}

// One pointer per field of the table, (n) values each; null where the field is not allocated.
template <typename Real>
struct ParticleView {
  int n = 0;  // particle count
#define GS_VIEW_MEMBER(member, type, ...) type* member = nullptr;
  GS_PARTICLE_FIELDS(GS_VIEW_MEMBER)
#undef GS_VIEW_MEMBER
};

// fn(info, pointer) for every field of the table, in table order; the pointer by reference for a
// non-const view.
template <typename Real, typename Fn>
void for_each_field(ParticleView<Real>& v, Fn&& fn) {
#define GS_VISIT(member, type, unit, need, dump, restart, carried, device, what)             \
  fn(FieldInfo{#member, #type, unit, FieldNeed::need, dump, restart, carried, device, what}, \
     v.member);
  GS_PARTICLE_FIELDS(GS_VISIT)
#undef GS_VISIT
}
template <typename Real, typename Fn>
void for_each_field(const ParticleView<Real>& v, Fn&& fn) {
  ParticleView<Real> copy = v;
  for_each_field(copy, [&](const FieldInfo& f, auto* a) { fn(f, a); });
}
// fn(info, a_field, b_field) for every field of two views.
template <typename Real, typename Fn>
void for_each_field(const ParticleView<Real>& a, const ParticleView<Real>& b, Fn&& fn) {
#define GS_VISIT2(member, type, unit, need, dump, restart, carried, device, what)            \
  fn(FieldInfo{#member, #type, unit, FieldNeed::need, dump, restart, carried, device, what}, \
     a.member, b.member);
  GS_PARTICLE_FIELDS(GS_VISIT2)
#undef GS_VISIT2
}

// The reorder of a step: particle i of src goes to slot k of dst, with every carried field it has.
template <typename Real>
GS_HD GS_INLINE void move_carried_fields(const ParticleView<Real>& dst,
                                         const ParticleView<Real>& src, int k, int i) {
#define GS_MOVE(member, type, unit, need, dump, restart, carried, device, what)             \
  if constexpr (carried) {                                                                  \
    if (FieldNeed::need == FieldNeed::kAlways || src.member) dst.member[k] = src.member[i]; \
  }
  GS_PARTICLE_FIELDS(GS_MOVE)
#undef GS_MOVE
}

// Host-owned arrays; unused optional fields stay empty and their view pointers null.
template <typename Real>
class HostParticles {
 public:
  HostParticles() = default;
  HostParticles(int n, ParticleFields fields, bool heat);

  ParticleView<Real> view();
  int count() const { return n_; }
  // Names of the allocated arrays in table order, e.g. {"x", ..., "id"}, for tests and reports.
  std::vector<std::string> allocated() const;

 private:
  int n_ = 0;
#define GS_HOST_MEMBER(member, type, ...) std::vector<type> member##_;
  GS_PARTICLE_FIELDS(GS_HOST_MEMBER)
#undef GS_HOST_MEMBER
};

}  // namespace gs
