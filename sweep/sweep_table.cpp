#include "sweep/sweep_table.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "analysis/run_comparison.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/file_name.h"
#include "io/input_file.h"
#include "sweep/case_folder.h"

namespace gs::sweep {
namespace {

namespace fs = std::filesystem;

// A number (NaN when absent or undefined) or a text.
struct Cell {
  std::string text;
  double number = NAN;
  bool is_number = false;
};
Cell text(std::string t) {
  return {std::move(t), NAN, false};
}
Cell number(double v) {
  return {"", v, true};
}

std::string formatted(const Cell& c, const char* pattern) {
  if (!c.is_number) return c.text;
  if (!std::isfinite(c.number)) return "";
  char out[40];
  std::snprintf(out, sizeof out, pattern, c.number);
  return out;
}

const char* const kReportKeys[] = {"particles",
                                   "steps",
                                   "simulated_time_s",
                                   "wall_time_s",
                                   "steps_per_s",
                                   "particle_steps_per_s",
                                   "min_temperature_degC",
                                   "max_temperature_degC",
                                   "kinetic_energy_J"};
const char* const kOwnKeys[] = {"pieces", "first_split_s", "spike_m"};

std::string dump_of(const SweepPlan& plan, const SweepCase& c) {
  return (fs::path(case_dir(plan, c)) / output_file_name(c.scenario.name, ".h5")).string();
}

std::optional<YAML::Node> report_of(const SweepPlan& plan, const SweepCase& c) {
  std::string json;
  const fs::path path = fs::path(case_dir(plan, c)) / "report.json";
  if (!read_input_file(path.string(), std::size_t{1} << 24, json).empty()) return std::nullopt;
  try {
    return YAML::Load(json);
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string markdown_cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c == '\n' ? ' ' : c);
  return out;
}

SweepTables gather_tables(const SweepPlan& plan, const std::vector<CaseRun>& runs) {
  SweepTables t;
  t.header.push_back("case");
  for (const std::string& k : plan.keys) t.header.push_back(k);
  t.header.push_back("status");
  t.header.push_back("rank");
  for (const char* k : kReportKeys) t.header.push_back(k);
  for (const char* k : kOwnKeys) t.header.push_back(k);
  if (plan.reference >= 0)
    for (const char* k : kReferenceColumns) t.header.push_back(k);
  const analysis::FrameChoice& frame = plan.spec.frame;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const SweepCase& c = plan.cases[i];
    std::vector<Cell> row{text(c.id)};
    for (const auto& [key, value] : c.values) row.push_back(text(value));
    const std::optional<YAML::Node> report = report_of(plan, c);
    std::string status = report && (*report)["status"] ? (*report)["status"].as<std::string>()
                                                       : recorded_failure(plan, c);
    if (status.empty()) status = "not run";
    const bool completed = status == "completed";
    t.completed += completed;
    row.push_back(text(status));
    row.push_back(runs[i].resumed    ? text("earlier")
                  : runs[i].rank < 0 ? text("")
                                     : number(runs[i].rank));
    for (const char* k : kReportKeys) {
      const YAML::Node v = report ? (*report)[k] : YAML::Node();
      row.push_back(v && v.IsScalar() && v.Scalar() != "null" ? number(v.as<double>())
                                                              : number(NAN));
    }
    std::vector<double> own(std::size(kOwnKeys), NAN), ref(std::size(kReferenceColumns), NAN);
    if (completed) {
      try {
        const analysis::RunFigures f = analysis::run_figures(dump_of(plan, c), frame);
        own = {double(f.pieces), f.first_split_time, f.spike};
        if (plan.reference >= 0) {
          const analysis::Comparison m = analysis::compare_runs(
              dump_of(plan, plan.cases[plan.reference]), dump_of(plan, c), frame);
          ref = {m.shape.hausdorff,
                 m.shape.mean_distance,
                 m.shape.fraction_l2,
                 m.temperature.available ? m.temperature.l2 : NAN,
                 m.split_time_difference,
                 m.spike_difference,
                 m.image_compared ? m.image.mean_error : NAN,
                 m.image_compared ? m.image.failing_fraction : NAN};
        }
      } catch (const InputError& e) {
        row[plan.keys.size() + 1] = text(std::string("completed; metrics failed: ") + e.what());
      }
    }
    for (double v : own) row.push_back(number(v));
    if (plan.reference >= 0)
      for (double v : ref) row.push_back(number(v));
    std::vector<std::string> csv, md;
    for (const Cell& cell : row) {
      csv.push_back(formatted(cell, "%.9g"));
      md.push_back(formatted(cell, "%.4g"));
    }
    t.csv.push_back(std::move(csv));
    t.markdown.push_back(std::move(md));
  }
  return t;
}

void write_tables(const SweepPlan& plan, const SweepTables& t) {
  std::string csv, md;
  auto csv_line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i > 0) csv += ',';
      csv += csv_cell(cells[i]);
    }
    csv += "\n";
  };
  auto md_line = [&](const std::vector<std::string>& cells) {
    md += "|";
    for (const std::string& c : cells) {
      md += ' ';
      md += markdown_cell(c);
      md += " |";
    }
    md += "\n";
  };
  csv_line(t.header);
  for (const auto& r : t.csv) csv_line(r);
  md = "# Sweep " + plan.spec.path + " (base " + plan.spec.base + ")\n\n";
  if (plan.reference >= 0) md += "Metrics against case " + plan.cases[plan.reference].id + ".\n\n";
  md_line(t.header);
  md += "|";
  for (std::size_t i = 0; i < t.header.size(); ++i) md += " --- |";
  md += "\n";
  for (const auto& r : t.markdown) md_line(r);
  ensure_output_directory(plan.spec.out);
  write_file_atomically((fs::path(plan.spec.out) / "sweep.csv").string(), csv);
  write_file_atomically((fs::path(plan.spec.out) / "sweep.md").string(), md);
}

}  // namespace gs::sweep
