#include "solver/reference/discrete_cost.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mpcb::solver {

namespace {
void check_sizes(const ocp::Problem& p, int steps, std::span<const double> x0,
                 std::span<const double> inputs, const char* who) {
  if (static_cast<int>(x0.size()) != p.nx() ||
      static_cast<int>(inputs.size()) != steps * p.nu()) {
    throw std::invalid_argument(std::string("[mpcb::solver::") + who + "] x0 has " +
                                std::to_string(x0.size()) + " entries (nx = " +
                                std::to_string(p.nx()) + "), inputs " +
                                std::to_string(inputs.size()) + " (N·nu = " +
                                std::to_string(steps * p.nu()) + ")");
  }
}
}  // namespace

std::vector<double> simulate(const ocp::Problem& p, int steps, double dt,
                             std::span<const double> x0, std::span<const double> inputs) {
  check_sizes(p, steps, x0, inputs, "simulate");
  const int nx = p.nx(), nu = p.nu();
  std::vector<double> X(static_cast<std::size_t>((steps + 1) * nx));
  std::vector<double> z(static_cast<std::size_t>(p.nz())), f(static_cast<std::size_t>(nx));
  std::copy(x0.begin(), x0.end(), X.begin());
  for (int k = 0; k < steps; ++k) {
    std::copy(X.begin() + k * nx, X.begin() + (k + 1) * nx, z.begin());
    std::copy(inputs.begin() + k * nu, inputs.begin() + (k + 1) * nu, z.begin() + nx);
    p.dynamics(z.data(), f.data());
    for (int i = 0; i < nx; ++i) X[static_cast<std::size_t>((k + 1) * nx + i)] = z[static_cast<std::size_t>(i)] + dt * f[static_cast<std::size_t>(i)];
  }
  return X;
}

double discrete_cost(const ocp::Problem& p, const RelaxedBarrier& barrier, int steps, double dt,
                     std::span<const double> x0, std::span<const double> inputs) {
  check_sizes(p, steps, x0, inputs, "discrete_cost");
  const std::vector<double> X = simulate(p, steps, dt, x0, inputs);
  const int nx = p.nx(), nu = p.nu();
  std::vector<double> z(static_cast<std::size_t>(p.nz())), g(static_cast<std::size_t>(p.ng()));
  double J = 0.0;
  for (int k = 0; k < steps; ++k) {
    std::copy(X.begin() + k * nx, X.begin() + (k + 1) * nx, z.begin());
    std::copy(inputs.begin() + k * nu, inputs.begin() + (k + 1) * nu, z.begin() + nx);
    double stage = p.stage_cost(z.data());
    p.inequalities(z.data(), g.data());
    for (double gi : g) stage += barrier.value(gi);
    J += stage * dt;
  }
  return J + p.terminal_cost(X.data() + static_cast<std::ptrdiff_t>(steps) * nx);
}

}  // namespace mpcb::solver
