// The curvature block of a primitive's parameters, and writing a CurvatureProfile into it.
#include <stdexcept>

#include "primitives/detail/math.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::primitives {

using detail::kCurvatureParameters;
using detail::kCurvatureStarts;
using detail::kCurvatureValues;
using detail::kMaxCurvatureSegments;

int add_curvature_parameters(ocp::Primitive& primitive, const Config& config) {
  // Added in the layout of detail::curvature(): [w, s_1 … s_7, κ_0 … κ_7], contiguous.
  const int first = primitive.add_parameter("kappa_width", config.reference_line.curvature_smoothing);
  for (int i = 1; i < kMaxCurvatureSegments; ++i) {
    primitive.add_parameter("s_" + std::to_string(i), 0.0);
  }
  for (int i = 0; i < kMaxCurvatureSegments; ++i) {
    primitive.add_parameter("kappa_" + std::to_string(i), 0.0);
  }
  return first;
}

CurvatureSlots curvature_slots(const ocp::Problem& problem) {
  CurvatureSlots slots;
  const auto members = problem.members();
  const auto defs = problem.primitive().members();
  for (std::size_t m = 0; m < members.size(); ++m) {
    const auto& names = defs[m]->parameter_names;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] != "kappa_width") continue;
      if (slots.count == CurvatureSlots::kMaxMembers) {
        throw std::invalid_argument("[mpcb::primitives::curvature_slots] more than " +
                                    std::to_string(CurvatureSlots::kMaxMembers) +
                                    " primitives with a curvature block in " +
                                    problem.primitive().describe());
      }
      slots.offsets[static_cast<std::size_t>(slots.count++)] =
          members[m].parameter_offset + static_cast<int>(i);
    }
  }
  return slots;
}

namespace {

/// Throws std::invalid_argument if s_start and kappa differ in size or s_start does not increase.
void check_profile(const CurvatureProfile& profile) {
  const std::size_t n = profile.s_start.size();
  if (profile.kappa.size() != n) {
    throw std::invalid_argument(
        "[mpcb::primitives::set_curvature] the curvature profile has " + std::to_string(n) +
        " segment starts but " + std::to_string(profile.kappa.size()) + " curvatures");
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(profile.s_start[i] > profile.s_start[i - 1])) {
      throw std::invalid_argument("[mpcb::primitives::set_curvature] segment starts must increase (s_start[" +
                                  std::to_string(i) + "])");
    }
  }
}

/// Whether the segments from the one in force at s_from on all fit into a block.
bool window_fits(const CurvatureProfile& profile, double s_from) {
  const std::size_t n = profile.s_start.size();
  return n == 0 || n - profile.segment_at(s_from) <= static_cast<std::size_t>(kMaxCurvatureSegments);
}

/// Writes the segments from the one in force at s_from on into one block (the last one written
/// extends to infinity).
void fill_block(double* p, const CurvatureProfile& profile, double s_from) {
  const std::size_t n = profile.s_start.size();
  const std::size_t first = profile.segment_at(s_from);
  const std::size_t count = n == 0 ? 0 : std::min<std::size_t>(n - first, kMaxCurvatureSegments);
  double last_kappa = 0.0, last_s = 0.0;
  for (int i = 0; i < kMaxCurvatureSegments; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (ui < count) {
      last_kappa = profile.kappa[first + ui];
      last_s = profile.s_start[first + ui];
    }
    // Unused segments repeat the last one: no step, nothing to evaluate.
    p[kCurvatureValues + i] = last_kappa;
    if (i > 0) p[kCurvatureStarts + i - 1] = last_s;
  }
}

}  // namespace

bool write_curvature(double* block, const CurvatureProfile& profile, double s_from) {
  check_profile(profile);
  fill_block(block, profile, s_from);
  return window_fits(profile, s_from);
}

bool set_curvature(ocp::Problem& problem, const CurvatureSlots& slots,
                   const CurvatureProfile& profile, double s_from) {
  check_profile(profile);
  const auto params = problem.parameters();
  for (int k = 0; k < slots.count; ++k) {
    fill_block(params.data() + slots.offsets[static_cast<std::size_t>(k)], profile, s_from);
  }
  return window_fits(profile, s_from);
}

}  // namespace mpcb::primitives
