// `mpcb verify`: C/GMRES against reference optima (Riccati, IPOPT) on the verification problems.
#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/reference/verify.hpp"

namespace {

struct VerifyOptions {
  std::string only;
};

int run_verify(const VerifyOptions& opt) {
  using namespace mpcb::solver::verify;
  nlohmann::json rows = nlohmann::json::array();
  double worst = 0.0;
  std::printf("%-12s %4s %3s %3s %3s %-8s %14s %14s %10s %10s %9s %6s %10s %10s\n", "problem", "nx",
              "ng", "nh", "N", "ref", "J_cgmres", "J_ref", "rel_gap", "max|du|", "|F|", "newton",
              "ipopt_gap", "ipopt_ms");
  for (const VerifyProblem& p : verify_problems()) {
    if (!opt.only.empty() && p.name != opt.only) continue;
    const VerifyResult r = verify_problem(p);
    std::printf("%-12s %4d %3d %3d %3d %-8s %14.8f %14.8f %10.2e %10.2e %9.1e %6d %10.2e %10.1f\n",
                r.name.c_str(), r.nx, r.ng, r.nh, r.steps, r.reference.c_str(), r.cgmres_cost,
                r.reference_cost, r.rel_cost_gap, r.max_input_diff, r.cgmres_residual,
                r.newton_iterations, r.ipopt_rel_gap, r.ipopt_time_us / 1e3);
    worst = std::max(worst, r.rel_cost_gap);
    rows.push_back({{"problem", r.name},
                    {"reference", r.reference},
                    {"nx", r.nx},
                    {"steps", r.steps},
                    {"cgmres_cost", r.cgmres_cost},
                    {"reference_cost", r.reference_cost},
                    {"rel_cost_gap", r.rel_cost_gap},
                    {"max_input_diff", r.max_input_diff},
                    {"cgmres_residual", r.cgmres_residual},
                    {"newton_iterations", r.newton_iterations},
                    {"gmres_iterations", r.gmres_iterations},
                    {"ipopt_status", r.ipopt_status},
                    {"ipopt_rel_gap", r.ipopt_rel_gap}});
  }
  std::cout << nlohmann::json{{"verify", rows}, {"max_rel_cost_gap", worst}}.dump() << std::endl;
  return worst < 1e-4 ? 0 : 1;
}

}  // namespace

namespace mpcb::apps {

void add_verify_command(CLI::App& app) {
  auto opt = std::make_shared<VerifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "C/GMRES (converged by Newton-GMRES) against the reference optimum (Riccati, IPOPT)");
  std::vector<std::string> names;
  for (const auto& p : solver::verify::verify_problems()) names.push_back(p.name);
  cmd->add_option("--problem", opt->only, "run only this problem (lq, lq_equality, bicycle, obstacle)")
      ->check(CLI::IsMember(names));
  cmd->callback([opt] { set_exit_code(run_verify(*opt)); });
}

}  // namespace mpcb::apps
