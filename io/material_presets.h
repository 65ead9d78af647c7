// Named glass compositions a scenario starts its material from (`material.preset`).
#pragma once

#include <string>
#include <vector>

#include "core/sim_spec.h"

namespace gs {

// The preset names, in the order the schema lists them.
const std::vector<std::string>& material_preset_names();

// The material of a preset; `name` must be one of material_preset_names().
MaterialSpec material_preset(const std::string& name);

}  // namespace gs
