// Particle arrays in device memory, allocated with exactly the fields HostParticles allocates for
// the same setup, and copies between a device view and a host view field by field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/cuda/device_buffer.h"
#include "core/particle_state.h"

namespace gs::cuda {

// Calls fn(a_field, b_field) for every array of two views with the same fields.
template <typename Real, typename Fn>
void for_each_field(const ParticleView<Real>& a, const ParticleView<Real>& b, Fn fn) {
  fn(a.x, b.x);
  fn(a.y, b.y);
  fn(a.z, b.z);
  fn(a.vx, b.vx);
  fn(a.vy, b.vy);
  fn(a.vz, b.vz);
  fn(a.density, b.density);
  fn(a.pressure, b.pressure);
  fn(a.viscosity, b.viscosity);
  fn(a.temperature, b.temperature);
  fn(a.temperature_next, b.temperature_next);
  fn(a.color, b.color);
  fn(a.ax, b.ax);
  fn(a.ay, b.ay);
  fn(a.az, b.az);
  fn(a.flags, b.flags);
  fn(a.id, b.id);
}

// Copies every field both views have (null in either: skipped), n elements each.
template <typename Real>
void copy_fields(const ParticleView<Real>& dst, const ParticleView<Real>& src, cudaMemcpyKind kind,
                 cudaStream_t stream) {
  const std::size_t n = static_cast<std::size_t>(src.n);
  for_each_field(dst, src, [&](auto* to, auto* from) {
    if (to != nullptr && from != nullptr)
      GS_CUDA_CHECK(cudaMemcpyAsync(to, from, n * sizeof(*from), kind, stream));
  });
}

template <typename Real>
class DeviceParticles {
 public:
  DeviceParticles(int n, ParticleFields fields, bool heat) : n_(n) {
    const std::size_t size = static_cast<std::size_t>(n);
    HostParticles<Real> shape(1, fields, heat);  // one particle: just the field set
    for (const auto& name : shape.allocated()) {
      if (name == "flags")
        flags_ = DeviceBuffer<std::uint32_t>(size);
      else if (name == "id")
        id_ = DeviceBuffer<std::int32_t>(size);
      else
        real_.emplace_back(name, DeviceBuffer<Real>(size));
    }
  }

  // Device memory for n particles with these fields.
  static std::size_t bytes(int n, ParticleFields fields, bool heat) {
    const std::size_t reals = HostParticles<Real>(1, fields, heat).allocated().size() - 2;
    return static_cast<std::size_t>(n) *
           (reals * sizeof(Real) + sizeof(std::uint32_t) + sizeof(std::int32_t));
  }

  ParticleView<Real> view() const {
    ParticleView<Real> v;
    v.n = n_;
    v.x = find("x");
    v.y = find("y");
    v.z = find("z");
    v.vx = find("vx");
    v.vy = find("vy");
    v.vz = find("vz");
    v.density = find("density");
    v.pressure = find("pressure");
    v.viscosity = find("viscosity");
    v.temperature = find("temperature");
    v.temperature_next = find("temperature_next");
    v.color = find("color");
    v.ax = find("ax");
    v.ay = find("ay");
    v.az = find("az");
    v.flags = flags_.data();
    v.id = id_.data();
    return v;
  }

 private:
  Real* find(const char* name) const {
    for (const auto& field : real_)
      if (field.first == name) return field.second.data();
    return nullptr;
  }

  int n_ = 0;
  std::vector<std::pair<std::string, DeviceBuffer<Real>>> real_;  // named Real arrays, (n) each
  DeviceBuffer<std::uint32_t> flags_;                             // [-] (n)
  DeviceBuffer<std::int32_t> id_;                                 // [-] (n)
};

}  // namespace gs::cuda
