#pragma once
/// C/GMRES (converged by Newton-GMRES from U = 0) against a reference optimum of the same
/// discretised problem: the closed form where there is one (and IPOPT beside it), IPOPT
/// otherwise. Both are measured with the same yardstick, discrete_cost() of their inputs.

#include <string>
#include <vector>

#include "solver/reference/verify_problems.hpp"

namespace mpcb::solver::verify {

struct VerifyResult {
  std::string name;
  std::string reference;  ///< "riccati" or "ipopt"
  int nx = 0, nu = 0, ng = 0, nh = 0, steps = 0;
  double cgmres_cost = 0.0, reference_cost = 0.0;
  double rel_cost_gap = 0.0;    ///< |J_cgmres − J_ref| / |J_ref|
  double max_input_diff = 0.0;  ///< max_k,j |u_cgmres − u_ref|
  double cgmres_residual = 0.0;
  int newton_iterations = 0, gmres_iterations = 0;
  double cgmres_time_us = 0.0;
  bool cgmres_converged = false;
  // IPOPT, also for problems with a closed form.
  double ipopt_cost = 0.0, ipopt_rel_gap = 0.0;  ///< gap to the reference (0 when IPOPT is it)
  double ipopt_time_us = 0.0;
  int ipopt_iterations = 0;
  std::string ipopt_status;
};

VerifyResult verify_problem(const VerifyProblem& problem);
std::vector<VerifyResult> verify_all();

}  // namespace mpcb::solver::verify
