#include "io/scenario_yaml.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "io/input_file.h"
#include "io/quality_presets.h"
#include "io/scenario_checks.h"
#include "io/scenario_schema.h"

namespace gs {
namespace {

namespace fs = std::filesystem;

std::string canonical_name(const fs::path& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? path.lexically_normal().string() : canonical.string();
}

// Pairs of keys that say the same thing in two units: the run length (steps or end_time) and the
// dump and frame cadences (every so many steps or every so many simulated seconds). Whichever one
// of a pair a file (or --set) gives replaces both of what came before, so only a file giving both
// at once contradicts itself.
struct KeyPair {
  const char* section;
  const char* first;
  const char* second;
};
constexpr KeyPair kReplacingPairs[] = {{"solver", "steps", "end_time"},
                                       {"outputs", "dump_every", "dump_interval"},
                                       {"outputs", "frame_every", "frame_interval"}};

void drop_replaced_pairs(TreeNode& below, const TreeNode& above) {
  for (const KeyPair& k : kReplacingPairs) {
    const TreeNode* section = above.find(k.section);
    TreeNode* old_section = below.find(k.section);
    if (section == nullptr || old_section == nullptr) continue;
    if (section->find(k.first) == nullptr && section->find(k.second) == nullptr) continue;
    old_section->erase(k.first);
    old_section->erase(k.second);
  }
}

// `body` (one body) and `bodies` (several) are two forms of the scene's glass: a file that gives
// `bodies` replaces its base's `body` (and, a list, its `bodies`); one that gives `body` merges it
// with the base's `body` and replaces its `bodies`.
void drop_replaced_bodies(TreeNode& below, const TreeNode& above) {
  if (above.find("bodies") != nullptr) below.erase("body");
  if (above.find("body") != nullptr) below.erase("bodies");
}

// Replaces root by its base chain merged under it; `chain` holds the files being loaded.
TreeNode resolve_base(TreeNode root, const std::string& origin, std::vector<std::string>& chain,
                      Problems& problems) {
  const TreeNode* found = root.find("base");
  if (root.kind != TreeNode::Kind::kMap || found == nullptr) return root;
  const TreeNode base = *found;
  root.erase("base");
  std::string relative;
  if (!schema::read_string(base, "base", relative, problems)) return root;

  const fs::path file = (fs::path(origin).parent_path() / relative).lexically_normal();
  const std::string canonical = canonical_name(file);
  if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
    std::vector<std::string> cycle = chain;
    cycle.push_back(canonical);
    problems.add(base.where, std::string("base: '") + excerpt(relative) +
                                 "' makes a cycle: " + schema::join(cycle, " -> ") +
                                 " (allowed: a chain of bases that never repeats a file)");
    return root;
  }
  std::string text;
  const std::string reason = read_input_file(file.string(), kMaxScenarioBytes, text);
  if (!reason.empty()) {
    const bool has_allowed = reason.find("(allowed:") != std::string::npos;
    problems.add(base.where, std::string("base: cannot read '") + excerpt(file.string()) +
                                 "': " + reason +
                                 (has_allowed ? "" : " (allowed: a path relative to this file)"));
    return root;
  }
  problems.note_origin(file.string());
  chain.push_back(canonical);
  TreeNode below =
      resolve_base(parse_yaml(text, file.string(), problems), file.string(), chain, problems);
  chain.pop_back();
  if (below.kind == TreeNode::Kind::kNull) return root;
  if (below.kind != TreeNode::Kind::kMap) {
    problems.add(below.where, "expected a map of scenario keys, got " + schema::describe(below));
    return root;
  }
  below.erase("name");  // a scenario's name is its own, never its base's
  drop_replaced_pairs(below, root);
  drop_replaced_bodies(below, root);
  merge_tree(below, root);
  return below;
}

void apply_overrides(TreeNode& root, const std::vector<std::string>& overrides,
                     Problems& problems) {
  for (const std::string& text : overrides) {
    const std::string path = apply_override(root, text, problems);
    for (const KeyPair& k : kReplacingPairs) {
      TreeNode* section = root.find(k.section);
      if (section == nullptr) continue;
      const std::string prefix = std::string(k.section) + ".";
      if (path == prefix + k.first) section->erase(k.second);
      if (path == prefix + k.second) section->erase(k.first);
    }
  }
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text;
  const std::string reason = read_input_file(path, kMaxScenarioBytes, text);
  if (!reason.empty()) throw InputError(path + ": cannot read scenario file: " + reason);
  return load_scenario_text(text, path, overrides);
}

Scenario load_scenario_text(const std::string& yaml, const std::string& display_name,
                            const std::vector<std::string>& overrides) {
  Problems problems;
  problems.note_origin(display_name);
  std::vector<std::string> chain = {canonical_name(display_name)};
  TreeNode root =
      resolve_base(parse_yaml(yaml, display_name, problems), display_name, chain, problems);
  if (root.kind == TreeNode::Kind::kNull) {
    root = schema::map_node();
    root.where = {display_name, 1, 1};
  }
  if (root.kind == TreeNode::Kind::kMap) {
    apply_quality(root, overrides, problems);
    apply_overrides(root, overrides, problems);
  }

  Scenario s;
  s.source_path = display_name;
  s.name = fs::path(display_name).stem().string();
  schema::read_table(schema::scenario_fields(), root, "", s, problems);
  check_scenario(s, root, problems);
  if (!problems.empty()) throw InputError(problems.text());
  s.setup_origins = setup_origins(root);
  s.resolved_yaml = emit_yaml(write_table(schema::scenario_fields(), s),
                              "glasssim scenario '" + s.name +
                                  "' resolved: base files, preset, defaults and --set applied");
  return s;
}

}  // namespace gs
