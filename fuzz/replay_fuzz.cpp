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

/// A directory of this process's own, removed when the process exits (the corpus replays in
/// ctest run one process per input set: each left one behind before).
struct Scratch {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("mpcb_replay_fuzz." + std::to_string(::getpid()));
  Scratch() { std::filesystem::create_directories(dir); }
  ~Scratch() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scratch scratch;
  const std::filesystem::path& dir = scratch.dir;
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
