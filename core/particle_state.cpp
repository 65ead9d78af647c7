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
  for (std::vector<Real>* v :
       {&x_, &y_, &z_, &vx_, &vy_, &vz_, &density_, &pressure_, &ax_, &ay_, &az_})
    v->assign(size, Real(0));
  if (fields.viscosity) viscosity_.assign(size, Real(0));
  if (fields.temperature) temperature_.assign(size, Real(0));
  if (fields.temperature && heat) temperature_next_.assign(size, Real(0));
  if (fields.color) color_.assign(size, Real(0));
  flags_.assign(size, 0u);
  id_.assign(size, 0);
}

template <typename Real>
ParticleView<Real> HostParticles<Real>::view() {
  ParticleView<Real> v;
  v.n = n_;
  v.x = data_or_null(x_);
  v.y = data_or_null(y_);
  v.z = data_or_null(z_);
  v.vx = data_or_null(vx_);
  v.vy = data_or_null(vy_);
  v.vz = data_or_null(vz_);
  v.density = data_or_null(density_);
  v.pressure = data_or_null(pressure_);
  v.viscosity = data_or_null(viscosity_);
  v.temperature = data_or_null(temperature_);
  v.temperature_next = data_or_null(temperature_next_);
  v.color = data_or_null(color_);
  v.ax = data_or_null(ax_);
  v.ay = data_or_null(ay_);
  v.az = data_or_null(az_);
  v.flags = data_or_null(flags_);
  v.id = data_or_null(id_);
  return v;
}

template <typename Real>
std::vector<std::string> HostParticles<Real>::allocated() const {
  std::vector<std::string> names = {"x",        "y",  "z",  "vx", "vy",    "vz", "density",
                                    "pressure", "ax", "ay", "az", "flags", "id"};
  if (!viscosity_.empty()) names.push_back("viscosity");
  if (!temperature_.empty()) names.push_back("temperature");
  if (!temperature_next_.empty()) names.push_back("temperature_next");
  if (!color_.empty()) names.push_back("color");
  return names;
}

template class HostParticles<float>;
template class HostParticles<double>;

}  // namespace gs
