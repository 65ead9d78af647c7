// Loading a scenario: YAML text -> base: chain merged -> --set overrides -> schema tables ->
// cross-field checks -> a validated Scenario with its resolved YAML.
#pragma once

#include <string>
#include <vector>

#include "io/scenario.h"

namespace gs {

// Parses, resolves `base:`, applies overrides ("a.b.c=value", YAML-typed values), validates fully.
// Throws InputError whose what() lists EVERY problem found, one per line, each
// "FILE:LINE:COLUMN: message (allowed: ...)"; a problem of an override starts "--set a.b=v: ".
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from text; `display_name` stands for the file in messages, names the scenario (its
// stem) unless `name:` is given, and is the directory a relative `base:` resolves against.
Scenario load_scenario_text(const std::string& yaml, const std::string& display_name,
                            const std::vector<std::string>& overrides = {});

}  // namespace gs
