#include "render/snapshot_particles.h"

#include "core/error.h"

namespace gs::render {
namespace {

void copy_as_float(const SnapshotField& field, std::vector<float>& out) {
  if (!field.f32.empty())
    out.assign(field.f32.begin(), field.f32.end());
  else
    out.assign(field.f64.begin(), field.f64.end());
}

}  // namespace

ParticlesView SnapshotParticles::view(const Snapshot& snapshot, double support_radius,
                                      double spacing, double uniform_temperature) {
  const SnapshotField* position = snapshot.find("position");
  if (!position) throw RunError("snapshot has no position field to render");
  copy_as_float(*position, position_);
  if (const SnapshotField* temperature = snapshot.find("temperature"))
    copy_as_float(*temperature, temperature_);
  else
    temperature_.assign(snapshot.count, static_cast<float>(uniform_temperature));
  ParticlesView v;
  v.count = snapshot.count;
  v.position = position_.data();
  v.temperature = temperature_.data();
  v.support_radius = support_radius;
  v.spacing = spacing;
  return v;
}

}  // namespace gs::render
