// libFuzzer target: the readers of a run's results that `mpcb run --resume` and `mpcb merge`
// trust: summary.json (apps::parse_summary) and a drive's record (ResultsDir::parse_record).
// Bad input must end in std::invalid_argument; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "apps/summary_file.hpp"
#include "sim/batch/results_dir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mpcb::apps::parse_summary(text, "summary.json");
  } catch (const std::invalid_argument&) {
  }
  try {
    mpcb::sim::ResultsDir::parse_record(text, "SD", 3);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
