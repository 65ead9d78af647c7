// Scenario presets `quality: draft | balanced | reference` (docs/tradeoff.md, "Quality presets"):
// each sets the knobs that trade speed for accuracy to one measured point, relative to the scene
// so that it holds for any scene: the adaptive step and its safety factor, the working precision,
// the implicit viscosity solve's tolerance, the resolution as a factor on the scene's particles per
// side (the body's size kept), and the render volume and ray step.
#pragma once

#include <string>
#include <vector>

#include "io/scenario_tree.h"

namespace gs {

struct QualityPreset {
  std::string name;
  double resolution = 1;      // [-] factor on body.particles_per_side (1: the scene's own)
  double dt_safety = 0.5;     // [-] solver.dt: auto with this solver.dt_safety
  std::string precision;      // solver.precision
  double tolerance = 1e-4;    // [-] physics.viscosity.tolerance (the implicit solve)
  int volume_resolution = 0;  // [voxels] render.volume_resolution
  double ray_step = 1;        // [voxels] render.step
};

const std::vector<QualityPreset>& quality_presets();  // draft, balanced, reference

// Applies the root's `quality:` (a base's is inherited; --set quality=... replaces it) to the
// merged tree of a scenario and its bases, before the --set overrides, which therefore win; then
// removes the key. Precedence: defaults < base chain < the file < quality < --set. The knobs'
// nodes carry the location of the quality: line, so that a limit they break is reported there.
// The resolution factor is not applied when an override sets body.particles_per_side or
// body.spacing. A bad value is reported at its FILE:LINE:COLUMN.
void apply_quality(TreeNode& root, const std::vector<std::string>& overrides, Problems& problems);

}  // namespace gs
