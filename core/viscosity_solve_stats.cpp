#include "core/viscosity_solve_stats.h"

#include <algorithm>
#include <cstdio>
#include <type_traits>

#include "core/error.h"

namespace gs {

void record_viscosity_solve(ViscositySolveStats& stats, const CgResult& result, long long step,
                            const PhysicsSpec& physics) {
  ++stats.solves;
  stats.iterations += result.iterations;
  stats.max_iterations = std::max(stats.max_iterations, result.iterations);
  stats.last_residual = result.residual;
  stats.max_residual = std::max(stats.max_residual, result.residual);
  if (result.converged) return;
  ++stats.unconverged;
  if (stats.unconverged <= physics.viscosity_unconverged_limit) return;
  char line[512];
  std::snprintf(
      line, sizeof line,
      "step %lld: the implicit viscosity solve did not converge (residual %.3g after %d "
      "iterations, tolerance %.3g); %lld solves have not, more than "
      "physics.viscosity.unconverged_limit = %lld. Raise "
      "physics.viscosity.max_iterations or physics.viscosity.tolerance, or lower solver.dt",
      step, result.residual, result.iterations, physics.viscosity_tolerance, stats.unconverged,
      physics.viscosity_unconverged_limit);
  throw RunError(line);
}

std::string describe(const ViscositySolveStats& stats) {
  char line[256];
  std::snprintf(line, sizeof line,
                "implicit viscosity: %.1f iterations per step (max %d), residual %.2g (max %.2g), "
                "%lld unconverged",
                stats.mean_iterations(), stats.max_iterations, stats.last_residual,
                stats.max_residual, stats.unconverged);
  return line;
}

template <typename Real>
SnapshotField warm_start_field(const std::vector<Real>& xyz_blocks) {
  const std::size_t n = xyz_blocks.size() / 3;
  SnapshotField f{kWarmStartField, "m/s", 3, true, {}, {}, {}};
  std::vector<Real> interleaved(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < 3; ++c) interleaved[3 * i + c] = xyz_blocks[c * n + i];
  if constexpr (std::is_same_v<Real, float>)
    f.f32 = std::move(interleaved);
  else
    f.f64 = std::move(interleaved);
  return f;
}

template <typename Real>
void load_warm_start(const Snapshot& s, std::vector<Real>& xyz_blocks) {
  std::fill(xyz_blocks.begin(), xyz_blocks.end(), Real(0));
  const SnapshotField* f = s.find(kWarmStartField);
  if (f == nullptr) return;
  const std::vector<Real>& v = [&]() -> const std::vector<Real>& {
    if constexpr (std::is_same_v<Real, float>)
      return f->f32;
    else
      return f->f64;
  }();
  const std::size_t n = xyz_blocks.size() / 3;
  if (f->components != 3 || v.size() != 3 * n)
    throw InputError(std::string("snapshot field '") + kWarmStartField + "' has " +
                     std::to_string(v.size()) + " values; expected " + std::to_string(3 * n) +
                     " in the working precision");
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < 3; ++c) xyz_blocks[c * n + i] = v[3 * i + c];
}

template SnapshotField warm_start_field<float>(const std::vector<float>&);
template SnapshotField warm_start_field<double>(const std::vector<double>&);
template void load_warm_start<float>(const Snapshot&, std::vector<float>&);
template void load_warm_start<double>(const Snapshot&, std::vector<double>&);

}  // namespace gs
