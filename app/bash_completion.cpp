#include "app/bash_completion.h"

#include <cctype>
#include <stdexcept>
#include <vector>

#include "io/scenario_schema.h"

namespace gs::app {
namespace {

using schema::join;

// Free values: numbers and frame lists have nothing to complete.
const std::vector<std::string> kFreeTypes = {"INT", "UINT", "FLOAT", "LIST"};

std::string words_reply(const std::vector<std::string>& words) {
  return "COMPREPLY=($(compgen -W \"" + join(words, " ") + "\" -- \"$cur\"))";
}

// The words of a CLI::IsMember check ("{auto,cpu,cuda}"), if the option has one.
std::vector<std::string> member_words(CLI::Option* option) {
  for (int i = 0;; ++i) {
    CLI::Validator* check = nullptr;
    try {
      check = option->get_validator(i);
    } catch (const CLI::OptionNotFound&) {
      return {};
    }
    const std::string set = check->get_description();
    if (set.size() < 2 || set.front() != '{' || set.back() != '}') continue;
    std::vector<std::string> words;
    std::size_t start = 1;
    for (std::size_t comma = set.find(',', start); comma != std::string::npos;
         comma = set.find(',', start)) {
      words.push_back(set.substr(start, comma - start));
      start = comma + 1;
    }
    words.push_back(set.substr(start, set.size() - 1 - start));
    return words;
  }
}

bool is_upper_word(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!std::isupper(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

// Bash code that fills COMPREPLY with the values of `option`, from what it takes.
std::string value_action(CLI::Option* option, const std::string& where) {
  const std::vector<std::string> words = member_words(option);
  if (!words.empty()) return words_reply(words);
  const std::string full = option->get_type_name();
  const std::string type = full.substr(0, full.find(':'));
  if (type == "DIR") return "_glasssim_dirs";
  if (type == "FILE") return "_glasssim_files";
  if (type == "KEY=VALUE") return "_glasssim_keys";
  const std::size_t dot = type.rfind('.');
  if (dot != std::string::npos && is_upper_word(type.substr(0, dot)))
    return "_glasssim_files " + type.substr(dot + 1);
  for (const std::string& free : kFreeTypes)
    if (type == free) return ":";
  throw std::logic_error("bash completion: " + where + " takes '" + type +
                         "': give it a type_name saying what it takes (NAME.ext, FILE, DIR, "
                         "KEY=VALUE, LIST) or an IsMember check");
}

std::vector<std::string> names_of(const CLI::Option* option) {
  std::vector<std::string> names;
  for (const std::string& s : option->get_snames()) names.push_back("-" + s);
  for (const std::string& l : option->get_lnames()) names.push_back("--" + l);
  return names;
}

// The case branch of one subcommand: option values, option names, then its positionals by
// position (a repeatable last one repeats; past the last, the options).
std::string subcommand_branch(CLI::App& sub) {
  const std::string name = sub.get_name();
  std::string values, positionals, repeat;
  std::vector<std::string> options, value_options;
  int position = 0;
  for (CLI::Option* option : sub.get_options()) {
    if (option->get_group().empty()) continue;  // hidden: a command's call of itself (sweep)
    const std::string where = "glasssim " + name + " " + option->get_name();
    if (!option->nonpositional()) {
      const std::string action = value_action(option, where);
      positionals += "        " + std::to_string(position++) + ") " + action + " ;;\n";
      if (option->get_items_expected_max() > 1) repeat = action;
      continue;
    }
    const std::vector<std::string> names = names_of(option);
    options.insert(options.end(), names.begin(), names.end());
    if (option->get_items_expected_max() == 0) continue;  // a flag
    value_options.insert(value_options.end(), names.begin(), names.end());
    values +=
        "        " + join(names, " | ") + ") " + value_action(option, where) + "; return ;;\n";
  }
  std::string branch = "    " + name + ")\n";
  if (!values.empty()) branch += "      case $prev in\n" + values + "      esac\n";
  if (positionals.empty()) return branch + "      " + words_reply(options) + "\n      ;;\n";
  return branch + "      if [[ $cur == -* ]]; then\n        " + words_reply(options) +
         "\n        return\n      fi\n"
         "      case $(_glasssim_positionals $((i + 1)) \"" +
         join(value_options, " ") + "\") in\n" + positionals + "        *) " +
         (repeat.empty() ? words_reply(options) : repeat) + " ;;\n      esac\n      ;;\n";
}

// `--set` keys: every key of the scenario table, ready for its value.
std::string set_keys() {
  std::string keys;
  std::size_t line = 0;
  for (const schema::Field<Scenario>& f : schema::scenario_fields()) {
    const std::string word = f.key + "=";
    if (line + word.size() > 90) {
      keys += "\n    ";
      line = 0;
    }
    keys += (line ? " " : "") + word;
    line += word.size() + 1;
  }
  return keys;
}

}  // namespace

std::string bash_completion(CLI::App& cli) {
  std::vector<std::string> subcommands, top_options;
  std::string branches;
  for (CLI::App* sub : cli.get_subcommands([](CLI::App*) { return true; })) {
    subcommands.push_back(sub->get_name());
    branches += subcommand_branch(*sub);
  }
  for (const CLI::Option* option : cli.get_options()) {
    // The subcommand is then the first word that is not an option.
    if (option->get_items_expected_max() != 0)
      throw std::logic_error("bash completion: top-level option " + option->get_name() +
                             " takes a value; the script expects flags only before a subcommand");
    const std::vector<std::string> names = names_of(option);
    top_options.insert(top_options.end(), names.begin(), names.end());
  }
  return "# bash completion for glasssim: subcommands, options, and option values (choices, "
         "scenario keys,\n"
         "# files by kind). Generated from the command-line definition by "
         "app/bash_completion.cpp; do not edit.\n\n"
         "# Files with extension $1 (any file without one), and directories to descend into.\n"
         "_glasssim_files() {\n"
         "  local IFS=$'\\n'\n"
         "  compopt -o filenames 2>/dev/null\n"
         "  if [[ -n $1 ]]; then\n"
         "    COMPREPLY=($(compgen -d -- \"$cur\") $(compgen -f -X \"!*.$1\" -- \"$cur\"))\n"
         "  else\n"
         "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
         "  fi\n"
         "}\n\n"
         "_glasssim_dirs() {\n"
         "  local IFS=$'\\n'\n"
         "  compopt -o filenames 2>/dev/null\n"
         "  COMPREPLY=($(compgen -d -- \"$cur\"))\n"
         "}\n\n"
         "_glasssim_keys() {\n"
         "  compopt -o nospace 2>/dev/null\n"
         "  COMPREPLY=($(compgen -W \"\n    " +
         set_keys() +
         "\" -- \"$cur\"))\n"
         "}\n\n"
         "# How many positionals precede the cursor, from word $1 on; $2: the options taking a "
         "value.\n"
         "_glasssim_positionals() {\n"
         "  local j n=0 skip=\"\"\n"
         "  for ((j = $1; j < COMP_CWORD; j++)); do\n"
         "    if [[ ${COMP_WORDS[j]} == = ]]; then\n"
         "      skip=1\n"
         "    elif [[ -n $skip ]]; then\n"
         "      skip=\"\"\n"
         "    elif [[ \" $2 \" == *\" ${COMP_WORDS[j]} \"* ]]; then\n"
         "      skip=1\n"
         "    elif [[ ${COMP_WORDS[j]} != -* ]]; then\n"
         "      n=$((n + 1))\n"
         "    fi\n"
         "  done\n"
         "  echo $n\n"
         "}\n\n"
         "_glasssim() {\n"
         "  local cur=${COMP_WORDS[COMP_CWORD]} prev=\"\" sub=\"\" eq=\"\" i\n"
         "  ((COMP_CWORD > 0)) && prev=${COMP_WORDS[COMP_CWORD - 1]}\n"
         "  # --option=value: bash splits the word at '=' where COMP_WORDBREAKS has it.\n"
         "  if [[ $cur == = ]]; then\n"
         "    cur=\"\" eq=1\n"
         "  elif [[ $prev == = ]] && ((COMP_CWORD > 1)); then\n"
         "    prev=${COMP_WORDS[COMP_CWORD - 2]} eq=1\n"
         "  elif [[ $cur == *=* ]]; then\n"
         "    prev=${cur%%=*} cur=${cur#*=} eq=1\n"
         "  fi\n"
         "  [[ -n $eq && $prev != -* ]] && return 0  # the value of a --set KEY=VALUE\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
         "    case ${COMP_WORDS[i]} in\n"
         "      -* | =) ;;\n"
         "      *)\n"
         "        sub=${COMP_WORDS[i]}\n"
         "        break\n"
         "        ;;\n"
         "    esac\n"
         "  done\n"
         "  case $sub in\n"
         "    \"\")\n"
         "      if [[ $cur == -* ]]; then\n"
         "        " +
         words_reply(top_options) +
         "\n"
         "      else\n"
         "        " +
         words_reply(subcommands) +
         "\n"
         "      fi\n"
         "      ;;\n" +
         branches +
         "  esac\n"
         "}\n\n"
         "complete -F _glasssim glasssim\n";
}

}  // namespace gs::app
