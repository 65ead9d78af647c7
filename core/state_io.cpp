#include "core/state_io.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "core/error.h"
#include "core/neighbor_pairs.h"
#include "core/stability_limits.h"

namespace gs {
namespace {

constexpr Precision precision_of(float) {
  return Precision::kFloat;
}
constexpr Precision precision_of(double) {
  return Precision::kDouble;
}

template <typename Real>
std::vector<Real>& values(SnapshotField& f) {
  if constexpr (std::is_same_v<Real, float>) {
    return f.f32;
  } else {
    return f.f64;
  }
}

template <typename Real>
const std::vector<Real>& values(const SnapshotField& f) {
  if constexpr (std::is_same_v<Real, float>) {
    return f.f32;
  } else {
    return f.f64;
  }
}

// Snapshot field of per-particle arrays (1 or 3 components), written in id order.
template <typename Real>
SnapshotField gather(const ParticleView<Real>& p, const std::string& name, const std::string& unit,
                     bool restart, std::initializer_list<const Real*> arrays) {
  SnapshotField f;
  f.name = name;
  f.unit = unit;
  f.components = static_cast<int>(arrays.size());
  f.restart = restart;
  std::vector<Real>& out = values<Real>(f);
  out.resize(static_cast<std::size_t>(p.n) * arrays.size());
  for (int i = 0; i < p.n; ++i) {
    int c = 0;
    for (const Real* a : arrays)
      out[static_cast<std::size_t>(p.id[i]) * arrays.size() + c++] = a[i];
  }
  return f;
}

template <typename Real>
const SnapshotField& require(const Snapshot& s, const std::string& name, int components, int n) {
  const SnapshotField* f = s.find(name);
  if (!f) throw InputError("snapshot has no '" + name + "' field, which a restart needs");
  const std::size_t size = static_cast<std::size_t>(n) * components;
  const std::size_t got = name == "flags" ? f->u32.size() : values<Real>(*f).size();
  if (f->components != components || got != size)
    throw InputError("snapshot field '" + name + "' has " + std::to_string(got) + " values of " +
                     std::to_string(f->components) + " components; expected " +
                     std::to_string(size) + " (" + std::to_string(n) + " particles)");
  return *f;
}

}  // namespace

template <typename Real>
Snapshot make_snapshot(const ParticleView<Real>& p, long long step, double time,
                       const ToolState& tools) {
  Snapshot s;
  s.step = step;
  s.time = time;
  s.precision = precision_of(Real{});
  s.count = p.n;
  s.fields.push_back(gather<Real>(p, "position", "m", true, {p.x, p.y, p.z}));
  s.fields.push_back(gather<Real>(p, "velocity", "m/s", true, {p.vx, p.vy, p.vz}));
  if (p.temperature)
    s.fields.push_back(gather<Real>(p, "temperature", "degC", true, {p.temperature}));
  s.fields.push_back(gather<Real>(p, "density", "kg/m^3", false, {p.density}));
  s.fields.push_back(gather<Real>(p, "pressure", "Pa", false, {p.pressure}));
  if (p.viscosity) s.fields.push_back(gather<Real>(p, "viscosity", "Pa s", false, {p.viscosity}));
  if (p.color) s.fields.push_back(gather<Real>(p, "color", "1", false, {p.color}));
  SnapshotField flags{"flags", "1", 1, true, {}, {}, std::vector<std::uint32_t>(p.n)};
  for (int i = 0; i < p.n; ++i) flags.u32[static_cast<std::size_t>(p.id[i])] = p.flags[i];
  s.fields.push_back(std::move(flags));
  s.tool_state = tools.save();
  return s;
}

template <typename Real>
void load_snapshot(const Snapshot& s, const ParticleView<Real>& p, ToolState& tools) {
  const int n = p.n;
  if (s.count != n)
    throw InputError("snapshot has " + std::to_string(s.count) + " particles; this setup has " +
                     std::to_string(n));
  if (s.precision != precision_of(Real{}))
    throw InputError(std::string("snapshot precision is ") +
                     (s.precision == Precision::kFloat ? "float" : "double") +
                     "; this simulation runs in " +
                     (std::is_same_v<Real, float> ? "float" : "double"));
  const std::vector<Real>& pos = values<Real>(require<Real>(s, "position", 3, n));
  const std::vector<Real>& vel = values<Real>(require<Real>(s, "velocity", 3, n));
  const std::vector<std::uint32_t>& flags = require<Real>(s, "flags", 1, n).u32;
  const std::vector<Real>* temp = nullptr;
  if (p.temperature) temp = &values<Real>(require<Real>(s, "temperature", 1, n));
  ToolState loaded;
  loaded.load(s.tool_state);
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    p.id[i] = i;
    p.x[i] = pos[3 * k];
    p.y[i] = pos[3 * k + 1];
    p.z[i] = pos[3 * k + 2];
    p.vx[i] = vel[3 * k];
    p.vy[i] = vel[3 * k + 1];
    p.vz[i] = vel[3 * k + 2];
    p.flags[i] = flags[k];
    if (temp) p.temperature[i] = (*temp)[k];
  }
  tools = loaded;
}

template <typename Real>
StepStats compute_stats(const ParticleView<Real>& p, const GridView<Real>& g,
                        const StepParams<Real>& sp, double body_temperature) {
  StepStats st;
  st.min_temperature = st.min_viscosity = std::numeric_limits<double>::max();
  st.max_temperature = st.max_viscosity = std::numeric_limits<double>::lowest();
  for (int i = 0; i < p.n; ++i) {
    const double v2 =
        double(p.vx[i]) * p.vx[i] + double(p.vy[i]) * p.vy[i] + double(p.vz[i]) * p.vz[i];
    st.max_speed = std::max(st.max_speed, std::sqrt(v2));
    st.kinetic_energy += 0.5 * double(sp.mass) * v2;
    if (p.temperature) {
      st.min_temperature = std::min(st.min_temperature, double(p.temperature[i]));
      st.max_temperature = std::max(st.max_temperature, double(p.temperature[i]));
    }
    if (p.viscosity) {
      st.min_viscosity = std::min(st.min_viscosity, double(p.viscosity[i]));
      st.max_viscosity = std::max(st.max_viscosity, double(p.viscosity[i]));
    }
    const std::uint32_t f = p.flags[i];
    st.gripped += (f & flag::kGripped) ? 1 : 0;
    st.frozen += (f & flag::kFrozen) ? 1 : 0;
    st.surface += (f & flag::kSurface) ? 1 : 0;
    st.clamped += (f & flag::kClamped) ? 1 : 0;
  }
  if (!p.temperature) st.min_temperature = st.max_temperature = body_temperature;
  if (!p.viscosity) st.min_viscosity = st.max_viscosity = 0;
  st.neighbor_pairs = count_neighbor_pairs(p, g);
  return st;
}

template <typename Real>
void check_finite(const ParticleView<Real>& p, long long step, const SimulationSetup& setup,
                  double rho0) {
  auto finite = [&](int i) {
    return std::isfinite(p.x[i] + p.y[i] + p.z[i] + p.vx[i] + p.vy[i] + p.vz[i] +
                         (p.temperature ? p.temperature[i] : Real(0)));
  };
  int bad = -1;
  for (int i = 0; i < p.n; ++i)
    if (!finite(i) && (bad < 0 || p.id[i] < p.id[bad])) bad = i;
  if (bad < 0) return;
  // Only for the message: a sqrt per particle every step would cost more than the check.
  double vmax = 0;
  for (int i = 0; i < p.n; ++i)
    if (finite(i))
      vmax = std::max(vmax, std::sqrt(double(p.vx[i]) * p.vx[i] + double(p.vy[i]) * p.vy[i] +
                                      double(p.vz[i]) * p.vz[i]));
  std::ostringstream msg;
  msg << "non-finite state at step " << step << ": particle " << p.id[bad] << " (position "
      << p.x[bad] << ", " << p.y[bad] << ", " << p.z[bad] << " m, velocity " << p.vx[bad] << ", "
      << p.vy[bad] << ", " << p.vz[bad]
      << " m/s); likely cause: " << likely_instability_cause(setup, rho0, vmax);
  throw RunError(msg.str());
}

template Snapshot make_snapshot<float>(const ParticleView<float>&, long long, double,
                                       const ToolState&);
template void load_snapshot<float>(const Snapshot&, const ParticleView<float>&, ToolState&);
template StepStats compute_stats<float>(const ParticleView<float>&, const GridView<float>&,
                                        const StepParams<float>&, double);
template void check_finite<float>(const ParticleView<float>&, long long, const SimulationSetup&,
                                  double);
template Snapshot make_snapshot<double>(const ParticleView<double>&, long long, double,
                                        const ToolState&);
template void load_snapshot<double>(const Snapshot&, const ParticleView<double>&, ToolState&);
template StepStats compute_stats<double>(const ParticleView<double>&, const GridView<double>&,
                                         const StepParams<double>&, double);
template void check_finite<double>(const ParticleView<double>&, long long, const SimulationSetup&,
                                   double);

}  // namespace gs
