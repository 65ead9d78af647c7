#include "tests/cuda/cuda_test_support.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "backends/backends.h"
#include "core/cpu/openmp_executor.h"
#include "core/error.h"

namespace gs::test {

Scene early_grip_pull_spike_scene() {
  Scene scene = thesis_pull_spike_scene();
  ToolTrack& tweezers = scene.tools.at(0);
  const ToolKeyframe grip = tweezers.keyframes.at(1), end = tweezers.keyframes.at(2);
  const double dt = scene.setup.solver.dt;
  const double grip_time = 200 * dt, end_time = 1000 * dt;
  const double speed = (end.position.z - grip.position.z) / (end.time - grip.time);  // [m/s]
  tweezers.keyframes.at(1).time = grip_time;
  tweezers.keyframes.at(2).time = end_time;
  tweezers.keyframes.at(2).position.z = grip.position.z + speed * (end_time - grip_time);
  return scene;
}

std::unique_ptr<Simulation> run_scene(const Scene& scene, BackendKind backend, long long steps,
                                      const cuda::Options& options) {
  SimulationSetup setup = scene.setup;
  setup.solver.backend = backend;
  std::unique_ptr<Simulation> sim = backend == BackendKind::kCuda
                                        ? cuda::make_simulation(setup, options)
                                        : make_simulation(setup);
  advance(*sim, scene, steps);
  return sim;
}

void advance(Simulation& sim, const Scene& scene, long long steps) {
  const double dt = scene.setup.solver.dt;
  for (long long s = 0; s < steps; ++s) sim.step(scene.commands_at(sim.time() + dt));
}

void cpu_sort_by_cell(int n, int cells, const int* cell, const std::int32_t* id, int* cell_start,
                      int* order) {
  cpu::OpenMpExecutor exec(1);
  exec.sort_by_cell("sort", n, cells, cell, id, cell_start, order);
}

namespace {

template <typename T, typename Combine>
T cpu_reduce(const std::vector<T>& x, T identity, Combine combine) {
  cpu::OpenMpExecutor exec(2);
  const T* v = x.data();
  return exec.parallel_reduce(
      "reduce", static_cast<int>(x.size()), identity, [=](int i) { return v[i]; }, combine);
}

}  // namespace

double cpu_sum(const std::vector<double>& x) {
  return cpu_reduce(x, 0.0, [](double a, double b) { return a + b; });
}
float cpu_sum(const std::vector<float>& x) {
  return cpu_reduce(x, 0.0f, [](float a, float b) { return a + b; });
}
float cpu_max(const std::vector<float>& x) {
  return cpu_reduce(x, -1e30f, [](float a, float b) { return a > b ? a : b; });
}

namespace {

// Values of a field as double, whichever precision it holds.
std::vector<double> as_double(const SnapshotField& f) {
  if (!f.f32.empty()) return {f.f32.begin(), f.f32.end()};
  return f.f64;
}

bool same_bits(const SnapshotField& a, const SnapshotField& b) {
  return a.f32.size() == b.f32.size() && a.f64.size() == b.f64.size() &&
         a.u32.size() == b.u32.size() &&
         std::memcmp(a.f32.data(), b.f32.data(), a.f32.size() * sizeof(float)) == 0 &&
         std::memcmp(a.f64.data(), b.f64.data(), a.f64.size() * sizeof(double)) == 0 &&
         std::memcmp(a.u32.data(), b.u32.data(), a.u32.size() * sizeof(std::uint32_t)) == 0;
}

const SnapshotField& field(const Snapshot& s, const std::string& name) {
  const SnapshotField* f = s.find(name);
  if (f == nullptr) throw RunError("snapshot has no field '" + name + "'");
  return *f;
}

}  // namespace

Deviation deviation(const Snapshot& a, const Snapshot& b) {
  if (a.count != b.count || a.fields.size() != b.fields.size())
    throw RunError("snapshots of different setups compared");
  Deviation d;
  const std::size_t n = static_cast<std::size_t>(a.count);
  const std::vector<double> xa = as_double(field(a, "position")),
                            xb = as_double(field(b, "position"));
  const std::vector<double> va = as_double(field(a, "velocity")),
                            vb = as_double(field(b, "velocity"));
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = xb[3 * i] - xa[3 * i], dy = xb[3 * i + 1] - xa[3 * i + 1],
                 dz = xb[3 * i + 2] - xa[3 * i + 2];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    d.mean_position += r / static_cast<double>(n);
    d.max_position = std::max(d.max_position, r);
    const double ux = vb[3 * i] - va[3 * i], uy = vb[3 * i + 1] - va[3 * i + 1],
                 uz = vb[3 * i + 2] - va[3 * i + 2];
    d.max_velocity = std::max(d.max_velocity, std::sqrt(ux * ux + uy * uy + uz * uz));
  }
  if (a.find("temperature") != nullptr) {
    const std::vector<double> ta = as_double(field(a, "temperature"));
    const std::vector<double> tb = as_double(field(b, "temperature"));
    for (std::size_t i = 0; i < n; ++i) {
      const double dt = std::fabs(tb[i] - ta[i]);
      d.mean_temperature += dt / static_cast<double>(n);
      d.max_temperature = std::max(d.max_temperature, dt);
    }
  }
  const std::vector<std::uint32_t>& fa = field(a, "flags").u32;
  const std::vector<std::uint32_t>& fb = field(b, "flags").u32;
  for (std::size_t i = 0; i < n; ++i) d.flag_mismatches += fa[i] != fb[i] ? 1 : 0;
  d.bit_identical = true;
  for (std::size_t k = 0; k < a.fields.size(); ++k)
    d.bit_identical = d.bit_identical && a.fields[k].name == b.fields[k].name &&
                      same_bits(a.fields[k], b.fields[k]);
  return d;
}

std::string describe(const Deviation& d, double spacing) {
  std::ostringstream s;
  s.precision(3);
  s << "position mean " << d.mean_position / spacing << " max " << d.max_position / spacing
    << " spacings; velocity max " << d.max_velocity << " m/s; temperature mean "
    << d.mean_temperature << " max " << d.max_temperature << " degC; flags differ on "
    << d.flag_mismatches << " particles" << (d.bit_identical ? "; bit-identical" : "");
  return s.str();
}

}  // namespace gs::test
