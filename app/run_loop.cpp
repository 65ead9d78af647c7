#include "app/run_loop.h"

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/dump_queue.h"
#include "app/frame_writer.h"
#include "app/interrupt.h"
#include "app/output_schedule.h"
#include "app/progress.h"
#include "app/scene_warnings.h"
#include "app/version.h"
#include "backends/backends.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/dump_checks.h"
#include "io/dump_hdf5.h"
#include "io/file_name.h"
#include "io/png_file.h"
#include "io/resume_check.h"
#include "io/run_report.h"
#include "io/scenario_checks.h"
#include "render/frame_maker.h"

namespace gs::app {
namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Creates the output directory and proves it writable before any step runs.
fs::path prepare_output_dir(const std::string& dir) {
  const fs::path path = dir.empty() ? fs::path(".") : fs::path(dir);
  ensure_output_directory(path.string());
  remove_stale_temporaries(path.string());  // a killed run's half-written files
  return path;
}

// Restores `sim` from the last frame of `dump`, after checking the whole dump in a child process
// (libhdf5 may crash on a damaged one) and that it was written by the same scene.
void restore_from_dump(const Scenario& scenario, const std::string& dump, Simulation& sim) {
  check_dump_in_child(dump);
  check_resume_compatible(scenario, dump);
  const Snapshot restart = read_dump_frame(dump, -1);
  const std::string frame =
      "--resume " + dump + ": its last frame (step " + std::to_string(restart.step) + "): ";
  std::string problem = restart_problem(restart);
  if (problem.empty())
    problem =
        outside_domain_problem(restart, scenario.physics.domain_min, scenario.physics.domain_max);
  if (!problem.empty()) throw InputError(frame + problem);
  try {
    sim.restore(restart);
  } catch (const InputError& e) {
    throw InputError(frame + e.what());
  }
}

}  // namespace

ToolDriver scripted_driver(const Scenario& scenario) {
  ToolDriver driver;
  driver.commands = [&scenario](double t) {
    return evaluate_tool_paths(scenario.tools, scenario.heat_passes, t);
  };
  driver.scripted = true;
  return driver;
}

int run_scenario(const Scenario& scenario, const ToolDriver& driver, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const fs::path out_dir =
      prepare_output_dir(options.out_dir.empty() ? scenario.outputs.directory : options.out_dir);
  check_setup_located(scenario);  // make_simulation checks it too, without the location
  std::unique_ptr<Simulation> sim = make_simulation(scenario);
  sim->set_tool_speed(fastest_tweezers_motion(scenario.tools).speed);

  // Before any thread of ours starts: the dump is checked in a forked child, and a fork copies
  // only the calling thread (a lock another one held would never be released in the child).
  if (!options.resume_dump.empty()) restore_from_dump(scenario, options.resume_dump, *sim);
  // PNGs are encoded and written on worker threads; declared before the dump, whose thread waits
  // for them, so that it outlives that thread.
  FrameWriter png_writer;
  std::optional<DumpQueue> dump;
  if (!options.resume_dump.empty()) {
    dump.emplace(DumpWriter::append(options.resume_dump));
  } else {
    dump.emplace(DumpWriter((out_dir / output_file_name(scenario.name, ".h5")).string(),
                            scenario.resolved_yaml, kVersion));
  }
  const std::string& dump_path = dump->path();

  const OutputSpec& outs = scenario.outputs;
  const bool frames_on =
      scenario.render.enabled && (outs.frame_every > 0 || outs.frame_interval > 0);
  const OutputSchedule schedule(outs, scenario.solver, frames_on);
  std::unique_ptr<render::FrameMaker> frames;
  if (frames_on) {
    ensure_output_directory((out_dir / "frames").string());
    remove_stale_temporaries((out_dir / "frames").string());
    frames = std::make_unique<render::FrameMaker>(scenario, scenario.render, scenario.camera,
                                                  scenario.light);
  }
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
  record.glasssim_version = kVersion;
  record.build = build_description(cuda_built());
  auto warn = [&](const std::string& warning) {
    record.warnings.push_back(warning);
    std::fprintf(stderr, "glasssim: warning: %s\n", warning.c_str());
  };
  for (const std::string& warning : scene_warnings(scenario, driver.scripted)) warn(warning);
  GripWatch grip_watch;

  const long long first = record.first_step;
  // A run that ends at solver.end_time (dt auto) counts its progress in time.
  const double end_time = scenario.solver.dt_auto ? scenario.solver.end_time : 0;
  Progress progress(first, scenario.solver.steps, sim->time(), end_time, options.quiet);
  // Every frame drawn so far, on disk.
  auto drain_frames = [&] {
    if (frames) write_frame(frames->finish());
    png_writer.finish();
  };
  // A run that ends early emits its final state at a step whose outputs may be written already.
  long long dumped_step = -1, drawn_step = -1;
  auto emit_outputs = [&](bool final_state) {
    const long long step = sim->step_index();
    const bool resumed_frame = !options.resume_dump.empty() && step == first;
    if (!resumed_frame && step != dumped_step &&
        (final_state || schedule.dump_due(step, sim->time()))) {
      const auto start = std::chrono::steady_clock::now();
      // Every PNG of an earlier step is on disk before this dump frame is, waited for on the
      // dump's thread: a run killed after the frame and resumed from it (which redraws the frame
      // of the resumed step) loses no PNG.
      if (frames) write_frame(frames->finish());
      dump->write(sim->snapshot(),
                  [&png_writer, pngs = png_writer.queued()] { png_writer.wait_done(pngs); });
      // Only `run` resumes from a dump, and only its tools are scripted; a driven run keeps its
      // coarse level (on the CPU a rebuild costs about as much as a step).
      if (driver.scripted) sim->mark_restart_point();
      dumped_step = step;
      record.dump_time.add(seconds_since(start));
    }
    if (frames && step != drawn_step && schedule.frame_due(step, sim->time())) {
      const auto start = std::chrono::steady_clock::now();
      drawn_step = step;
      write_frame(frames->submit(*sim));
      pending_frame = (out_dir / "frames" / frame_filename(step)).string();
      record.frame_time.add(seconds_since(start));
    }
  };

  int exit_code = 0;
  // The achieved pace is measured over the steps alone, from the first one's start to the last
  // one's end, as the driver paces them.
  const double first_time = sim->time();
  std::chrono::steady_clock::time_point steps_start, steps_end;
  const InterruptGuard interrupt;
  std::string interruption;  // the warning of an interrupted run
  try {
    if (first == 0 || !options.resume_dump.empty()) emit_outputs(schedule.done(first, sim->time()));
    while (!schedule.done(sim->step_index(), sim->time())) {
      if (interrupt.signal() != 0) {
        record.interrupted = true;
        interruption = std::string("interrupted by ") +
                       (interrupt.signal() == SIGINT ? "SIGINT" : "SIGTERM") + " at step " +
                       std::to_string(sim->step_index()) + "; --resume continues from there";
        record.warnings.push_back(interruption);
        exit_code = 128 + interrupt.signal();
        emit_outputs(true);
        break;
      }
      if (driver.keep_going && !driver.keep_going()) {
        record.warnings.push_back("run ended early by its driver at step " +
                                  std::to_string(sim->step_index()));
        emit_outputs(true);
        break;
      }
      if (sim->step_index() == first) {
        steps_start = std::chrono::steady_clock::now();
        if (driver.start) driver.start(sim->time());
      }
      sim->set_landing(schedule.next_landing(sim->time()));
      // Tools are where the driver puts them at the end of the step: gripped glass follows M there.
      const ToolCommands commands = driver.commands(sim->time() + sim->next_dt());
      const bool closing = grip_watch.closes(commands);
      sim->step(commands);
      steps_end = std::chrono::steady_clock::now();
      if (driver.time_scale > 0) {
        const double lag = std::chrono::duration<double>(steps_end - steps_start).count() -
                           (sim->time() - first_time) / driver.time_scale;
        if (lag > record.pace_lag_max_s) {
          record.pace_lag_max_s = lag;
          record.pace_lag_max_at_s = sim->time();
        }
      }
      if (driver.after_step) driver.after_step(*sim);
      const bool progress_due = progress.due(sim->step_index(), sim->time());
      StepStats stats;
      if (progress_due || closing) stats = sim->stats();
      if (closing) {
        const std::string warning =
            grip_watch.after_closing(stats, sim->time(), scenario.physics.grip_temperature);
        if (!warning.empty()) warn(warning);
      }
      const long long step = sim->step_index();
      const bool final_state = schedule.done(step, sim->time());
      if (final_state || schedule.dump_due(step, sim->time()) ||
          (frames && schedule.frame_due(step, sim->time())))
        emit_outputs(final_state);
      if (progress_due) progress.update(step, sim->time(), stats);
    }
    drain_frames();
    dump->finish();
  } catch (const std::exception& e) {
    record.failure = e.what();
    exit_code = 1;
    // The frames drawn and the dump frames queued before the failure are still written, as they
    // were without pipelining and the dump's thread; the first error is the one reported.
    try {
      drain_frames();
    } catch (const std::exception&) {
    }
    try {
      dump->finish();
    } catch (const std::exception&) {
    }
  }
  progress.done();
  const double steps_wall = std::chrono::duration<double>(steps_end - steps_start).count();

  record.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  record.frames_written = png_writer.written();
  record.time_scale = driver.time_scale;
  record.realtime_ratio = steps_wall > 0 ? (sim->time() - first_time) / steps_wall : 0;
  record.dump_frames = dump->frames();
  const RunReport report = report_run(*sim, record);
  // The first error is printed before anything else can fail.
  if (!record.failure.empty())
    std::fprintf(stderr, "glasssim: error: %s\n", record.failure.c_str());
  try {
    dump->close();
    if (outs.report) write_run_report((out_dir / "report.json").string(), report);
  } catch (const std::exception& e) {
    if (record.failure.empty()) throw;
    std::fprintf(stderr, "glasssim: then: %s\n", e.what());
  }
  if (!options.quiet) {
    std::fprintf(stderr,
                 "glasssim: %lld steps in %.2f s (%.0f steps/s, %.3g simulated s per wall s) on "
                 "%s\n",
                 report.steps, report.wall_time_s, report.steps_per_s, report.realtime_ratio,
                 report.backend.c_str());
    if (driver.time_scale > 0)
      std::fprintf(stderr,
                   "glasssim: paced to %.3g simulated s per wall s (%s); achieved %.3g over the "
                   "steps, the glass at most %.3g ms of wall time behind its pace\n",
                   driver.time_scale, driver.time_scale == 1 ? "real time" : "slow motion",
                   report.realtime_ratio, report.pace_lag_max_s * 1e3);
    const ViscositySolveStats solve = sim->stats().viscosity_solve;
    if (solve.solves > 0) std::fprintf(stderr, "glasssim: %s\n", describe(solve).c_str());
    if (report.dt_auto)
      std::fprintf(stderr, "glasssim: adaptive %s\n", report.time_steps.describe().c_str());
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
  if (report.status == "interrupted") std::fprintf(stderr, "glasssim: %s\n", interruption.c_str());
  return exit_code;
}

}  // namespace gs::app
