// `mpcb bench`: one C/GMRES update (problem build excluded) at N = 300 against the state
// dimension and k_max, in closed loop on the problem's own dynamics, with the IPOPT solve time of
// the same problem beside it. The problem is KBM ⊕ LK ⊕ CS ⊕ PV×K from the driving primitives
// (apps/driving_bench_problem.hpp); `--problem shape` selects the synthetic problem of
// solver/reference/bench_problem.hpp instead.
#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "apps/driving_bench_problem.hpp"
#include "solver/reference/bench_problem.hpp"
#include "solver/cgmres.hpp"
#include "solver/reference/ipopt_reference.hpp"

namespace {

struct BenchOptions {
  std::vector<int> dims{8, 16, 32, 48, 64};
  std::vector<int> kmax{5, 10};
  int updates = 1000;
  int steps = 300;
  bool ipopt = true;
  std::string problem = "driving";
  /// Repetitions of one residual evaluation F (forward + backward sweep) timed after the
  /// closed loop; the minimum is reported as eval_us (0: skip).
  int evals = 200;
  /// The constraint rows' curvature in F_U (solver::Settings::constraint_curvature).
  std::string curvature = "exact";
  int threads = 1;  ///< solver::Settings::threads
};

struct Stats {
  double mean = 0, p99 = 0, max = 0;
};
Stats stats(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  s.p99 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(v.size())))];
  s.max = v.back();
  return s;
}

/// The plant: the problem's own dynamics, 10 Euler sub-steps per sampling period.
void plant_step(const mpcb::ocp::Problem& p, std::vector<double>& x, std::span<const double> u,
                double period, std::vector<double>& z, std::vector<double>& f) {
  const int sub = 10;
  for (int s = 0; s < sub; ++s) {
    std::copy(x.begin(), x.end(), z.begin());
    std::copy(u.begin(), u.end(), z.begin() + p.nx());
    p.dynamics(z.data(), f.data());
    for (int i = 0; i < p.nx(); ++i) x[static_cast<std::size_t>(i)] += period / sub * f[static_cast<std::size_t>(i)];
  }
}

int run_bench(const BenchOptions& opt) {
  using namespace mpcb::solver;
  const ProblemFactory factory =
      opt.problem == "shape" ? default_problem_factory() : mpcb::apps::driving_problem_factory();
  nlohmann::json rows = nlohmann::json::array();
  std::printf("%4s %4s %4s %10s %10s %10s %11s %11s %8s %6s %6s %9s %8s %8s %11s %8s\n", "nx", "K", "kmax",
              "mean_us", "p99_us", "max_us", "mean|F|", "max|F|", "fails", "evals", "prods", "eval_us", "lin_us", "prod_us",
              "ipopt_us", "ratio");
  for (int nx : opt.dims) {
    const int agents = std::max(0, (nx - 8) / 4);
    const ScenarioProblem sp = factory(agents);
    const mpcb::ocp::Problem problem(sp.primitive, sp.inputs, {opt.steps, 0.01});
    double ipopt_us = std::nan("");
    if (opt.ipopt) {
      ReferenceSettings rs;
      rs.steps = opt.steps;
      rs.tolerance = 1e-8;
      ipopt_us = solve_reference(problem, rs, sp.x0).solve_time_us;
    }
    for (int kmax : opt.kmax) {
      Settings s;
      s.steps = opt.steps;
      s.kmax = kmax;
      s.constraint_curvature = opt.curvature == "exact" ? mpcb::ocp::ConstraintCurvature::kExact
                                                        : mpcb::ocp::ConstraintCurvature::kGaussNewton;
      s.threads = opt.threads;
      CGMRES solver(problem, s);
      solver.initialize(0.0, sp.x0);
      std::vector<double> x = sp.x0, z(static_cast<std::size_t>(problem.nz())),
                          f(static_cast<std::size_t>(problem.nx()));
      std::vector<double> times, residuals;
      times.reserve(static_cast<std::size_t>(opt.updates));
      residuals.reserve(static_cast<std::size_t>(opt.updates));
      int fails = 0;
      double evaluations = 0.0, products = 0.0;
      for (int i = 0; i < opt.updates; ++i) {
        const UpdateReport r = solver.update(i * s.sampling_period, x);
        evaluations += r.evaluations;
        products += r.products;
        times.push_back(r.time_us);
        residuals.push_back(r.residual);
        fails += r.status == Status::kFailed ? 1 : 0;
        plant_step(problem, x, solver.input(), s.sampling_period, z, f);
      }
      // The parts of an update at the state reached, each the minimum over repetitions: a plain
      // evaluation of F (a non-finite one does not count), the linearising evaluation and one
      // product F_U v with that linearisation.
      const auto min_time = [&](auto&& work) {
        double best = std::nan("");
        for (int e = 0; e < opt.evals; ++e) {
          const auto start = std::chrono::steady_clock::now();
          const bool valid = work();
          const double us =
              std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
          if (!(us >= best) && valid) best = us;
        }
        return best;
      };
      const double t_end = opt.updates * s.sampling_period;
      std::vector<double> F(static_cast<std::size_t>(solver.num_unknowns())), v(F.size(), 1e-3), Fv(F.size());
      const double eval_us = min_time([&] { return std::isfinite(solver.residual_norm(t_end, x)); });
      const double linearize_us = min_time([&] {
        solver.linearize(t_end, x, F);
        return true;
      });
      const double product_us = min_time([&] {
        solver.jacobian_product(v, Fv);
        return true;
      });
      const Stats t = stats(times), res = stats(residuals);
      evaluations /= std::max(1, opt.updates);
      products /= std::max(1, opt.updates);
      std::printf("%4d %4d %4d %10.1f %10.1f %10.1f %11.3e %11.3e %8d %6.2f %6.2f %9.1f %8.1f %8.1f %11.0f %8.1f\n",
                  problem.nx(), agents, kmax, t.mean, t.p99, t.max, res.mean, res.max, fails,
                  evaluations, products, eval_us, linearize_us, product_us, ipopt_us, ipopt_us / t.mean);
      std::fflush(stdout);
      rows.push_back({{"nx", problem.nx()},
                      {"kmax", kmax},
                      {"mean_us", t.mean},
                      {"p99_us", t.p99},
                      {"max_us", t.max},
                      {"residual", res.mean},
                      {"residual_max", res.max},
                      {"failures", fails},
                      {"evaluations", evaluations},
                      {"products", products},
                      {"curvature", opt.curvature},
                      {"threads", opt.threads},
                      {"eval_us", eval_us},
                      {"linearize_us", linearize_us},
                      {"product_us", product_us},
                      {"ipopt_us", ipopt_us},
                      {"ipopt_ratio", ipopt_us / t.mean}});
    }
  }
  std::cout << nlohmann::json{{"bench", rows}}.dump() << std::endl;
  return 0;
}

}  // namespace

namespace mpcb::apps {

void add_bench_command(CLI::App& app) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "time one C/GMRES update (build excluded) against state dimension and k_max");
  cmd->add_option("--dims", opt->dims, "state dimensions (8 + 4 per agent, 8 to 128)")
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            int nx = 0;
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), nx);
            if (ec != std::errc() || end != text.data() + text.size() || nx < 8 || nx > 128 || (nx - 8) % 4 != 0) {
              return "state dimension " + text + " is not 8 + 4 K with 0 <= K <= 30";
            }
            return {};
          },
          "8 + 4K"));
  cmd->add_option("--kmax", opt->kmax, "GMRES iterations per update (1 to 200)")->check(CLI::Range(1, 200));
  cmd->add_option("--updates", opt->updates, "closed-loop updates per case (10 ms each)")->check(CLI::Range(1, 10000000));
  cmd->add_option("--steps", opt->steps, "horizon stages N (1 to 10000)")->check(CLI::Range(1, 10000));
  cmd->add_flag("!--no-ipopt", opt->ipopt, "skip the IPOPT reference solve");
  cmd->add_option("--problem", opt->problem,
                  "driving: KBM + LK + CS + PV x K (primitives); shape: the synthetic problem")
      ->check(CLI::IsMember({"driving", "shape"}));
  cmd->add_option("--evals", opt->evals, "repetitions of one F evaluation (min reported)");
  cmd->add_option("--curvature", opt->curvature, "constraint curvature in F_U: gauss-newton or exact")
      ->check(CLI::IsMember({"gauss-newton", "exact"}));
  cmd->add_option("--threads", opt->threads, "threads of one evaluation (1 or 2)")
      ->check(CLI::Range(1, 2));
  cmd->callback([opt] { set_exit_code(run_bench(*opt)); });
}

}  // namespace mpcb::apps
