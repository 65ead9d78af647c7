#include "sweep/sweep_file.h"

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "io/input_file.h"
#include "io/scenario_fields.h"

namespace gs::sweep {
namespace {

namespace fs = std::filesystem;
using schema::describe;
using schema::did_you_mean;
using schema::join;
using schema::Range;
using schema::read_integer;
using schema::read_number;

const std::vector<std::string> kKeys = {"base", "out",       "set",     "grid",
                                        "zip",  "reference", "compare", "jobs"};

bool is_scalar_or_flow_list(const TreeNode& v) {
  if (v.kind == TreeNode::Kind::kScalar) return true;
  if (v.kind != TreeNode::Kind::kSequence) return false;
  for (const TreeNode& item : v.items)
    if (item.kind != TreeNode::Kind::kScalar) return false;
  return true;
}

// A map of scenario keys to one value each (set:, reference:).
std::vector<TreeEntry> read_values(const TreeNode& node, const char* what, Problems& problems) {
  if (node.kind != TreeNode::Kind::kMap) {
    problems.add(node.where, std::string(what) + " must be a map of scenario keys to values, not " +
                                 describe(node) + " (allowed: {solver.dt: 1.0e-5, ...})");
    return {};
  }
  std::vector<TreeEntry> out;
  for (const TreeEntry& e : node.entries) {
    if (!is_scalar_or_flow_list(e.value))
      problems.add(e.value.where, std::string(what) + "." + e.key +
                                      " must be a value or a list of " + "values, not " +
                                      describe(e.value));
    else
      out.push_back(e);
  }
  return out;
}

// A map of scenario keys to lists of values (grid:, zip:).
std::vector<SweepAxis> read_axes(const TreeNode& node, const char* what, Problems& problems) {
  if (node.kind != TreeNode::Kind::kMap) {
    problems.add(node.where, std::string(what) + " must be a map of scenario keys to lists of " +
                                 "values, not " + describe(node) +
                                 " (allowed: {solver.dt: [2.0e-5, 1.0e-5], ...})");
    return {};
  }
  std::vector<SweepAxis> out;
  for (const TreeEntry& e : node.entries) {
    if (e.value.kind != TreeNode::Kind::kSequence || e.value.items.empty()) {
      problems.add(e.value.where, std::string(what) + "." + e.key +
                                      " must be a list of at least one value, not " +
                                      describe(e.value));
      continue;
    }
    for (const TreeNode& v : e.value.items)
      if (!is_scalar_or_flow_list(v))
        problems.add(v.where, std::string(what) + "." + e.key + ": a value must be a scalar or a " +
                                  "list of scalars, not " + describe(v));
    out.push_back({e.key, e.value.items});
  }
  return out;
}

void read_compare(const TreeNode& node, analysis::FrameChoice& frame, Problems& problems) {
  const std::string allowed = " (allowed: {frame: last}, {frame: N} or {time: T} in seconds)";
  if (node.kind != TreeNode::Kind::kMap || node.entries.size() != 1) {
    problems.add(node.where, "compare must be a map of one key, not " + describe(node) + allowed);
    return;
  }
  const TreeEntry& e = node.entries.front();
  if (e.key != "frame" && e.key != "time") {
    problems.add(e.key_where,
                 "unknown key compare." + e.key + did_you_mean(e.key, {"frame", "time"}) + allowed);
  } else if (e.key == "frame" && e.value.kind == TreeNode::Kind::kScalar &&
             e.value.scalar == "last") {
    frame.kind = analysis::FrameChoice::Kind::kLast;
  } else if (e.key == "frame") {
    long long index = 0;
    if (read_integer(e.value, "compare.frame", Range{0, 1e9}, index, problems)) {
      frame.kind = analysis::FrameChoice::Kind::kIndex;
      frame.index = static_cast<int>(index);
    }
  } else if (read_number(e.value, "compare.time", Range{0, 1e12}, frame.time, problems)) {
    frame.kind = analysis::FrameChoice::Kind::kTime;
  }
}

}  // namespace

SweepSpec load_sweep(const std::string& path) {
  std::string text;
  const std::string reason = read_input_file(path, kMaxScenarioBytes, text);
  if (!reason.empty()) throw InputError(path + ": cannot read the sweep file: " + reason);
  return load_sweep_text(text, path);
}

SweepSpec load_sweep_text(const std::string& yaml, const std::string& path) {
  Problems problems;
  problems.note_origin(path);
  const TreeNode root = parse_yaml(yaml, path, problems);
  SweepSpec spec;
  spec.path = path;
  spec.out = fs::path(path).stem().string() + "-sweep";
  if (problems.empty() && root.kind != TreeNode::Kind::kMap)
    problems.add(root.where,
                 "a sweep file is a map with base: and grid: or zip:, not " + describe(root));
  bool has_base = false;
  for (const TreeEntry& e : root.entries) {
    const TreeNode& v = e.value;
    if (e.key == "base" || e.key == "out") {
      if (v.kind != TreeNode::Kind::kScalar || v.scalar.empty()) {
        problems.add(v.where, e.key + " must be a path, not " + describe(v));
      } else if (e.key == "base") {
        has_base = true;
        const fs::path base(v.scalar);
        spec.base = base.is_absolute()
                        ? base.string()
                        : (fs::path(path).parent_path() / base).lexically_normal().string();
      } else {
        spec.out = v.scalar;
      }
    } else if (e.key == "set") {
      spec.sets = read_values(v, "set", problems);
    } else if (e.key == "grid") {
      spec.grid = read_axes(v, "grid", problems);
    } else if (e.key == "zip") {
      spec.zip = read_axes(v, "zip", problems);
    } else if (e.key == "reference") {
      spec.reference = read_values(v, "reference", problems);
    } else if (e.key == "compare") {
      read_compare(v, spec.frame, problems);
    } else if (e.key == "jobs") {
      long long jobs = 1;
      if (read_integer(v, "jobs", Range{1, kMaxJobs}, jobs, problems))
        spec.jobs = static_cast<int>(jobs);
    } else {
      problems.add(e.key_where, "unknown key '" + e.key + "'" + did_you_mean(e.key, kKeys) +
                                    " (allowed: " + join(kKeys, ", ") + ")");
    }
  }
  if (root.kind == TreeNode::Kind::kMap && !has_base)
    problems.add(root.where, "the sweep file has no base: (the scenario every case starts from)");
  for (std::size_t i = 1; i < spec.zip.size(); ++i)
    if (spec.zip[i].values.size() != spec.zip[0].values.size())
      problems.add(spec.zip[i].values.front().where,
                   "zip." + spec.zip[i].key + " has " + std::to_string(spec.zip[i].values.size()) +
                       " values, zip." + spec.zip[0].key + " " +
                       std::to_string(spec.zip[0].values.size()) +
                       " (zipped lists advance together: the same length)");
  // A key set twice would leave one of the settings unused.
  std::vector<std::pair<std::string, SourceLocation>> seen;
  auto note_key = [&](const std::string& key, const SourceLocation& where) {
    for (const auto& [k, w] : seen)
      if (k == key) problems.add(where, key + " is already set at " + w.str() + " (once only)");
    seen.emplace_back(key, where);
  };
  for (const TreeEntry& e : spec.sets) note_key(e.key, e.key_where);
  for (const auto* axes : {&spec.grid, &spec.zip})
    for (const SweepAxis& a : *axes) note_key(a.key, a.values.front().where);
  for (const TreeEntry& e : spec.reference) {
    bool swept = false;
    for (const auto* axes : {&spec.grid, &spec.zip})
      for (const SweepAxis& a : *axes) swept = swept || a.key == e.key;
    if (!swept)
      problems.add(e.key_where, "reference." + e.key + " is not a swept key (the reference names " +
                                    "a case by the values of grid: and zip: keys)");
  }
  if (!problems.empty()) throw InputError(problems.text());
  return spec;
}

}  // namespace gs::sweep
