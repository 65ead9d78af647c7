// Turns simulation state (a live simulation or a dumped snapshot) into a rendered frame.
#pragma once

#include <vector>

#include "core/simulation.h"
#include "io/scenario.h"
#include "render/renderer.h"

namespace gs::app {

class FrameMaker {
 public:
  explicit FrameMaker(const Scenario& scenario);
  render::Image render(const Simulation& sim);
  render::Image render(const Snapshot& snapshot);
  const render::FrameRenderer& renderer() const { return renderer_; }

 private:
  const Scenario& scenario_;
  render::FrameRenderer renderer_;
  std::vector<float> position_, temperature_;  // working copies in float
};

}  // namespace gs::app
