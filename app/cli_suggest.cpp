#include "app/cli_suggest.h"

#include <vector>

#include "io/scenario_fields.h"

namespace gs::app {

std::string unknown_subcommand_message(CLI::App& cli, const std::string& word) {
  if (word.empty() || word[0] == '-') return "";
  std::vector<std::string> names;
  for (const CLI::App* sub : cli.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == word) return "";
    names.push_back(sub->get_name());
  }
  const std::string nearest = schema::closest_word(word, names);
  const std::string shown = word.size() > 40 ? word.substr(0, 40) + "..." : word;
  return "unknown subcommand '" + shown + "'" +
         (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") +
         " (subcommands: " + schema::join(names, ", ") + ")";
}

}  // namespace gs::app
