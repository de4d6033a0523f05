#pragma once
/// Observed agents for the builder's tests.

#include "builder/observation.hpp"

namespace mpcb::builder::testing {

/// A vehicle at (s, d) driving along the reference line at vs.
inline AgentObservation car(int id, double s, double d, double vs) {
  AgentObservation a;
  a.id = id;
  a.s = s;
  a.d = d;
  a.vs = vs;
  return a;
}

}  // namespace mpcb::builder::testing
