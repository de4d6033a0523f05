// Configuration (the whole config/default.yaml: sim::MpcControllerSettings) and the C/GMRES
// solver's settings.
#include <pybind11/stl.h>

#include "apps/summary_file.hpp"
#include "bindings.hpp"
#include "json_to_python.hpp"
#include "keyword_init.hpp"
#include "sim/batch/configuration.hpp"

namespace mpcb::python {

namespace py = pybind11;

namespace {

const char* curvature_name(ocp::ConstraintCurvature c) {
  return c == ocp::ConstraintCurvature::kExact ? "exact" : "gauss-newton";
}

ocp::ConstraintCurvature parse_curvature(const std::string& text) {
  if (text == "exact") return ocp::ConstraintCurvature::kExact;
  if (text == "gauss-newton") return ocp::ConstraintCurvature::kGaussNewton;
  throw std::invalid_argument("constraint_curvature '" + text + "' is neither 'exact' nor 'gauss-newton'");
}

const char* derivative_name(solver::Settings::StateDerivative d) {
  return d == solver::Settings::StateDerivative::kLinearized ? "linearized" : "difference";
}

solver::Settings::StateDerivative parse_derivative(const std::string& text) {
  if (text == "linearized") return solver::Settings::StateDerivative::kLinearized;
  if (text == "difference") return solver::Settings::StateDerivative::kDifference;
  throw std::invalid_argument("state_derivative '" + text + "' is neither 'linearized' nor 'difference'");
}

/// The effective configuration as a nested dict, and its hash (as summary.json records them).
apps::RunSummary recorded(const sim::MpcControllerSettings& s) {
  apps::RunSummary summary;
  apps::set_configuration(summary, sim::configuration_entries(s));
  return summary;
}

}  // namespace

void bind_configuration(py::module_& m) {
  py::class_<solver::Settings> settings(m, "SolverSettings", R"doc(
Settings of the C/GMRES solver (solver/settings.hpp; every field documented there and in
config/default.yaml, section `solver`). Solver(problem) takes N and dtau from the problem's
horizon; validate() raises ValueError naming a bad field.)doc");
  keyword_init(settings);
  settings.def_readwrite("steps", &solver::Settings::steps, "N, stages of the horizon")
      .def_readwrite("dt", &solver::Settings::dt, "final stage length [s]")
      .def_readwrite("horizon_growth", &solver::Settings::horizon_growth)
      .def_readwrite("zeta", &solver::Settings::zeta, "continuation gain [1/s]")
      .def_readwrite("sampling_period", &solver::Settings::sampling_period)
      .def_readwrite("kmax", &solver::Settings::kmax, "GMRES iterations per update")
      .def_property(
          "state_derivative", [](const solver::Settings& s) { return derivative_name(s.state_derivative); },
          [](solver::Settings& s, const std::string& v) { s.state_derivative = parse_derivative(v); },
          "'linearized' (F_x xdot from the linearisation) or 'difference' (a second evaluation)")
      .def_readwrite("difference_step", &solver::Settings::difference_step)
      .def_property(
          "constraint_curvature", [](const solver::Settings& s) { return curvature_name(s.constraint_curvature); },
          [](solver::Settings& s, const std::string& v) { s.constraint_curvature = parse_curvature(v); },
          "'exact' or 'gauss-newton'")
      .def_readwrite("barrier_weight", &solver::Settings::barrier_weight)
      .def_readwrite("barrier_relaxation", &solver::Settings::barrier_relaxation)
      .def_readwrite("input_bounds", &solver::Settings::input_bounds, "|u_i| <= bound (empty: none)")
      .def_readwrite("newton_tolerance", &solver::Settings::newton_tolerance)
      .def_readwrite("newton_max_iterations", &solver::Settings::newton_max_iterations)
      .def_readwrite("newton_kmax", &solver::Settings::newton_kmax)
      .def_readwrite("newton_forcing", &solver::Settings::newton_forcing)
      .def_readwrite("switch_newton_iterations", &solver::Settings::switch_newton_iterations)
      .def_readwrite("newton_settled_residual", &solver::Settings::newton_settled_residual)
      .def_readwrite("recovery_residual", &solver::Settings::recovery_residual)
      .def_readwrite("recovery_newton_iterations", &solver::Settings::recovery_newton_iterations)
      .def_readwrite("restart_residual", &solver::Settings::restart_residual)
      .def_readwrite("restart_newton_iterations", &solver::Settings::restart_newton_iterations)
      .def_readwrite("evaluation_budget", &solver::Settings::evaluation_budget)
      .def_readwrite("threads", &solver::Settings::threads)
      .def_readwrite("failure_residual", &solver::Settings::failure_residual)
      .def("validate", &solver::Settings::validate, "Raises ValueError naming the first bad field.");

  py::class_<sim::MpcControllerSettings>(m, "Configuration", R"doc(
The whole configuration (config/default.yaml): primitives, solver, aggregator, gap acceptance,
builder, controller. Configuration() holds the built-in defaults (equal to config/default.yaml);
Configuration(path, set=["solver.zeta=50", ...]) reads a file strictly and applies --set
assignments. Errors raise ValueError "<file>:<line>:<column>: key '<a.b>': <what>".)doc")
      .def(py::init([](const std::string& path, const std::vector<std::string>& assignments) {
             return sim::load_configuration(path, assignments);
           }),
           py::arg("path") = "", py::arg("set") = std::vector<std::string>{})
      .def_property_readonly("source", [](const sim::MpcControllerSettings& s) { return s.builder.primitives.source; },
                             "the file the values came from ('<defaults>' for the built-in ones)")
      .def_property_readonly("hash", [](const sim::MpcControllerSettings& s) { return recorded(s).configuration_hash; },
                             "the configuration hash summary.json records (docs/results-format.md)")
      .def("to_dict", [](const sim::MpcControllerSettings& s) { return to_python(recorded(s).configuration); },
           "Every value, as a nested dict mirroring the YAML file.")
      .def_property(
          "solver", [](const sim::MpcControllerSettings& s) { return s.builder.solver; },
          [](sim::MpcControllerSettings& s, const solver::Settings& v) { s.builder.solver = v; },
          "the solver section (a copy; assign it back to change it)")
      .def("effective_solver_settings",
           [](const sim::MpcControllerSettings& s) { return builder::solver_settings(s.builder); },
           "What the builder's solver runs with: the solver section with N, dtau from the horizon and the "
           "input bounds from the limits.")
      .def("__repr__", [](const sim::MpcControllerSettings& s) {
        return "<mpcbuilder.Configuration from " + s.builder.primitives.source + ", hash " +
               recorded(s).configuration_hash + ">";
      });
}

}  // namespace mpcb::python
