#include "sweep/case_folder.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "io/atomic_file.h"
#include "io/input_file.h"

namespace gs::sweep {
namespace {

namespace fs = std::filesystem;

std::string case_record(const SweepPlan& plan, const SweepCase& c) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "case" << YAML::Value << c.id << YAML::Key << "base"
      << YAML::Value << fs::absolute(plan.spec.base).lexically_normal().string() << YAML::Key
      << "set" << YAML::Value << c.overrides << YAML::EndMap;
  return "# glasssim sweep: the case in this folder (docs/sweep.md)\n" + std::string(out.c_str()) +
         "\n";
}

std::string read_small(const fs::path& path) {
  std::string text;
  return read_input_file(path.string(), std::size_t{1} << 20, text).empty() ? text : "";
}

}  // namespace

std::string case_dir(const SweepPlan& plan, const SweepCase& c) {
  return (fs::path(plan.spec.out) / c.folder).string();
}

bool case_finished(const SweepPlan& plan, const SweepCase& c) {
  const fs::path dir = case_dir(plan, c);
  if (read_small(dir / "case.yaml") != case_record(plan, c)) return false;
  const std::string report = read_small(dir / "report.json");
  if (report.empty()) return false;
  try {
    const YAML::Node json = YAML::Load(report);  // JSON is YAML
    return json["status"] && json["status"].as<std::string>() == "completed";
  } catch (const YAML::Exception&) {
    return false;  // torn or not a report
  }
}

void prepare_case(const SweepPlan& plan, const SweepCase& c) {
  const fs::path dir = case_dir(plan, c);
  ensure_output_directory(dir.string());
  fs::remove(dir / "report.json");
  fs::remove(dir / "failure.txt");
  write_file_atomically((dir / "case.yaml").string(), case_record(plan, c));
}

void record_failure(const SweepPlan& plan, const SweepCase& c, const std::string& message) {
  write_file_atomically((fs::path(case_dir(plan, c)) / "failure.txt").string(), message + "\n");
}

std::string recorded_failure(const SweepPlan& plan, const SweepCase& c) {
  std::string text = read_small(fs::path(case_dir(plan, c)) / "failure.txt");
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

}  // namespace gs::sweep
