#include "sim/scenario/scenario.hpp"

namespace mpcb::sim {

const char* to_string(ScenarioKind kind) {
  switch (kind) {
    case ScenarioKind::kAL: return "AL";
    case ScenarioKind::kOA: return "OA";
    case ScenarioKind::kTI: return "TI";
    case ScenarioKind::kSD: return "SD";
  }
  return "?";
}

double Scenario::time_limit() const {
  switch (kind) {
    case ScenarioKind::kAL: return al().end_time;
    case ScenarioKind::kOA: return oa().time_limit;
    case ScenarioKind::kTI: return ti().time_limit;
    case ScenarioKind::kSD: return sd().time_limit;
  }
  return 0.0;
}

Scenario default_scenario(ScenarioKind kind) {
  Scenario s;
  s.kind = kind;
  s.name = to_string(kind);
  switch (kind) {
    case ScenarioKind::kAL: s.settings = AlSettings{}; break;
    case ScenarioKind::kOA: s.settings = OaSettings{}; break;
    case ScenarioKind::kTI: s.settings = TiSettings{}; break;
    case ScenarioKind::kSD: s.settings = SdSettings{}; break;
  }
  return s;
}

std::string scenario_name_problem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name.size() > 64) return "is longer than 64 characters";
  if (name.front() == '.') return "starts with '.'";
  for (const char c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) return "has a character other than A-Z a-z 0-9 _ - . (it names files)";
  }
  return "";
}

}  // namespace mpcb::sim
