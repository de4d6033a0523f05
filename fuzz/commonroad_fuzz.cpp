// libFuzzer target: the CommonRoad 2020a importer (commonroad::import_text). A bad file must end
// in ImportError naming file:line, element and id; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "commonroad/importer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mpcb::commonroad::import_text(text, "fuzz.xml");
  } catch (const mpcb::commonroad::ImportError&) {
  }
  return 0;
}
