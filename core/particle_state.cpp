#include "core/particle_state.h"

namespace gs {
namespace {

template <typename T>
T* data_or_null(std::vector<T>& v) {
  return v.empty() ? nullptr : v.data();
}

}  // namespace

template <typename Real>
HostParticles<Real>::HostParticles(int n, ParticleFields fields, bool heat) : n_(n) {
  const std::size_t size = static_cast<std::size_t>(n);
#define GS_ALLOCATE(member, type, unit, need, ...) \
  if (field_present(FieldNeed::need, fields, heat)) member##_.assign(size, type(0));
  GS_PARTICLE_FIELDS(GS_ALLOCATE)
#undef GS_ALLOCATE
}

template <typename Real>
ParticleView<Real> HostParticles<Real>::view() {
  ParticleView<Real> v;
  v.n = n_;
#define GS_POINT(member, ...) v.member = data_or_null(member##_);
  GS_PARTICLE_FIELDS(GS_POINT)
#undef GS_POINT
  return v;
}

template <typename Real>
std::vector<std::string> HostParticles<Real>::allocated() const {
  std::vector<std::string> names;
#define GS_NAME(member, ...) \
  if (!member##_.empty()) names.push_back(#member);
  GS_PARTICLE_FIELDS(GS_NAME)
#undef GS_NAME
  return names;
}

template class HostParticles<float>;
template class HostParticles<double>;

}  // namespace gs
