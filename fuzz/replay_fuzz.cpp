// libFuzzer target: the report's readers of a results directory (report::load_summary and
// report::load_drive, a replay log). They read files, so the input is written to one first.
// Bad input must end in report::ResultsError; anything else is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "report/results.hpp"

namespace {

std::filesystem::path scratch() {
  const auto dir = std::filesystem::temp_directory_path() / ("mpcb_replay_fuzz." + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir = scratch();
  {
    std::ofstream f(dir / "summary.json", std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    mpcb::report::load_summary(dir);
  } catch (const mpcb::report::ResultsError&) {
  }
  try {
    mpcb::report::load_drive(dir / "summary.json", "SD_3");
  } catch (const mpcb::report::ResultsError&) {
  }
  return 0;
}
