#include "core/state_io.h"

#include <cmath>
#include <cstring>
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

// The values of a snapshot field holding elements of type T (Real or the flags' std::uint32_t).
template <typename T>
std::vector<T>& values(SnapshotField& f) {
  if constexpr (std::is_same_v<T, float>) {
    return f.f32;
  } else if constexpr (std::is_same_v<T, double>) {
    return f.f64;
  } else {
    static_assert(std::is_same_v<T, std::uint32_t>, "a dumped field is float, double or uint32");
    return f.u32;
  }
}

template <typename T>
const std::vector<T>& values(const SnapshotField& f) {
  return values<T>(const_cast<SnapshotField&>(f));
}

template <typename T>
const SnapshotField& require(const Snapshot& s, const std::string& name, int components, int n) {
  const SnapshotField* f = s.find(name);
  if (!f) throw InputError("snapshot has no '" + name + "' field, which a restart needs");
  const std::size_t size = static_cast<std::size_t>(n) * components;
  const std::size_t got = values<T>(*f).size();
  if (f->components != components || got != size)
    throw InputError("snapshot field '" + name + "' has " + std::to_string(got) + " values of " +
                     std::to_string(f->components) + " components; expected " +
                     std::to_string(size) + " (" + std::to_string(n) + " particles)");
  return *f;
}

// Component c of a dump name whose rows the table lists consecutively: counts the rows seen.
struct ComponentCursor {
  const char* name = "";
  int next = 0;
  int operator()(const char* dump) {
    if (std::strcmp(name, dump) != 0) {
      name = dump;
      next = 0;
    }
    return next++;
  }
};

}  // namespace

template <typename Real>
Snapshot make_snapshot(const ParticleView<Real>& p, long long step, double time,
                       const ToolState& tools) {
  Snapshot s;
  s.step = step;
  s.time = time;
  s.precision = precision_of(Real{});
  s.count = p.n;
  ComponentCursor component;
  for_each_field(p, [&](const FieldInfo& f, const auto* a) {
    if (f.dump[0] == '\0' || a == nullptr) return;
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(a)>>;
    if constexpr (!std::is_same_v<T, std::int32_t>) {
      const int c = component(f.dump), comps = dump_components(f.dump);
      if (c == 0) {
        SnapshotField field{std::string(f.dump), std::string(f.unit), comps, f.restart, {}, {}, {}};
        values<T>(field).resize(static_cast<std::size_t>(p.n) * comps);
        s.fields.push_back(std::move(field));
      }
      std::vector<T>& out = values<T>(s.fields.back());
      for (int i = 0; i < p.n; ++i) out[static_cast<std::size_t>(p.id[i]) * comps + c] = a[i];
    }
  });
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
  // Check every restart field before writing any.
  for_each_field(p, [&](const FieldInfo& f, const auto* a) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(a)>>;
    if constexpr (!std::is_same_v<T, std::int32_t>)
      if (f.restart && a != nullptr) require<T>(s, f.dump, dump_components(f.dump), n);
  });
  ToolState loaded;
  loaded.load(s.tool_state);
  for (int i = 0; i < n; ++i) p.id[i] = i;
  ComponentCursor component;
  for_each_field(p, [&](const FieldInfo& f, auto* a) {
    using T = std::remove_pointer_t<decltype(a)>;
    if constexpr (!std::is_same_v<T, std::int32_t>) {
      if (!f.restart || a == nullptr) return;
      const int c = component(f.dump), comps = dump_components(f.dump);
      const std::vector<T>& in = values<T>(*s.find(f.dump));
      for (int i = 0; i < n; ++i) a[i] = in[static_cast<std::size_t>(i) * comps + c];
    }
  });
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
void check_finite(const ParticleView<Real>& p, long long step, double dt,
                  const SimulationSetup& setup, double rho0) {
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
  const char* field = !std::isfinite(p.x[bad] + p.y[bad] + p.z[bad])      ? "position"
                      : !std::isfinite(p.vx[bad] + p.vy[bad] + p.vz[bad]) ? "velocity"
                                                                          : "temperature";
  std::ostringstream msg;
  msg << "non-finite state at step " << step << ": particle " << p.id[bad] << ", field " << field
      << " (position " << p.x[bad] << ", " << p.y[bad] << ", " << p.z[bad] << " m, velocity "
      << p.vx[bad] << ", " << p.vy[bad] << ", " << p.vz[bad] << " m/s";
  if (p.temperature) msg << ", temperature " << p.temperature[bad] << " degC";
  msg << "); likely cause: " << likely_instability_cause(setup, rho0, vmax, dt);
  throw RunError(msg.str());
}

template Snapshot make_snapshot<float>(const ParticleView<float>&, long long, double,
                                       const ToolState&);
template void load_snapshot<float>(const Snapshot&, const ParticleView<float>&, ToolState&);
template StepStats compute_stats<float>(const ParticleView<float>&, const GridView<float>&,
                                        const StepParams<float>&, double);
template void check_finite<float>(const ParticleView<float>&, long long, double,
                                  const SimulationSetup&, double);
template Snapshot make_snapshot<double>(const ParticleView<double>&, long long, double,
                                        const ToolState&);
template void load_snapshot<double>(const Snapshot&, const ParticleView<double>&, ToolState&);
template StepStats compute_stats<double>(const ParticleView<double>&, const GridView<double>&,
                                         const StepParams<double>&, double);
template void check_finite<double>(const ParticleView<double>&, long long, double,
                                   const SimulationSetup&, double);

}  // namespace gs
