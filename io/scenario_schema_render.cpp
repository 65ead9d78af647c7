// The render, outputs and falcon sections of the scenario table.
#include "io/scenario_schema.h"

namespace gs::schema {

std::vector<Field<Scenario>> render_output_falcon_fields() {
  using S = Scenario;
  std::vector<Field<S>> t;
  t.push_back(
      flag<S>("render.enabled", "render frames at all", [](S& s) { return &s.render.enabled; }));
  t.push_back(number<S>("render.width", "px", between(1, 16384), "image width",
                        [](S& s) { return &s.render.width; }));
  t.push_back(number<S>("render.height", "px", between(1, 16384), "image height",
                        [](S& s) { return &s.render.height; }));
  t.push_back(number<S>("render.volume_resolution", "voxels", between(8, 1024),
                        "density volume size along its longest side",
                        [](S& s) { return &s.render.volume_resolution; }));
  t.push_back(number<S>("render.iso", "-", inside(0, 1), "iso threshold on the normalised density",
                        [](S& s) { return &s.render.iso; }));
  t.push_back(number<S>("render.step", "voxels", above_to(0, 8), "ray-march step",
                        [](S& s) { return &s.render.step; }));
  t.push_back(choice<S, GlowMode>(
      "render.glow", "incandescence: thesis (2.38), cie (colour-matched Planck), off",
      {{"thesis", GlowMode::kThesis}, {"cie", GlowMode::kCie}, {"off", GlowMode::kOff}},
      [](S& s) { return &s.render.glow; }));
  t.push_back(number<S>("render.exposure", "-", above_to(0, 1e6), "glow exposure (cie)",
                        [](S& s) { return &s.render.exposure; }));
  t.push_back(number<S>("render.q", "-", between(0, 1e6), "glow scale q (thesis)",
                        [](S& s) { return &s.render.thesis_q; }));
  t.push_back(number<S>("render.wavelengths_nm", "nm", between(100, 100000),
                        "R, G, B wavelengths (thesis)",
                        [](S& s) { return &s.render.wavelengths_nm; }));
  t.push_back(number<S>("render.background", "-", between(0, 1), "background sRGB",
                        [](S& s) { return &s.render.background; }));
  t.push_back(number<S>("render.glass_color", "-", between(0, 1), "surface tint",
                        [](S& s) { return &s.render.glass_color; }));
  t.push_back(number<S>("render.specular", "-", between(0, 10), "Phong specular weight",
                        [](S& s) { return &s.render.specular; }));
  t.push_back(number<S>("render.shininess", "-", between(0, 10000), "Phong exponent",
                        [](S& s) { return &s.render.shininess; }));
  t.push_back(choice<S, GlChoice>(
      "render.gl", "headless GL context; auto tries EGL, then OSMesa",
      {{"auto", GlChoice::kAuto}, {"egl", GlChoice::kEgl}, {"osmesa", GlChoice::kOsmesa}},
      [](S& s) { return &s.render.gl; }));

  t.push_back(text<S>("outputs.directory", "output folder, relative to the working directory",
                      [](S& s) { return &s.outputs.directory; }));
  t.push_back(number<S>("outputs.dump_every", "steps", between(0, 1e12),
                        "HDF5 dump cadence; 0 = the final state only",
                        [](S& s) { return &s.outputs.dump_every; }));
  t.push_back(number<S>("outputs.frame_every", "steps", between(0, 1e12),
                        "PNG frame cadence; 0 = no frames; needs render.enabled",
                        [](S& s) { return &s.outputs.frame_every; }));
  t.push_back(number<S>("outputs.dump_interval", "s", between(0, 1e6),
                        "HDF5 dump cadence in simulated time, dumps at t = k x interval; 0 = by "
                        "dump_every, which it replaces otherwise",
                        [](S& s) { return &s.outputs.dump_interval; }));
  t.push_back(number<S>("outputs.frame_interval", "s", between(0, 1e6),
                        "PNG frame cadence in simulated time, frames at t = k x interval (a fixed "
                        "rate); 0 = by frame_every, which it replaces otherwise",
                        [](S& s) { return &s.outputs.frame_interval; }));
  t.push_back(flag<S>("outputs.report", "write the JSON run report",
                      [](S& s) { return &s.outputs.report; }));

  t.push_back(number<S>("falcon.scale", "-", above_to(0, 100), "scene metres per device metre",
                        [](S& s) { return &s.falcon.scale; }));
  t.push_back(number<S>("falcon.offset", "m", between(-100, 100),
                        "scene = R * (scale * device) + offset",
                        [](S& s) { return &s.falcon.offset; }));
  t.push_back(number<S>("falcon.rotation_deg", "deg", between(-360, 360),
                        "R: rotation about x, then y, then z (device: y up, z to the user)",
                        [](S& s) { return &s.falcon.rotation_deg; }));
  t.push_back(number<S>("falcon.grip_button", "bit", between(0, 3),
                        "button held = tweezers closed; not mode_button",
                        [](S& s) { return &s.falcon.grip_button; }));
  t.push_back(number<S>("falcon.mode_button", "bit", between(0, 3),
                        "button press toggles pull and heat",
                        [](S& s) { return &s.falcon.mode_button; }));
  t.push_back(number<S>("falcon.tweezers_radius", "m", above_to(0, 0.1), "grip radius",
                        [](S& s) { return &s.falcon.tweezers_radius; }));
  t.push_back(number<S>("falcon.burner_radius", "m", above_to(0, 0.1), "heating radius",
                        [](S& s) { return &s.falcon.burner_radius; }));
  t.push_back(number<S>("falcon.burner_temperature", "degC", between(-273.15, 3000),
                        "flame temperature", [](S& s) { return &s.falcon.burner_temperature; }));
  t.push_back(number<S>("falcon.force_scale", "-", between(0, 100),
                        "device newtons per scene newton (feedback)",
                        [](S& s) { return &s.falcon.force_scale; }));
  t.push_back(number<S>("falcon.max_force", "N", between(0, 10),
                        "clamp on the force sent to the device (a Falcon gives about 9 N)",
                        [](S& s) { return &s.falcon.max_force; }));
  return t;
}

}  // namespace gs::schema
