#include "solver/reference/verify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/cgmres.hpp"
#include "solver/reference/discrete_cost.hpp"
#include "solver/reference/ipopt_reference.hpp"

namespace mpcb::solver::verify {

namespace {
double rel_gap(double a, double ref) { return std::abs(a - ref) / std::max(std::abs(ref), 1e-12); }
double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}
}  // namespace

VerifyResult verify_problem(const VerifyProblem& vp) {
  const ocp::Problem problem(vp.primitive, vp.inputs, {vp.settings.steps, vp.settings.dt});
  const Settings& s = vp.settings;
  VerifyResult r;
  r.name = vp.name;
  r.nx = problem.nx();
  r.nu = problem.nu();
  r.ng = problem.ng();
  r.nh = problem.nh();
  r.steps = s.steps;

  CGMRES solver(problem, s);
  const InitializeReport init = solver.initialize(0.0, vp.x0);
  r.cgmres_residual = init.residual;
  r.newton_iterations = init.newton_iterations;
  r.gmres_iterations = init.gmres_iterations;
  r.cgmres_time_us = init.time_us;
  r.cgmres_converged = init.converged;
  std::vector<double> u_cg(static_cast<std::size_t>(s.steps * problem.nu()));
  solver.inputs(u_cg);
  r.cgmres_cost = discrete_cost(problem, solver.barrier(), s.steps, s.dt, vp.x0, u_cg);

  ReferenceSettings rs;
  rs.steps = s.steps;
  rs.dt = s.dt;
  rs.barrier_weight = s.barrier_weight;
  rs.barrier_relaxation = s.barrier_relaxation;
  const ReferenceResult ip = solve_reference(problem, rs, vp.x0);
  r.ipopt_cost = discrete_cost(problem, solver.barrier(), s.steps, s.dt, vp.x0, ip.inputs);
  r.ipopt_time_us = ip.solve_time_us;
  r.ipopt_iterations = ip.iterations;
  r.ipopt_status = ip.status;

  std::vector<double> u_ref;
  if (vp.closed_form) {
    const ClosedForm cf = vp.closed_form();
    r.reference = "riccati";
    r.reference_cost = cf.cost;
    u_ref = cf.inputs;
    r.ipopt_rel_gap = rel_gap(r.ipopt_cost, cf.cost);
  } else {
    r.reference = "ipopt";
    r.reference_cost = r.ipopt_cost;
    u_ref = ip.inputs;
    // A reference that did not converge is no reference: make the gap say so.
    if (!ip.converged) r.reference_cost = std::nan("");
  }
  r.rel_cost_gap = rel_gap(r.cgmres_cost, r.reference_cost);
  if (std::isnan(r.rel_cost_gap)) r.rel_cost_gap = std::numeric_limits<double>::infinity();
  r.max_input_diff = u_ref.size() == u_cg.size() ? max_diff(u_cg, u_ref)
                                                 : std::numeric_limits<double>::infinity();
  return r;
}

std::vector<VerifyResult> verify_all() {
  std::vector<VerifyResult> out;
  for (const VerifyProblem& p : verify_problems()) out.push_back(verify_problem(p));
  return out;
}

}  // namespace mpcb::solver::verify
