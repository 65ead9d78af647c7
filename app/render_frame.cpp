#include "app/render_frame.h"

#include "core/error.h"

namespace gs::app {
namespace {

void copy_as_float(const SnapshotField& field, std::vector<float>& out) {
  if (!field.f32.empty()) {
    out.assign(field.f32.begin(), field.f32.end());
  } else {
    out.assign(field.f64.begin(), field.f64.end());
  }
}

}  // namespace

FrameMaker::FrameMaker(const Scenario& scenario)
    : scenario_(scenario), renderer_(scenario.render) {}

render::Image FrameMaker::render(const Simulation& sim) {
  return render(sim.snapshot());
}

render::Image FrameMaker::render(const Snapshot& snapshot) {
  const SnapshotField* position = snapshot.find("position");
  if (!position) throw RunError("snapshot has no position field to render");
  copy_as_float(*position, position_);
  const SnapshotField* temperature = snapshot.find("temperature");
  if (temperature) {
    copy_as_float(*temperature, temperature_);
  } else {
    temperature_.assign(snapshot.count, static_cast<float>(scenario_.body.temperature));
  }
  render::ParticlesView view;
  view.count = snapshot.count;
  view.position = position_.data();
  view.temperature = temperature_.data();
  view.support_radius = scenario_.body.spacing * scenario_.physics.smoothing_length_ratio;
  view.spacing = scenario_.body.spacing;
  return renderer_.render(view, render::camera_at(scenario_.camera, snapshot.time),
                          scenario_.camera, render::light_at(scenario_.light, snapshot.time),
                          scenario_.light);
}

}  // namespace gs::app
