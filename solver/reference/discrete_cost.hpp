#pragma once
/// The discretised objective of a composed problem for given inputs, by forward simulation:
///
///   J(U) = Σ_{k<N} (ℓ(z_k) + Σ_i ψ(g_i(z_k))) Δτ + φ(x_N),  x_{k+1} = x_k + f(z_k) Δτ.
///
/// The one yardstick both C/GMRES and the IPOPT reference are measured with. Allocates (tests and
/// verification only).

#include <span>
#include <vector>

#include "ocp/problem.hpp"
#include "solver/relaxed_barrier.hpp"

namespace mpcb::solver {

/// inputs: N × nu, stage by stage.
double discrete_cost(const ocp::Problem& problem, const RelaxedBarrier& barrier, int steps,
                     double dt, std::span<const double> x0, std::span<const double> inputs);

/// The state trajectory x_0 … x_N ((N + 1) × nx) for the given inputs.
std::vector<double> simulate(const ocp::Problem& problem, int steps, double dt,
                             std::span<const double> x0, std::span<const double> inputs);

}  // namespace mpcb::solver
