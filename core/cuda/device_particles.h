// Particle arrays in device memory, allocated from the field table (core/particle_fields.h) with
// exactly the fields HostParticles allocates for the same setup (those marked `device`), and
// copies between a device view and a host view field by field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/cuda/device_buffer.h"
#include "core/particle_state.h"

namespace gs::cuda {

// Copies every field both views have (null in either: skipped), n elements each.
template <typename Real>
void copy_fields(const ParticleView<Real>& dst, const ParticleView<Real>& src, cudaMemcpyKind kind,
                 cudaStream_t stream) {
  const std::size_t n = static_cast<std::size_t>(src.n);
  for_each_field(dst, src, [&](const FieldInfo&, auto* to, auto* from) {
    if (to != nullptr && from != nullptr)
      GS_CUDA_CHECK(cudaMemcpyAsync(to, from, n * sizeof(*from), kind, stream));
  });
}

template <typename Real>
class DeviceParticles {
 public:
  DeviceParticles(int n, ParticleFields fields, bool heat) {
    view_.n = n;
    for_each_field(view_, [&](const FieldInfo& f, auto*& a) {
      using T = std::remove_reference_t<decltype(*a)>;
      if (!f.device || !field_present(f.need, fields, heat)) return;
      buffers_.emplace_back(static_cast<std::size_t>(n) * sizeof(T));
      a = reinterpret_cast<T*>(buffers_.back().data());
    });
  }

  // Device memory for n particles with these fields.
  static std::size_t bytes(int n, ParticleFields fields, bool heat) {
    std::size_t total = 0;
    ParticleView<Real> shape;
    for_each_field(shape, [&](const FieldInfo& f, auto* a) {
      if (f.device && field_present(f.need, fields, heat))
        total += static_cast<std::size_t>(n) * sizeof(*a);
    });
    return total;
  }

  ParticleView<Real> view() const { return view_; }

 private:
  ParticleView<Real> view_;                           // pointers into buffers_
  std::vector<DeviceBuffer<unsigned char>> buffers_;  // one per field on the device, (n) each
};

}  // namespace gs::cuda
