#include "io/material_presets.h"

#include "core/error.h"

namespace gs {
namespace {

// Corning 7740 (Pyrex) borosilicate: the MaterialSpec defaults (core/sim_spec.h), so a scenario
// without `material:` is this preset. VFT from the thesis (2.17) converted to Pa s: the thesis's
// A = -2.09 is in poise (1 P = 0.1 Pa s), so A = -3.09; B and T0 unchanged (degC). Density 2230
// and conductivity ~1.1-1.2 W/(m K) as Corning gives for 7740; heat capacity ~1200 J/(kg K) and
// surface tension ~0.28-0.3 N/m are typical of borosilicate at working temperature.
MaterialSpec borosilicate() {
  return MaterialSpec{};
}

// Soda-lime-silica float glass. VFT of the DGG-1 viscosity standard glass (Deutsche
// Glastechnische Gesellschaft), fitted to 44 measurements: A = -1.601, B = 4330.9, T0 = 246.1 for
// eta in dPa s and T in degC, as given in P. Richet (ed.), Encyclopedia of Glass Science,
// Technology, History, and Culture, Wiley 2021, chapter on viscosity; A = -2.601 in Pa s. The other
// values are typical of hot soda-lime melts: conductivity ~1 W/(m K), heat capacity ~1250 J/(kg K),
// surface tension ~0.3 N/m.
MaterialSpec soda_lime() {
  MaterialSpec m;
  m.name = "soda_lime";
  m.density = 2500.0;
  m.vft_a = -2.601;
  m.vft_b = 4330.9;
  m.vft_t0 = 246.1;
  m.conductivity = 1.0;
  m.heat_capacity = 1250.0;
  m.surface_tension = 0.3;
  return m;
}

}  // namespace

const std::vector<std::string>& material_preset_names() {
  static const std::vector<std::string> names = {"borosilicate", "soda_lime"};
  return names;
}

MaterialSpec material_preset(const std::string& name) {
  if (name == "borosilicate") return borosilicate();
  if (name == "soda_lime") return soda_lime();
  throw InputError("unknown material preset '" + name + "' (allowed: borosilicate, soda_lime)");
}

}  // namespace gs
