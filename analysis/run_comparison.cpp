#include "analysis/run_comparison.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "analysis/body_pieces.h"
#include "core/error.h"
#include "io/dump_hdf5.h"
#include "io/json_writer.h"
#include "io/png_file.h"
#include "io/scenario_yaml.h"

namespace gs::analysis {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct LoadedRun {
  RunFigures figures;
  BodyCloud cloud;
};

LoadedRun load_run(const std::string& dump, const FrameChoice& choice) {
  const DumpContents info = read_dump_info(dump);
  if (info.frames == 0) throw InputError(dump + ": the dump has no complete frame");
  const Scenario setup = load_scenario_text(info.scenario_yaml, dump + " (its stored scenario)");
  LoadedRun run;
  RunFigures& f = run.figures;
  f.dump = dump;
  f.first_split_time = kNaN;
  if (choice.kind == FrameChoice::Kind::kIndex && choice.index >= info.frames)
    throw InputError(dump + ": no frame " + std::to_string(choice.index) + " (the dump has " +
                     std::to_string(info.frames) + ", 0 to " + std::to_string(info.frames - 1) +
                     ")");
  // Every frame is read once: its pieces until the first split, its time for --time.
  int initial_pieces = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < info.frames; ++i) {
    const Snapshot s = read_dump_frame(dump, i);
    BodyCloud cloud = body_cloud(s, setup);
    if (f.first_split_frame < 0) {
      const int pieces = connected_pieces(cloud.position, cloud.h);
      if (i == 0) initial_pieces = pieces;
      if (pieces > initial_pieces) {
        f.first_split_frame = i;
        f.first_split_time = s.time;
      }
    }
    bool chosen = false;
    switch (choice.kind) {
      case FrameChoice::Kind::kLast:
        chosen = i == info.frames - 1;
        break;
      case FrameChoice::Kind::kIndex:
        chosen = i == choice.index;
        break;
      case FrameChoice::Kind::kTime:
        chosen = std::abs(s.time - choice.time) < best;
        if (chosen) best = std::abs(s.time - choice.time);
        break;
    }
    if (chosen) {
      f.frame = i;
      run.cloud = std::move(cloud);
    }
  }
  f.step = run.cloud.step;
  f.time = run.cloud.time;
  f.particles = static_cast<int>(run.cloud.position.size());
  const SplitShape shape = measure_split(run.cloud.position, run.cloud.h);
  f.pieces = shape.pieces;
  f.spike = shape.spike;
  const fs::path png = fs::path(dump).parent_path() / "frames" / frame_filename(f.step);
  if (fs::is_regular_file(png)) f.png = png.string();
  return run;
}

void compare_images_of(Comparison& c) {
  if (c.a.png.empty() || c.b.png.empty()) {
    c.image_note = "no PNG of the compared step beside " + (c.a.png.empty() ? c.a.dump : c.b.dump);
    return;
  }
  const PngImage a = read_png(c.a.png), b = read_png(c.b.png);
  if (a.width != b.width || a.height != b.height) {
    c.image_note = "frames differ in size (" + std::to_string(a.width) + "x" +
                   std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                   std::to_string(b.height) + ")";
    return;
  }
  c.image = compare_images(a.rgba, b.rgba);
  c.image_compared = true;
}

std::string format(const char* pattern, double value) {
  if (!std::isfinite(value)) return "none";
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

void figures_json(JsonWriter& j, const char* key, const RunFigures& f) {
  j.begin_object(key);
  j.value("dump", f.dump);
  j.value("frame", f.frame);
  j.value("step", f.step);
  j.value("time_s", f.time);
  j.value("particles", f.particles);
  j.value("pieces", f.pieces);
  j.value("first_split_frame", f.first_split_frame);
  j.value("first_split_time_s", f.first_split_time);
  j.value("spike_m", f.spike);
  j.value("png", f.png);
  j.end_object();
}

}  // namespace

RunFigures run_figures(const std::string& dump, const FrameChoice& choice) {
  return load_run(dump, choice).figures;
}

Comparison compare_runs(const std::string& dump_a, const std::string& dump_b,
                        const FrameChoice& choice) {
  const LoadedRun a = load_run(dump_a, choice), b = load_run(dump_b, choice);
  Comparison c;
  c.a = a.figures;
  c.b = b.figures;
  c.shape = shape_error(a.cloud, b.cloud);
  c.temperature = temperature_error(a.cloud, b.cloud);
  c.split_time_difference = c.b.first_split_time - c.a.first_split_time;  // NaN when either is
  c.spike_difference = c.b.spike - c.a.spike;
  compare_images_of(c);
  return c;
}

std::string comparison_text(const Comparison& c) {
  std::string out;
  auto line = [&](const std::string& text) { out += text + "\n"; };
  for (const RunFigures* f : {&c.a, &c.b})
    line(std::string(f == &c.a ? "A" : "B") + ": " + f->dump + " frame " +
         std::to_string(f->frame) + " (step " + std::to_string(f->step) +
         ", t = " + format("%.6g", f->time) + " s), " + std::to_string(f->particles) +
         " particles, " + std::to_string(f->pieces) + (f->pieces == 1 ? " piece" : " pieces"));
  const ShapeError& s = c.shape;
  line("shape (bodies phi >= 1/2 on a " + std::to_string(s.grid_nodes[0]) + "x" +
       std::to_string(s.grid_nodes[1]) + "x" + std::to_string(s.grid_nodes[2]) + " grid, spacing " +
       format("%.4g", s.grid_spacing * 1e3) + " mm)");
  line("  Hausdorff distance      " + format("%.4g", s.hausdorff * 1e3) + " mm");
  line("  mean distance outside   " + format("%.4g", s.mean_distance * 1e3) + " mm");
  line("  volume fraction L2      " + format("%.4g", s.fraction_l2));
  line("  volume fraction Linf    " + format("%.4g", s.fraction_linf));
  const TemperatureError& t = c.temperature;
  if (!t.available) {
    line("temperature: not compared (a run has no temperature field)");
  } else {
    line("temperature (" + std::to_string(t.compared) + " points compared, " +
         std::to_string(t.outside) + " outside the other body)");
    line("  L2                      " + format("%.4g", t.l2) + " degC");
    line("  Linf                    " + format("%.4g", t.linf) + " degC");
    line("  mean B - A              " + format("%.4g", t.mean) + " degC");
  }
  line("events");
  line("  first split   A " + format("%.6g s", c.a.first_split_time) + "   B " +
       format("%.6g s", c.b.first_split_time) + "   B - A " +
       format("%.4g s", c.split_time_difference));
  line("  spike         A " + format("%.4g mm", c.a.spike * 1e3) + "   B " +
       format("%.4g mm", c.b.spike * 1e3) + "   B - A " +
       format("%.4g mm", c.spike_difference * 1e3));
  if (!c.image_compared) {
    line("image: not compared (" + c.image_note + ")");
  } else {
    line("image: " + c.image.describe() + (c.image.matches() ? "; within" : "; outside") +
         " the goldens' tolerance");
  }
  return out;
}

std::string comparison_json(const Comparison& c) {
  JsonWriter j;
  j.begin_object();
  figures_json(j, "a", c.a);
  figures_json(j, "b", c.b);
  j.begin_object("shape");
  j.value("hausdorff_m", c.shape.hausdorff);
  j.value("mean_distance_m", c.shape.mean_distance);
  j.value("volume_fraction_l2", c.shape.fraction_l2);
  j.value("volume_fraction_linf", c.shape.fraction_linf);
  j.value("grid_spacing_m", c.shape.grid_spacing);
  j.end_object();
  j.begin_object("temperature");
  j.value("compared", c.temperature.available);
  j.value("l2_degC", c.temperature.available ? c.temperature.l2 : kNaN);
  j.value("linf_degC", c.temperature.available ? c.temperature.linf : kNaN);
  j.value("mean_b_minus_a_degC", c.temperature.available ? c.temperature.mean : kNaN);
  j.value("points_compared", c.temperature.compared);
  j.value("points_outside", c.temperature.outside);
  j.end_object();
  j.begin_object("events");
  j.value("split_time_b_minus_a_s", c.split_time_difference);
  j.value("spike_b_minus_a_m", c.spike_difference);
  j.end_object();
  j.begin_object("image");
  j.value("compared", c.image_compared);
  j.value("note", c.image_note);
  j.value("failing_fraction", c.image_compared ? c.image.failing_fraction : kNaN);
  j.value("mean_error_255", c.image_compared ? c.image.mean_error : kNaN);
  j.value("max_error_255", c.image_compared ? double(c.image.max_error) : kNaN);
  j.value("matches", c.image_compared && c.image.matches());
  j.end_object();
  j.end_object();
  return j.take();
}

}  // namespace gs::analysis
