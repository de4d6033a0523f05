// libFuzzer target: the scenario file parser (scenarios/*.yaml format, sim::parse_scenario).
// A bad file must end in ScenarioError naming file:line:key; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scenario/scenario_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mpcb::sim::parse_scenario(text, "fuzz.yaml");
  } catch (const mpcb::sim::ScenarioError&) {
  }
  return 0;
}
