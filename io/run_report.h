// The run report: one JSON file per run with what ran, how fast, the extremes reached and what was
// written, so scripts (bench, trade-off tables, CI) read results without parsing stderr.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/simulation.h"

namespace gs {

// Wall time the run loop spent on one kind of output, waits included.
struct OutputTime {
  int count = 0;         // [-] outputs
  double total_s = 0;    // [s]
  double longest_s = 0;  // [s] the longest one
  void add(double seconds) {
    ++count;
    total_s += seconds;
    if (seconds > longest_s) longest_s = seconds;
  }
};

struct RunReport {
  std::string scenario;             // scenario name
  std::string glasssim_version;     // version of the glasssim that ran
  std::string build;                // build type, compiler, CUDA built in or not
  std::string backend;              // Simulation::backend_name()
  std::string command_line;         // how glasssim was invoked
  int particles = 0;                // [-]
  long long steps = 0;              // [-] steps taken by this invocation
  long long total_steps = 0;        // [-] step index reached (a resumed run counts from 0)
  double simulated_time_s = 0;      // [s] simulated time reached
  double wall_time_s = 0;           // [s] this invocation
  double steps_per_s = 0;           // [1/s] steps / wall_time_s
  double particle_steps_per_s = 0;  // [1/s] steps_per_s * particles
  double time_scale = 0;            // [-] simulated s per wall s replay/live paced to; 0: unpaced
  double realtime_ratio = 0;        // [-] simulated s per wall s achieved over the steps
  // Paced runs (time_scale > 0) only: the most the glass trailed the wall clock at a step's end
  // (wall seconds since the first step began less simulated seconds since then / time_scale;
  // paced, about one step and its computation), and the simulated time it did so at.
  double pace_lag_max_s = 0;          // [s] 0: it never trailed
  double pace_lag_max_at_s = 0;       // [s]
  std::vector<std::string> warnings;  // in the order they were raised
  double min_temperature = 0;         // [degC] at the end of the run
  double max_temperature = 0;         // [degC]
  double min_viscosity = 0;           // [Pa s] after clamping
  double max_viscosity = 0;           // [Pa s]
  double kinetic_energy = 0;          // [J] at the end of the run
  double rigid_fraction = 0;          // [-] frozen (rigid) particles / all, at the end of the run
  int rigid_pieces = 0;               // [-] connected rigid pieces at the end of the run
  // [-] rigid particle-steps / all particle-steps of this invocation: the share of the glass's
  // steps that took no fluid force (docs/performance.md: what that saves)
  double rigid_particle_steps_fraction = 0;
  // Implicit viscosity (physics.viscosity.solver: implicit); the object is left out when 0 solves.
  long long viscosity_solves = 0;        // [-] solves of this run
  double viscosity_iterations_mean = 0;  // [-] CG iterations per step
  int viscosity_iterations_max = 0;      // [-] the most in one step
  double viscosity_residual = 0;         // [-] final |r| / |v_ref| of the last solve
  double viscosity_residual_max = 0;     // [-] the largest final |r| / |v_ref|
  long long viscosity_unconverged = 0;   // [-] solves that stopped at max_iterations
  // The steps' dt (solver.dt: auto); the object is left out with a fixed dt.
  bool dt_auto = false;
  TimeStepRecord time_steps;  // min / mean / max dt and how often each limit set it
  std::vector<std::pair<std::string, double>> pass_seconds;  // [s] per pass, in step order
  std::string dump_path;                                     // "" when no dump was written
  int dump_frames = 0;                                       // [-] complete frames in the dump
  int frames_written = 0;                                    // [-] PNG frames
  OutputTime dump_time;   // wall time the steps waited for dumps (the snapshot; HDF5 is a thread's)
  OutputTime frame_time;  // wall time the steps waited for frames (rendering; PNGs are threads')
  std::string status = "completed";  // "interrupted" (SIGINT, SIGTERM), or "failed: <error>"
};

// What only the run loop knows about a run; report_run() adds what the simulation tells.
struct RunRecord {
  std::string scenario;               // scenario name
  std::string command_line;           // how glasssim was invoked
  std::string dump_path;              // "" when no dump was written
  long long first_step = 0;           // [-] step index the invocation started from (resume)
  double wall_time_s = 0;             // [s] this invocation
  int dump_frames = 0;                // [-] complete frames in the dump
  int frames_written = 0;             // [-] PNG frames
  double time_scale = 0;              // [-] simulated s per wall s the driver paced to; 0: unpaced
  double realtime_ratio = 0;          // [-] simulated s per wall s achieved over the steps
  double pace_lag_max_s = 0;          // [s] see RunReport
  double pace_lag_max_at_s = 0;       // [s]
  OutputTime dump_time;               // snapshots queued for the dump (the loop's part)
  OutputTime frame_time;              // frames submitted and PNGs queued
  std::vector<std::string> warnings;  // raised by the loop, in order
  std::string failure;                // the error that ended the run; "" when it completed
  bool interrupted = false;           // stopped by SIGINT / SIGTERM (status "interrupted")
  std::string glasssim_version;       // version of the glasssim that ran
  std::string build;                  // build type, compiler, CUDA built in or not
};

// The report of a run that has ended with `sim` in its final state: counts, rates, extremes and
// pass times from the simulation, the rest from `record`. The failure, when there is one, becomes
// the status and follows the loop's warnings; a clamped viscosity adds a warning last.
RunReport report_run(const Simulation& sim, const RunRecord& record);

// The report as JSON text: UTF-8, two-space indent, keys in a fixed order, units in the key names,
// and non-finite numbers as null (JSON has no NaN or infinity).
std::string run_report_json(const RunReport& report);

// Writes run_report_json(report) to `path` atomically. Throws RunError naming the path.
void write_run_report(const std::string& path, const RunReport& report);

}  // namespace gs
