// The per-particle fields, declared once. ParticleView and HostParticles (core/particle_state.h),
// the device buffers (core/cuda/device_particles.h), the reorder of each step (core/step.h) and
// the snapshot and restart (core/state_io.cpp, hence the dump) are generated from this table, so a
// new field is one line here. Columns:
//   member   ParticleView member (one array of n values)
//   type     element type; Real is the working precision
//   unit     SI unit ("1": dimensionless or bits)
//   needs    which modules need it (FieldNeed): it is allocated only when they are on
//   dump     dataset name in the snapshot and dump ("": not dumped); consecutive rows with the
//            same name are its components (position = x, y, z)
//   restart  a resume needs it: load_snapshot restores it
//   carried  it outlives the step: the reorder moves it with its particle (the rest is rewritten
//            every step before it is read)
//   device   a device backend keeps it in device memory
//   what     what it holds
#pragma once

#include <cstdint>

namespace gs {

// Which modules need a field (particle_fields in core/step_params.h decides what is on).
enum class FieldNeed {
  kAlways,          // every simulation
  kTemperature,     // heat or temperature-dependent viscosity
  kViscosity,       // VFT viscosity
  kHeat,            // heat: the next temperature of the heat pass
  kSurfaceTension,  // surface tension morris2000: the colour field
  kSurfaceNormal,   // surface tension akinci2013: the normals
};

// clang-format off
#define GS_PARTICLE_FIELDS(X)                                                                      \
  /* member         type           unit      needs            dump           restart carried device what */ \
  X(x,                Real,          "m",      kAlways,         "position",    true,  true,  true, "position")            \
  X(y,                Real,          "m",      kAlways,         "position",    true,  true,  true, "position")            \
  X(z,                Real,          "m",      kAlways,         "position",    true,  true,  true, "position")            \
  X(vx,               Real,          "m/s",    kAlways,         "velocity",    true,  true,  true, "velocity")            \
  X(vy,               Real,          "m/s",    kAlways,         "velocity",    true,  true,  true, "velocity")            \
  X(vz,               Real,          "m/s",    kAlways,         "velocity",    true,  true,  true, "velocity")            \
  X(temperature,      Real,          "degC",   kTemperature,    "temperature", true,  true,  true, "temperature")         \
  X(density,          Real,          "kg/m^3", kAlways,         "density",     false, false, true, "SPH density (2.13)")  \
  X(pressure,         Real,          "Pa",     kAlways,         "pressure",    false, false, true, "WCSPH pressure (2.15)") \
  X(viscosity,        Real,          "Pa s",   kViscosity,      "viscosity",   false, false, true, "VFT viscosity after clamping") \
  X(color,            Real,          "1",      kSurfaceTension, "color",       false, false, true, "colour field C (2.21)") \
  X(normal_x,         Real,          "1",      kSurfaceNormal,  "normal",      false, false, true, "Akinci normal h sum_j V_j grad W") \
  X(normal_y,         Real,          "1",      kSurfaceNormal,  "normal",      false, false, true, "Akinci normal h sum_j V_j grad W") \
  X(normal_z,         Real,          "1",      kSurfaceNormal,  "normal",      false, false, true, "Akinci normal h sum_j V_j grad W") \
  X(flags,            std::uint32_t, "1",      kAlways,         "flags",       true,  true,  true, "flag:: bits")         \
  X(temperature_next, Real,          "degC",   kHeat,           "",            false, false, true, "next step's temperature") \
  X(ax,               Real,          "m/s^2",  kAlways,         "",            false, false, true, "acceleration accumulator") \
  X(ay,               Real,          "m/s^2",  kAlways,         "",            false, false, true, "acceleration accumulator") \
  X(az,               Real,          "m/s^2",  kAlways,         "",            false, false, true, "acceleration accumulator") \
  X(id,               std::int32_t,  "1",      kAlways,         "",            false, true,  true, "index in the initial lattice")
// clang-format on

// One row of the table, for code that iterates it.
struct FieldInfo {
  const char* name;  // member and array name
  const char* type;  // "Real", "std::uint32_t", ...
  const char* unit;
  FieldNeed need;
  const char* dump;  // "" when not dumped
  bool restart, carried, device;
  const char* what;
};

#define GS_FIELD_INFO(member, type, unit, need, dump, restart, carried, device, what) \
  FieldInfo{#member, #type, unit, FieldNeed::need, dump, restart, carried, device, what},
inline constexpr FieldInfo kParticleFields[] = {GS_PARTICLE_FIELDS(GS_FIELD_INFO)};
#undef GS_FIELD_INFO
inline constexpr int kParticleFieldCount = sizeof(kParticleFields) / sizeof(kParticleFields[0]);

// Components of a dump name: the table rows that carry it.
constexpr int dump_components(const char* dump) {
  auto same = [](const char* a, const char* b) {
    while (*a != '\0' && *a == *b) ++a, ++b;
    return *a == *b;
  };
  int c = 0;
  for (const FieldInfo& f : kParticleFields) c += same(f.dump, dump) ? 1 : 0;
  return c;
}

}  // namespace gs
