// libFuzzer target: the configuration reader (config/default.yaml format, sim::parse_configuration).
// A bad configuration must end in std::invalid_argument naming file:line:key; anything else
// escaping (another exception, a crash, a sanitizer report, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sim/batch/configuration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mpcb::sim::parse_configuration(text, "fuzz.yaml", {});
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
