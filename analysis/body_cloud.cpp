#include "analysis/body_cloud.h"

#include "core/error.h"

namespace gs::analysis {
namespace {

std::vector<double> values_of(const SnapshotField& field) {
  if (!field.f64.empty()) return field.f64;
  return {field.f32.begin(), field.f32.end()};
}

}  // namespace

BodyCloud body_cloud(const Snapshot& snapshot, const SimulationSetup& setup) {
  const SnapshotField* position = snapshot.find("position");
  const SnapshotField* density = snapshot.find("density");
  if (!position || !density)
    throw InputError("frame at step " + std::to_string(snapshot.step) +
                     " has no position or density field");
  BodyCloud cloud;
  cloud.h = support_radius(setup);
  cloud.spacing = setup.body.spacing;
  cloud.step = snapshot.step;
  cloud.time = snapshot.time;
  const std::vector<double> xyz = values_of(*position), rho = values_of(*density);
  const double mass = setup.material.density * setup.body.spacing * setup.body.spacing *
                      setup.body.spacing;  // core/step_params.cpp: density * spacing^3
  cloud.position.resize(snapshot.count);
  cloud.volume.resize(snapshot.count);
  for (int i = 0; i < snapshot.count; ++i) {
    cloud.position[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    cloud.volume[i] = rho[i] > 0 ? mass / rho[i] : 0.0;
  }
  if (const SnapshotField* t = snapshot.find("temperature")) cloud.temperature = values_of(*t);
  return cloud;
}

}  // namespace gs::analysis
