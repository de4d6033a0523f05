#pragma once
/// The reference line's curvature κ(s), written into the curvature block of the primitives that
/// have one (the ego models and the lateral primitives).

#include <optional>
#include <span>

#include "builder/observation.hpp"
#include "ocp/problem.hpp"

namespace mpcb::builder::driving {

class CurvatureWriter {
 public:
  /// Binds to the curvature block of member `member`; throws std::logic_error if it has none.
  CurvatureWriter(const ocp::Problem& problem, int member);
  /// The writer of the member's curvature block, or none when it has no such block.
  static std::optional<CurvatureWriter> find(const ocp::Problem& problem, int member);
  /// κ(s) from the observation's profile, its segments from kLookBehind behind the ego on.
  void write(const Observation& observation, std::span<double> parameters) const;

  /// [m] The block holds 8 segments; starting them a little behind the ego keeps every s a plan
  /// evaluates (it never reverses) inside the written window.
  static constexpr double kLookBehind = 50.0;

 private:
  explicit CurvatureWriter(int offset) : offset_(offset) {}
  int offset_;
};

}  // namespace mpcb::builder::driving
