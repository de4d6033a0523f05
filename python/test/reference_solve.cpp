// The C++ side of the Python module's bit-identity test (test_values.py): composes a set with
// the Composer, sets parameters and x0, runs C/GMRES initialize and updates with the builder's
// solver settings, and prints U (N·nu numbers, one per line, as hex floats: exact).
//
//   mpcb_python_reference "KBM LK CS PV(0)" --x ego.v=8 --p CS.v_ref=10 --updates 5
#include <cstdio>
#include <cstring>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "builder/composer.hpp"
#include "builder/driving/driving_library.hpp"
#include "builder/mpc_builder.hpp"
#include "primitives/ego_state.hpp"
#include "sim/drive/mpc_controller.hpp"
#include "solver/cgmres.hpp"

namespace {

using namespace mpcb;

/// "PV(0)", "ACC>pv/0", "KBM" (a set's signature tokens).
builder::PrimitiveRequest request_of(const std::string& token) {
  builder::PrimitiveRequest r;
  const std::size_t arrow = token.find('>');
  std::string head = token.substr(0, arrow);
  if (arrow != std::string::npos) r.reads_block = token.substr(arrow + 1);
  const std::size_t paren = head.find('(');
  if (paren != std::string::npos) {
    r.slot = std::stoi(head.substr(paren + 1));
    head.resize(paren);
  }
  r.type = head;
  return r;
}

std::pair<std::string, double> assignment(const char* text) {
  const char* eq = std::strchr(text, '=');
  if (!eq) throw std::invalid_argument(std::string("expected name=value, got ") + text);
  return {std::string(text, eq), std::stod(eq + 1)};
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) throw std::invalid_argument("usage: mpcb_python_reference SIGNATURE [--x n=v] [--p n=v] [--updates k]");
    const sim::MpcControllerSettings settings;
    builder::PrimitivePool pool;
    builder::driving::register_types(pool, settings.builder.primitives);
    builder::Composer composer(pool, primitives::input_space(), settings.builder.primitives.horizon);
    builder::PrimitiveSet set;
    std::istringstream tokens(argv[1]);
    for (std::string t; tokens >> t;) set.requests.push_back(request_of(t));
    ocp::Problem& problem = composer.compose(set);

    std::vector<double> x0(static_cast<std::size_t>(problem.nx()), 0.0);
    int updates = 0;
    for (int i = 2; i < argc; ++i) {
      const std::string flag = argv[i];
      if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
      const char* value = argv[++i];
      if (flag == "--updates") {
        updates = std::stoi(value);
      } else if (flag == "--x") {
        const auto [name, v] = assignment(value);
        x0[static_cast<std::size_t>(problem.index_of(name))] = v;
      } else if (flag == "--p") {
        const auto [name, v] = assignment(value);
        problem.set_parameter(problem.parameter_index(name), v);
      } else {
        throw std::invalid_argument("unknown option " + flag);
      }
    }
    solver::Settings s = builder::solver_settings(settings.builder);
    solver::CGMRES cgmres(problem, s);
    cgmres.initialize(0.0, x0);
    for (int k = 1; k <= updates; ++k) cgmres.update(k * s.sampling_period, x0);
    std::vector<double> U(static_cast<std::size_t>(cgmres.steps() * problem.nu()));
    cgmres.inputs(U);
    for (double u : U) std::printf("%a\n", u);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mpcb_python_reference: %s\n", e.what());
    return 1;
  }
}
