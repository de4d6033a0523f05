// Composing and evaluating a problem of driving shape: one 8-state vehicle block, a lateral and a
// longitudinal term, and K agent blocks of 4 states (K = 14: state dimension 64), over N = 300.
#include <benchmark/benchmark.h>

#include "ocp/test/test_primitives.hpp"

namespace {

using namespace mpcb::ocp;

std::vector<Primitive> driving_set(int agents) {
  std::vector<Primitive> set{testing::vehicle(), testing::tracker(), testing::speed()};
  for (int i = 0; i < agents; ++i) set.push_back(testing::agent(i));
  return set;
}

/// ⊕ folded over the set and closed into a problem (the Composer's work without a cache).
void BM_ComposeAndClose(benchmark::State& state) {
  const auto set = driving_set(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Problem p(compose(set), testing::two_inputs(), {});
    benchmark::DoNotOptimize(p.nx());
  }
  state.counters["nx"] = 8 + 4 * static_cast<double>(state.range(0));
}
BENCHMARK(BM_ComposeAndClose)->Arg(0)->Arg(6)->Arg(14)->Unit(benchmark::kMicrosecond);

struct Penalty {
  void operator()(double g, int, double& psi, double& slope) const {
    psi = g > -0.1 ? 50.0 * (g + 0.1) * (g + 0.1) : 0.0;
    slope = g > -0.1 ? 100.0 * (g + 0.1) : 0.0;
  }
};

/// One forward sweep (x_{k+1} = x_k + f Δτ) over the horizon: what a single-shooting solver
/// evaluates per residual evaluation, forward half.
void BM_ForwardSweep(benchmark::State& state) {
  const Problem p(compose(driving_set(static_cast<int>(state.range(0)))), testing::two_inputs(), {});
  const int N = p.horizon().steps, nx = p.nx(), nz = p.nz();
  std::vector<double> z(static_cast<std::size_t>(nz * (N + 1)), 0.1), f(static_cast<std::size_t>(nx));
  for (auto _ : state) {
    for (int k = 0; k < N; ++k) {
      double* zk = z.data() + k * nz;
      p.dynamics(zk, f.data());
      double* zn = zk + nz;
      for (int i = 0; i < nx; ++i) zn[i] = zk[i] + f[static_cast<std::size_t>(i)] * p.horizon().dt;
    }
    benchmark::DoNotOptimize(z.data());
  }
  state.counters["nx"] = nx;
  state.counters["ns/stage"] = benchmark::Counter(static_cast<double>(N), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ForwardSweep)->Arg(0)->Arg(6)->Arg(14)->Unit(benchmark::kMicrosecond);

/// The backward half: H_z = ℓ_z + f_zᵀλ + Σψ'(g)∇g per stage over the horizon.
void BM_HamiltonianGradientSweep(benchmark::State& state) {
  const Problem p(compose(driving_set(static_cast<int>(state.range(0)))), testing::two_inputs(), {});
  const int N = p.horizon().steps, nx = p.nx(), nz = p.nz();
  std::vector<double> z(static_cast<std::size_t>(nz), 0.1), lambda(static_cast<std::size_t>(nx), 0.2),
      grad(static_cast<std::size_t>(nz));
  z[3] = 8.0;
  const Penalty pen;
  const Blocks which = state.range(1) != 0 ? Blocks::kControlled : Blocks::kAll;
  for (auto _ : state) {
    for (int k = 0; k < N; ++k) {
      std::fill(grad.begin(), grad.end(), 0.0);
      p.stage_cost_gradient(z.data(), grad.data());
      p.dynamics_vjp(z.data(), lambda.data(), grad.data(), which);
      benchmark::DoNotOptimize(p.penalized_inequalities(z.data(), pen, grad.data()));
    }
    benchmark::DoNotOptimize(grad.data());
  }
  state.counters["nx"] = nx;
}
BENCHMARK(BM_HamiltonianGradientSweep)
    ->ArgsProduct({{0, 6, 14}, {0, 1}})
    ->ArgNames({"agents", "controlled_only"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
