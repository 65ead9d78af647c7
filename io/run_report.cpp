#include "io/run_report.h"

#include <cmath>
#include <cstdio>

#include "io/atomic_file.h"
#include "io/json_writer.h"

namespace gs {

RunReport report_run(const Simulation& sim, const RunRecord& record) {
  RunReport r;
  r.scenario = record.scenario;
  r.glasssim_version = record.glasssim_version;
  r.build = record.build;
  r.backend = sim.backend_name();
  r.command_line = record.command_line;
  r.particles = sim.count();
  r.steps = sim.step_index() - record.first_step;
  r.total_steps = sim.step_index();
  r.simulated_time_s = sim.time();
  r.wall_time_s = record.wall_time_s;
  r.steps_per_s = record.wall_time_s > 0 ? r.steps / record.wall_time_s : 0;
  r.particle_steps_per_s = r.steps_per_s * sim.count();
  r.time_scale = record.time_scale;
  r.realtime_ratio = record.realtime_ratio;
  r.pace_lag_max_s = record.pace_lag_max_s;
  r.pace_lag_max_at_s = record.pace_lag_max_at_s;
  r.warnings = record.warnings;
  if (record.interrupted) r.status = "interrupted";
  if (!record.failure.empty()) {
    r.status = "failed: " + record.failure;
    r.warnings.push_back(record.failure);
  }
  const StepStats stats = sim.stats();
  r.min_temperature = stats.min_temperature;
  r.max_temperature = stats.max_temperature;
  r.min_viscosity = stats.min_viscosity;
  r.max_viscosity = stats.max_viscosity;
  r.kinetic_energy = stats.kinetic_energy;
  r.rigid_fraction = sim.count() > 0 ? double(stats.frozen) / sim.count() : 0;
  r.rigid_pieces = stats.rigid_pieces;
  const double particle_steps = double(r.steps) * sim.count();
  r.rigid_particle_steps_fraction =
      particle_steps > 0 ? double(stats.rigid_particle_steps) / particle_steps : 0;
  const ViscositySolveStats& solve = stats.viscosity_solve;
  r.viscosity_solves = solve.solves;
  r.viscosity_iterations_mean = solve.mean_iterations();
  r.viscosity_iterations_max = solve.max_iterations;
  r.viscosity_residual = solve.last_residual;
  r.viscosity_residual_max = solve.max_residual;
  r.viscosity_unconverged = solve.unconverged;
  if (solve.unconverged > 0)
    r.warnings.push_back(std::to_string(solve.unconverged) +
                         " implicit viscosity solves stopped at "
                         "physics.viscosity.max_iterations without converging");
  if (stats.clamped > 0)
    r.warnings.push_back(std::to_string(stats.clamped) +
                         " particles had their VFT viscosity clamped to the explicit step's "
                         "working range [physics.viscosity.min, max]");
  r.dt_auto = sim.dt_auto();
  r.time_steps = sim.time_steps();
  r.pass_seconds = sim.pass_times();
  r.dump_path = record.dump_path;
  r.dump_frames = record.dump_frames;
  r.frames_written = record.frames_written;
  r.dump_time = record.dump_time;
  r.frame_time = record.frame_time;
  return r;
}

std::string run_report_json(const RunReport& report) {
  JsonWriter json;
  json.begin_object();
  json.value("scenario", report.scenario);
  json.value("glasssim_version", report.glasssim_version);
  json.value("build", report.build);
  json.value("backend", report.backend);
  json.value("command_line", report.command_line);
  json.value("status", report.status);
  json.value("particles", report.particles);
  json.value("steps", report.steps);
  json.value("total_steps", report.total_steps);
  json.value("simulated_time_s", report.simulated_time_s);
  json.value("wall_time_s", report.wall_time_s);
  json.value("steps_per_s", report.steps_per_s);
  json.value("particle_steps_per_s", report.particle_steps_per_s);
  json.value("time_scale", report.time_scale);
  json.value("realtime_ratio", report.realtime_ratio);
  if (report.time_scale > 0) {
    json.value("pace_lag_max_s", report.pace_lag_max_s);
    json.value("pace_lag_max_at_s", report.pace_lag_max_at_s);
  }
  json.begin_array("warnings");
  for (const auto& warning : report.warnings) json.value(nullptr, warning);
  json.end_array();
  json.value("min_temperature_degC", report.min_temperature);
  json.value("max_temperature_degC", report.max_temperature);
  json.value("min_viscosity_Pa_s", report.min_viscosity);
  json.value("max_viscosity_Pa_s", report.max_viscosity);
  json.value("kinetic_energy_J", report.kinetic_energy);
  json.value("rigid_fraction", report.rigid_fraction);
  json.value("rigid_pieces", report.rigid_pieces);
  json.value("rigid_particle_steps_fraction", report.rigid_particle_steps_fraction);
  if (report.viscosity_solves > 0) {
    json.begin_object("implicit_viscosity");
    json.value("solves", report.viscosity_solves);
    json.value("iterations_per_step_mean", report.viscosity_iterations_mean);
    json.value("iterations_per_step_max", report.viscosity_iterations_max);
    json.value("final_residual", report.viscosity_residual);
    json.value("final_residual_max", report.viscosity_residual_max);
    json.value("unconverged", report.viscosity_unconverged);
    json.end_object();
  }
  if (report.dt_auto) {
    json.begin_object("adaptive_dt");
    json.value("min_dt_s", report.time_steps.min_dt);
    json.value("mean_dt_s", report.time_steps.mean_dt());
    json.value("max_dt_s", report.time_steps.max_dt);
    json.begin_object("governed_by");
    for (const auto& [limit, steps] : report.time_steps.governed) json.value(limit.c_str(), steps);
    json.end_object();
    json.end_object();
  }
  json.begin_array("pass_seconds");
  for (const auto& [name, seconds] : report.pass_seconds) {
    json.begin_object();
    json.value("name", name);
    json.value("seconds", seconds);
    json.end_object();
  }
  json.end_array();
  json.begin_object("outputs");
  json.value("dump_path", report.dump_path);
  json.value("dump_frames", report.dump_frames);
  json.value("png_frames", report.frames_written);
  json.value("dump_wait_s", report.dump_time.total_s);
  json.value("dump_wait_longest_s", report.dump_time.longest_s);
  json.value("frame_wait_s", report.frame_time.total_s);
  json.value("frame_wait_longest_s", report.frame_time.longest_s);
  json.end_object();
  json.end_object();
  return json.take();
}

void write_run_report(const std::string& path, const RunReport& report) {
  write_file_atomically(path, run_report_json(report));
}

}  // namespace gs
