#include "app/cli_suggest.h"

#include <algorithm>
#include <vector>

namespace gs::app {
namespace {

// Levenshtein distance: insertions, deletions and substitutions, each one edit.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string unknown_subcommand_message(CLI::App& cli, const std::string& word) {
  if (word.empty() || word[0] == '-') return "";
  std::string names, nearest;
  std::size_t best = 3;  // more than two edits away is no suggestion
  for (const CLI::App* sub : cli.get_subcommands([](CLI::App*) { return true; })) {
    const std::string& name = sub->get_name();
    if (name == word) return "";
    names += (names.empty() ? "" : ", ") + name;
    const std::size_t d = edit_distance(word, name);
    if (d < best) {
      best = d;
      nearest = name;
    }
  }
  const std::string shown = word.size() > 40 ? word.substr(0, 40) + "..." : word;
  return "unknown subcommand '" + shown + "'" +
         (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") + " (subcommands: " + names +
         ")";
}

}  // namespace gs::app
