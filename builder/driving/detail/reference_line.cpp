#include "builder/driving/detail/reference_line.hpp"

#include "builder/primitive_type.hpp"
#include "primitives/primitives.hpp"

namespace mpcb::builder::driving {

CurvatureWriter::CurvatureWriter(const ocp::Problem& problem, int member)
    : offset_(parameter_index(problem, member, "kappa_width")) {}

std::optional<CurvatureWriter> CurvatureWriter::find(const ocp::Problem& problem, int member) {
  const int offset = find_parameter_index(problem, member, "kappa_width");
  if (offset < 0) return std::nullopt;
  return CurvatureWriter(offset);
}

void CurvatureWriter::write(const Observation& obs, std::span<double> parameters) const {
  primitives::write_curvature(parameters.data() + offset_, obs.curvature, obs.ego.s - kLookBehind);
}

}  // namespace mpcb::builder::driving
