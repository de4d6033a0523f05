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

}  // namespace mpcb::sim
