// `glasssim render`: re-render frames of an HDF5 dump with other camera or render settings.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include "app/commands.h"
#include "app/frame_writer.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/dump_checks.h"
#include "io/dump_hdf5.h"
#include "io/png_file.h"
#include "io/scenario_yaml.h"
#include "render/frame_maker.h"

namespace gs::app {
namespace {

struct RenderArgs {
  std::string dump, out, frames, gl;
  std::vector<std::string> sets;
};

// "0,3,5-8" -> {0, 3, 5, 6, 7, 8}; negative numbers count from the end (-1 = last).
std::set<int> parse_frame_list(const std::string& list, int count) {
  std::set<int> frames;
  if (list.empty()) {
    for (int i = 0; i < count; ++i) frames.insert(i);
    return frames;
  }
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, comma - start);
    auto bad = [&] {
      return InputError("--frames '" + list + "': bad item '" + item +
                        "' (allowed: comma-separated frame numbers or ranges A-B, 0.." +
                        std::to_string(count - 1) + ", negative counts from the end)");
    };
    try {
      std::size_t used = 0;
      int a = std::stoi(item, &used);
      int b = a;
      if (used < item.size()) {
        if (item[used] != '-' || used == 0) throw bad();
        std::size_t used_b = 0;
        b = std::stoi(item.substr(used + 1), &used_b);
        if (used + 1 + used_b != item.size()) throw bad();
      }
      if (a < 0) a += count;
      if (b < 0) b += count;
      if (a < 0 || b >= count || a > b) throw bad();
      for (int i = a; i <= b; ++i) frames.insert(i);
    } catch (const std::logic_error&) {
      throw bad();
    }
    start = comma + 1;
  }
  return frames;
}

int render_dump(const RenderArgs& args) {
  check_dump_in_child(args.dump);
  const DumpContents info = read_dump_info(args.dump);
  std::vector<std::string> overrides = args.sets;
  if (!args.gl.empty()) overrides.push_back("render.gl=" + args.gl);
  const Scenario scenario = load_scenario_text(info.scenario_yaml, args.dump, overrides);
  const std::set<int> frames = parse_frame_list(args.frames, info.frames);
  const std::filesystem::path out =
      args.out.empty() ? std::filesystem::path(args.dump).parent_path() / "rendered"
                       : std::filesystem::path(args.out);
  ensure_output_directory(out.string());
  remove_stale_temporaries(out.string());
  render::FrameMaker maker(scenario, scenario.render, scenario.camera, scenario.light);
  FrameWriter writer;
  for (int frame : frames) {
    const Snapshot snapshot = read_dump_frame(args.dump, frame);
    render::Image image = maker.render(snapshot);
    writer.write((out / frame_filename(snapshot.step)).string(), image.width, image.height,
                 std::move(image.rgba));
  }
  writer.finish();
  std::fprintf(stderr, "glasssim: %d frames of %s rendered into %s (%s)\n", writer.written(),
               args.dump.c_str(), out.string().c_str(), maker.renderer().gl_renderer().c_str());
  return 0;
}

}  // namespace

void add_render_command(CLI::App& cli, Command& chosen) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* render = cli.add_subcommand(
      "render", "Re-render frames of an HDF5 dump, with other camera or render settings");
  render->add_option("dump", args->dump, "HDF5 dump written by glasssim run")
      ->type_name("DUMP.h5")
      ->required()
      ->check(CLI::ExistingFile);
  render
      ->add_option("--frames", args->frames,
                   "Dump frames to render: e.g. 0,4,10-12,-1 (default: all)")
      ->type_name("LIST");
  render->add_option("--out", args->out, "Output directory (default: DUMP's folder/rendered)")
      ->type_name("DIR");
  render->add_option("--gl", args->gl, "GL context (default: the dump's render.gl)")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}));
  render->add_option("--set", args->sets, "Override a scenario field, e.g. render.width=512")
      ->type_name("KEY=VALUE");
  render->callback([args, &chosen] { chosen = [args] { return render_dump(*args); }; });
}

}  // namespace gs::app
