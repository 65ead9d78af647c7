// The schema table's read and write of each field go to the same struct member: changing one key
// with --set changes exactly that key of the resolved YAML, which then reads back unchanged.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <sstream>

#include "core/error.h"
#include "io/scenario_schema.h"
#include "io/scenario_yaml.h"

namespace gs {
namespace {

// Every scalar of a YAML tree by its dotted path (lists of scalars as one flow value).
void flatten(const YAML::Node& node, const std::string& path,
             std::map<std::string, std::string>& out) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it)
      flatten(it->second, path.empty() ? it->first.Scalar() : path + "." + it->first.Scalar(), out);
  } else {
    YAML::Emitter e;
    e << YAML::Flow << node;
    out[path] = e.c_str();
  }
}

std::map<std::string, std::string> leaves(const std::string& yaml) {
  std::map<std::string, std::string> out;
  flatten(YAML::Load(yaml), "", out);
  return out;
}

std::vector<std::string> split(const std::string& text, const std::string& separator) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t at; (at = text.find(separator, start)) != std::string::npos;
       start = at + separator.size())
    out.push_back(text.substr(start, at - start));
  out.push_back(text.substr(start));
  return out;
}

// Values to try for a field, all different from its current value `now`.
std::vector<std::string> candidates(const schema::Field<Scenario>& f, const YAML::Node& now) {
  auto number = [](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  };
  std::vector<std::string> out;
  if (f.type == "number" || f.type == "integer") {
    const double d = now.as<double>();
    for (double v : {d + 1, d - 1, d * 0.5, d * 2, 0.5, 2.0})
      if (v != d) out.push_back(number(v));
  } else if (f.type == "number or auto") {
    out.push_back(now.as<std::string>() == "auto" ? "1e-5" : "auto");
  } else if (f.type == "bool") {
    out.push_back(now.as<bool>() ? "false" : "true");
  } else if (f.type == "choice") {
    for (const std::string& name : split(f.allowed, ", "))
      if (name != now.as<std::string>()) out.push_back(name);
  } else if (f.type == "string") {
    out.push_back("changed");
  } else {
    const double x = now[0].as<double>();
    for (double v : {x + 0.001, x - 0.001, x * 0.5, 0.5})
      out.push_back("[" + number(v) + ", " + now[1].as<std::string>() + ", " +
                    now[2].as<std::string>() + "]");
  }
  return out;
}

TEST(ScenarioSchema, EveryFieldReadsAndWritesItsOwnMember) {
  const Scenario defaults = load_scenario_text("", "d.yaml");
  const std::map<std::string, std::string> before = leaves(defaults.resolved_yaml);
  const YAML::Node tree = YAML::Load(defaults.resolved_yaml);
  for (const schema::Field<Scenario>& f : schema::scenario_fields()) {
    // Lists: round-trip tests; quality sets other keys and is not written (quality_presets_test).
    if (f.type == "list" || f.key == "solver.end_time" || f.key == "quality") continue;
    YAML::Node now = YAML::Clone(tree);
    for (const std::string& part : split(f.key, ".")) now = now[part];
    bool changed = false;
    for (const std::string& value : candidates(f, now)) {
      Scenario s;
      try {
        s = load_scenario_text("", "d.yaml", {f.key + "=" + value});
      } catch (const InputError&) {
        continue;  // outside the range or a contradiction: try the next value
      }
      const std::map<std::string, std::string> after = leaves(s.resolved_yaml);
      for (const auto& [key, text] : after) {
        // A preset changes every material value it sets; nothing else changes more than its key.
        const bool may_change =
            key == f.key || (f.key == "material.preset" && key.rfind("material.", 0) == 0);
        if (!may_change) {
          EXPECT_EQ(text, before.at(key)) << "--set " << f.key << "=" << value;
        }
      }
      EXPECT_NE(after.at(f.key), before.at(f.key)) << f.key << "=" << value << " not written";
      EXPECT_EQ(load_scenario_text(s.resolved_yaml, "r.yaml").resolved_yaml, s.resolved_yaml)
          << f.key;
      changed = true;
      break;
    }
    EXPECT_TRUE(changed) << f.key << ": no candidate value loaded";
  }
}

}  // namespace
}  // namespace gs
