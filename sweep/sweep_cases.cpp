#include "sweep/sweep_cases.h"

#include <cstdlib>
#include <set>
#include <sstream>

#include "core/error.h"
#include "io/file_name.h"
#include "io/scenario_checks.h"
#include "io/scenario_fields.h"
#include "io/scenario_yaml.h"

namespace gs::sweep {
namespace {

struct Setting {
  std::string key, value;  // value as flow YAML
  SourceLocation where;
};

Setting setting_of(const std::string& key, const TreeNode& value) {
  return {key, emit_flow(value), value.where};
}

// Both numbers and equal, or the same text: 1e-5 names the case of 1.0e-5.
bool same_value(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
  return !a.empty() && !b.empty() && *end_a == '\0' && *end_b == '\0' && x == y;
}

// Each problem once, in the order found (many cases share one bad value).
struct ProblemLines {
  std::vector<std::string> lines;
  std::set<std::string> seen;
  void insert(const std::string& line) {
    if (seen.insert(line).second) lines.push_back(line);
  }
};

// The loader's "--set key=value: message" lines, placed where the sweep file gave the value; each
// line ends in `suffix`.
void add_case_problems(const std::string& text, const std::vector<Setting>& settings,
                       const std::string& suffix, ProblemLines& lines) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    for (const Setting& s : settings) {
      const std::string prefix = "--set " + s.key + "=" + s.value + ": ";
      if (line.compare(0, prefix.size(), prefix) == 0) {
        line = s.where.str() + ": " + s.key + "=" + s.value + ": " + line.substr(prefix.size());
        break;
      }
    }
    lines.insert(line + suffix);
  }
}

}  // namespace

SweepPlan plan_sweep(const SweepSpec& spec) {
  SweepPlan plan;
  plan.spec = spec;
  std::vector<Setting> common;
  for (const TreeEntry& e : spec.sets) common.push_back(setting_of(e.key, e.value));
  std::vector<const SweepAxis*> axes;
  for (const SweepAxis& a : spec.grid) axes.push_back(&a);
  for (const auto* list : {&spec.grid, &spec.zip})
    for (const SweepAxis& a : *list) plan.keys.push_back(a.key);
  // Odometer over the grid's axes (first slowest), then the zip's rows innermost.
  const std::size_t zip_rows = spec.zip.empty() ? 1 : spec.zip.front().values.size();
  std::vector<std::size_t> at(axes.size(), 0);
  ProblemLines problems;
  std::set<std::string> folders;
  while (true) {
    for (std::size_t row = 0; row < zip_rows; ++row) {
      std::vector<Setting> swept;
      for (std::size_t a = 0; a < axes.size(); ++a)
        swept.push_back(setting_of(axes[a]->key, axes[a]->values[at[a]]));
      for (const SweepAxis& z : spec.zip) swept.push_back(setting_of(z.key, z.values[row]));
      SweepCase c;
      std::vector<Setting> all = common;
      all.insert(all.end(), swept.begin(), swept.end());
      for (const Setting& s : swept) {
        c.values.emplace_back(s.key, s.value);
        c.id += (c.id.empty() ? "" : ",") + s.key + "=" + s.value;
      }
      if (c.id.empty()) c.id = "base";
      c.folder = sanitized_file_name(c.id);
      if (!folders.insert(c.folder).second)
        problems.insert(spec.path + ": two cases share the folder name '" + c.folder +
                        "' (values that differ only in characters a file name cannot hold)");
      for (const Setting& s : all) c.overrides.push_back(s.key + "=" + s.value);
      // The table reads each case's report.
      c.overrides.push_back("outputs.report=true");
      bool loaded = false;
      try {
        c.scenario = load_scenario(spec.base, c.overrides);
        loaded = true;
      } catch (const InputError& e) {
        add_case_problems(e.what(), all, "", problems);
      }
      // What validate checks beyond the values: stability limits and the body in the domain come
      // from the case's values together (dt against the spacing), so the line names the case.
      try {
        if (loaded) check_setup_located(c.scenario);
      } catch (const InputError& e) {
        add_case_problems(e.what(), all, " (case " + c.id + ")", problems);
      }
      plan.cases.push_back(std::move(c));
    }
    std::size_t a = axes.size();
    while (a > 0 && ++at[a - 1] == axes[a - 1]->values.size()) at[--a] = 0;
    if (a == 0) break;
  }
  if (!spec.reference.empty()) {
    for (std::size_t i = 0; i < plan.cases.size() && plan.reference < 0; ++i) {
      bool match = true;
      for (const TreeEntry& r : spec.reference)
        for (const auto& [key, value] : plan.cases[i].values)
          if (key == r.key && !same_value(value, emit_flow(r.value))) match = false;
      if (match) plan.reference = static_cast<int>(i);
    }
    if (plan.reference < 0)
      problems.insert(spec.reference.front().key_where.str() +
                      ": reference: no case has these values (each must be one of its key's "
                      "values in grid: or zip:)");
  }
  if (!problems.lines.empty()) throw InputError(schema::join(problems.lines, "\n"));
  return plan;
}

}  // namespace gs::sweep
