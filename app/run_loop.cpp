#include "app/run_loop.h"

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/frame_writer.h"
#include "app/progress.h"
#include "app/version.h"
#include "backends/backends.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/dump_hdf5.h"
#include "io/png_file.h"
#include "io/resume_check.h"
#include "io/run_report.h"
#include "render/frame_maker.h"

namespace gs::app {
namespace fs = std::filesystem;

namespace {

// Creates the output directory and proves it writable before any step runs.
fs::path prepare_output_dir(const std::string& dir) {
  const fs::path path = dir.empty() ? fs::path(".") : fs::path(dir);
  ensure_output_directory(path.string());
  return path;
}

}  // namespace

ToolDriver scripted_driver(const Scenario& scenario) {
  ToolDriver driver;
  driver.commands = [&scenario](double t) {
    return evaluate_tool_paths(scenario.tools, scenario.heat_passes, t);
  };
  return driver;
}

int run_scenario(const Scenario& scenario, const ToolDriver& driver, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const fs::path out_dir =
      prepare_output_dir(options.out_dir.empty() ? scenario.outputs.directory : options.out_dir);
  std::unique_ptr<Simulation> sim = make_simulation(scenario);

  std::optional<DumpWriter> dump;
  std::string dump_path;
  if (!options.resume_dump.empty()) {
    check_resume_compatible(scenario, options.resume_dump);
    sim->restore(read_dump_frame(options.resume_dump, -1));
    dump.emplace(DumpWriter::append(options.resume_dump));
    dump_path = options.resume_dump;
  } else {
    dump_path = (out_dir / (scenario.name + ".h5")).string();
    dump.emplace(dump_path, scenario.resolved_yaml, kVersion);
  }

  const OutputSpec& outs = scenario.outputs;
  const bool frames_on = scenario.render.enabled && outs.frame_every > 0;
  std::unique_ptr<render::FrameMaker> frames;
  if (frames_on) {
    ensure_output_directory((out_dir / "frames").string());
    frames = std::make_unique<render::FrameMaker>(scenario, scenario.render, scenario.camera,
                                                  scenario.light);
  }
  FrameWriter png_writer;
  // Frames are pipelined (render::FrameMaker::submit): a frame's PNG is queued when the next frame
  // is submitted, the last one after the loop. `pending_frame` is the path of the one in flight.
  std::string pending_frame;
  auto write_frame = [&](std::optional<render::Image> image) {
    if (image) png_writer.write(pending_frame, image->width, image->height, std::move(image->rgba));
  };

  RunRecord record;
  record.scenario = scenario.name;
  record.command_line = options.command_line;
  record.dump_path = dump_path;
  record.first_step = sim->step_index();

  const long long first = record.first_step;
  const long long last = scenario.solver.steps;
  Progress progress(first, last, options.quiet);
  auto emit_outputs = [&](bool final_state) {
    const long long step = sim->step_index();
    const bool resumed_frame = !options.resume_dump.empty() && step == first;
    if (!resumed_frame && (final_state || (outs.dump_every > 0 && step % outs.dump_every == 0)))
      dump->write_frame(sim->snapshot());
    if (frames && step % outs.frame_every == 0) {
      write_frame(frames->submit(*sim));
      pending_frame = (out_dir / "frames" / frame_filename(step / outs.frame_every)).string();
    }
  };

  int exit_code = 0;
  try {
    if (first == 0) emit_outputs(last == 0);
    while (sim->step_index() < last) {
      if (driver.keep_going && !driver.keep_going()) {
        record.warnings.push_back("run ended early by its driver at step " +
                                  std::to_string(sim->step_index()));
        emit_outputs(true);
        break;
      }
      // Tools are where the driver puts them at the end of the step: gripped glass follows M there.
      sim->step(driver.commands(sim->time() + scenario.solver.dt));
      const bool progress_due = progress.due(sim->step_index());
      StepStats stats;
      if (driver.after_step || progress_due) stats = sim->stats();
      if (driver.after_step) driver.after_step(stats);
      const bool final_state = sim->step_index() == last;
      const long long step = sim->step_index();
      if (final_state || (outs.dump_every > 0 && step % outs.dump_every == 0) ||
          (frames && step % outs.frame_every == 0))
        emit_outputs(final_state);
      if (progress_due) progress.update(step, sim->time(), stats);
    }
    if (frames) write_frame(frames->finish());
    png_writer.finish();
  } catch (const std::exception& e) {
    record.failure = e.what();
    exit_code = 1;
    // The frames drawn before the failure are still written, as they were without pipelining;
    // the first error is the one reported.
    try {
      if (frames) write_frame(frames->finish());
      png_writer.finish();
    } catch (const std::exception&) {
    }
  }
  progress.done();

  record.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  record.frames_written = png_writer.written();
  record.dump_frames = dump->frames();
  const RunReport report = report_run(*sim, record);
  if (outs.report) write_run_report((out_dir / "report.json").string(), report);
  if (!options.quiet) {
    std::fprintf(stderr, "glasssim: %lld steps in %.2f s (%.0f steps/s) on %s\n", report.steps,
                 report.wall_time_s, report.steps_per_s, report.backend.c_str());
    const ViscositySolveStats solve = sim->stats().viscosity_solve;
    if (solve.solves > 0) std::fprintf(stderr, "glasssim: %s\n", describe(solve).c_str());
    std::fprintf(stderr, "glasssim: dump %s, %d frames in %s, report %s\n", dump_path.c_str(),
                 report.frames_written, (out_dir / "frames").string().c_str(),
                 (out_dir / "report.json").string().c_str());
    if (frames)
      std::fprintf(stderr,
                   "glasssim: frames splatted on %s, drawn by %s (%s, %s march), %d PNG encoders\n",
                   frames->volume_path(), frames->renderer().gl_renderer().c_str(),
                   frames->renderer().gl_provider().c_str(), frames->renderer().march_shader_name(),
                   png_writer.workers());
  }
  if (exit_code != 0) std::fprintf(stderr, "glasssim: error: %s\n", report.status.c_str());
  return exit_code;
}

}  // namespace gs::app
