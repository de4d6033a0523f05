#pragma once
// A problem closed from requests for primitive types of a pool, owned by Python (not by a
// Composer's cache): the same fold ⊕ over PrimitivePool::make as the Composer does.
#include <memory>
#include <vector>

#include "builder/primitive_pool.hpp"
#include "ocp/problem.hpp"

namespace mpcb::python {

std::shared_ptr<ocp::Problem> compose_problem(const builder::PrimitivePool& pool,
                                              const std::vector<builder::PrimitiveRequest>& requests,
                                              const ocp::Horizon& horizon);

}  // namespace mpcb::python
