#pragma once
/// Reads a CommonRoad 2020a scenario file with pugixml (../shared/COMMONROAD.md §1–5).
///
/// Strict: every malformed or unsupported input is an ImportError whose message is
///   "<file>:<line>: <element> <id>: <reason>"
/// (2018b files, broken references, duplicate ids, unequal bound vertex counts, a trajectory with a
/// gap, NaN or text that is no number, missing required elements, occupancy-set predictions). No
/// scenario is returned half-read. Accepted with a warning (Scenario::warnings): unknown
/// elements, late-entering obstacles (initial time > 0, outside the strict XSD but common in
/// converted recordings), predecessor lists that disagree with the successors, environment and
/// phantom obstacles (not part of CommonRoad's collision check; not imported).

#include <stdexcept>
#include <string>

#include "commonroad/cr_scenario.hpp"

namespace mpcb::commonroad {

class ImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads the file at `path`; throws ImportError (also when the file cannot be read).
Scenario import_file(const std::string& path);
/// Reads XML text; `source` names it in messages (as a file name would).
Scenario import_text(const std::string& text, const std::string& source);

}  // namespace mpcb::commonroad
