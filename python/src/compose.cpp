#include "compose.hpp"

#include <stdexcept>

#include "primitives/ego_state.hpp"

namespace mpcb::python {

std::shared_ptr<ocp::Problem> compose_problem(const builder::PrimitivePool& pool,
                                              const std::vector<builder::PrimitiveRequest>& requests,
                                              const ocp::Horizon& horizon) {
  if (requests.empty()) throw std::invalid_argument("compose: no primitive given");
  ocp::Primitive composed;
  for (const builder::PrimitiveRequest& r : requests) composed = composed + pool.make(r);
  return std::make_shared<ocp::Problem>(composed, primitives::input_space(), horizon);
}

}  // namespace mpcb::python
