#pragma once
/// Reading scenario files (YAML, see scenarios/*.yaml and docs/simulator.md for the keys).
/// Every key is optional and defaults to the values of docs/scenarios.md (sim/scenario/scenario.hpp),
/// except `scenario` (AL, OA, TI or SD).
/// Unknown keys, wrong types and out-of-range values are errors: ScenarioError, whose message is
/// "<file>:<line>:<column>: <dotted.key>: <what is wrong>".

#include <stdexcept>
#include <string>

#include "sim/scenario/scenario.hpp"

namespace mpcb::sim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads a scenario file.
Scenario load_scenario(const std::string& path);
/// Parses scenario text; `file_name` only appears in error messages.
Scenario parse_scenario(const std::string& text, const std::string& file_name = "<string>");
/// default_scenario(kind) as read from a file naming only its kind: with its definition hash.
Scenario builtin_scenario(ScenarioKind kind);

}  // namespace mpcb::sim
