// C/GMRES on a composed problem: initialize / update release the GIL; U, the multipliers and the
// predicted trajectory are read-only views of the solver's own buffers (allocated once, when the
// solver is made: this binding never switches its problem, so they stay where they are).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <memory>
#include <type_traits>

#include "arrays.hpp"
#include "bindings.hpp"
#include "builder/mpc_builder.hpp"
#include "exclusive_use.hpp"
#include "sim/drive/mpc_controller.hpp"
#include "solver/cgmres.hpp"

namespace mpcb::python {

namespace py = pybind11;

namespace {

std::string scientific(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", v);
  return text;
}

class Solver {
 public:
  Solver(std::shared_ptr<ocp::Problem> problem, solver::Settings settings)
      : problem_(std::move(problem)),
        solver_(std::make_unique<solver::CGMRES>(*problem_, settings)) {}

  solver::InitializeReport initialize(double t, const py::handle& x0) {
    return solve(x0, [&](const std::vector<double>& x) { return solver_->initialize(t, x); });
  }
  solver::InitializeReport newton(double t, const py::handle& x0, int iterations) {
    if (iterations < 0) throw std::invalid_argument("newton: iterations must be >= 0");
    return solve(x0, [&](const std::vector<double>& x) { return solver_->newton(t, x, iterations); });
  }
  solver::UpdateReport update(double t, const py::handle& x0) {
    return solve(x0, [&](const std::vector<double>& x) { return solver_->update(t, x); });
  }
  double residual_norm(double t, const py::handle& x0) {
    return solve(x0, [&](const std::vector<double>& x) { return solver_->residual_norm(t, x); });
  }

  const std::shared_ptr<ocp::Problem>& problem() const { return problem_; }
  const solver::CGMRES& cgmres() const { return *solver_; }
  solver::CGMRES& cgmres() { return *solver_; }
  int nw() const { return problem_->nu() + problem_->nh(); }

 private:
  /// x0 checked and copied with the GIL held, then `call(x0)` without it, by one thread at a time.
  template <class Call>
  std::invoke_result_t<Call&, const std::vector<double>&> solve(const py::handle& x0, Call&& call) {
    const std::vector<double> x = vector_argument(x0, problem_->nx(), "x0");
    const auto use = busy_.enter("Solver");
    const py::gil_scoped_release release;
    return call(x);
  }

  std::shared_ptr<ocp::Problem> problem_;  // the solver refers to it
  std::unique_ptr<solver::CGMRES> solver_;
  ExclusiveUse busy_;
};

/// The builder's settings for a problem of its own: the configuration's solver section with the
/// problem's horizon and the configuration's input bounds (builder::solver_settings).
solver::Settings settings_for(const ocp::Problem& p, const sim::MpcControllerSettings* config) {
  solver::Settings s = builder::solver_settings(config ? config->builder : sim::MpcControllerSettings{}.builder);
  s.steps = p.horizon().steps;
  s.dt = p.horizon().dt;
  return s;
}

}  // namespace

void bind_solver(py::module_& m) {
  py::enum_<solver::Status>(m, "Status").value("OK", solver::Status::kOk).value("FAILED", solver::Status::kFailed);

  py::class_<solver::UpdateReport>(m, "UpdateReport", "What one update() did (solver/cgmres.hpp).")
      .def_readonly("residual", &solver::UpdateReport::residual, "||F|| when the update started")
      .def_readonly("gmres_iterations", &solver::UpdateReport::gmres_iterations)
      .def_readonly("newton_iterations", &solver::UpdateReport::newton_iterations)
      .def_readonly("restarted", &solver::UpdateReport::restarted)
      .def_readonly("evaluations", &solver::UpdateReport::evaluations)
      .def_readonly("products", &solver::UpdateReport::products)
      .def_readonly("newton_deferred", &solver::UpdateReport::newton_deferred)
      .def_readonly("time_us", &solver::UpdateReport::time_us)
      .def_readonly("status", &solver::UpdateReport::status)
      .def("__repr__", [](const solver::UpdateReport& r) {
        return "<UpdateReport residual " + scientific(r.residual) + ", " + solver::to_string(r.status) + ">";
      });
  py::class_<solver::InitializeReport>(m, "InitializeReport", "What initialize() / newton() did.")
      .def_readonly("residual", &solver::InitializeReport::residual, "||F|| at the end")
      .def_readonly("newton_iterations", &solver::InitializeReport::newton_iterations)
      .def_readonly("gmres_iterations", &solver::InitializeReport::gmres_iterations)
      .def_readonly("time_us", &solver::InitializeReport::time_us)
      .def_readonly("converged", &solver::InitializeReport::converged)
      .def_readonly("status", &solver::InitializeReport::status)
      .def_readonly("evaluations", &solver::InitializeReport::evaluations)
      .def_readonly("products", &solver::InitializeReport::products)
      .def_readonly("iterations_left", &solver::InitializeReport::iterations_left)
      .def("__repr__", [](const solver::InitializeReport& r) {
        return "<InitializeReport residual " + scientific(r.residual) + ", " +
               (r.converged ? "converged" : "not converged") + ">";
      });

  py::class_<Solver>(m, "Solver", R"doc(
C/GMRES (solver/cgmres.hpp) on a Problem. Solver(problem) runs with the builder's settings for the
configuration (default: the built-in one): its solver section, N and dtau from the problem, the
input bounds of its limits. Solver(problem, settings=SolverSettings(...)) takes settings as given.
initialize(), newton(), update() and residual_norm() release the GIL; one thread at a time may
call a given Solver (another gets RuntimeError).)doc")
      .def(py::init([](std::shared_ptr<ocp::Problem> problem, const solver::Settings* settings,
                       const sim::MpcControllerSettings* config) {
             if (!problem) throw std::invalid_argument("Solver: problem is None");
             return std::make_unique<Solver>(problem, settings ? *settings : settings_for(*problem, config));
           }),
           py::arg("problem"), py::arg("settings") = nullptr, py::arg("config") = nullptr)
      .def("initialize", &Solver::initialize, py::arg("t"), py::arg("x0"),
           "Newton-GMRES from the current U until ||F|| <= newton_tolerance (the cold start).")
      .def("newton", &Solver::newton, py::arg("t"), py::arg("x0"), py::arg("iterations"),
           "Up to `iterations` Newton-GMRES iterations now.")
      .def("update", &Solver::update, py::arg("t"), py::arg("x0"), "One continuation step at time t and state x0.")
      .def("residual_norm", &Solver::residual_norm, py::arg("t"), py::arg("x0"), "||F(U, x0, t)|| (one evaluation).")
      .def_property_readonly("problem", &Solver::problem)
      .def_property_readonly("settings", [](const Solver& s) { return s.cgmres().settings(); }, "a copy")
      .def_property_readonly(
          "U",
          [](py::object self) {
            const Solver& s = self.cast<const Solver&>();
            const solver::CGMRES& c = s.cgmres();
            return matrix_view(c.solution().data(), c.steps(), s.problem()->nu(), s.nw(), self);
          },
          "u_k of every stage, (N, nu): a read-only view that follows the solver")
      .def_property_readonly(
          "multipliers",
          [](py::object self) {
            const Solver& s = self.cast<const Solver&>();
            const solver::CGMRES& c = s.cgmres();
            return matrix_view(c.solution().data() + s.problem()->nu(), c.steps(), s.problem()->nh(), s.nw(), self);
          },
          "nu_k of the equality rows, (N, nh): a read-only view")
      .def_property_readonly(
          "solution",
          [](py::object self) {
            Solver& s = self.cast<Solver&>();
            std::span<double> w = s.cgmres().solution();
            return vector_view(w.data(), static_cast<long>(w.size()), self, true);
          },
          "the unknowns (w_0 ... w_{N-1}), w_k = [u_k; nu_k]: a writable view, to set a guess before initialize()")
      .def_property_readonly(
          "trajectory",
          [](py::object self) {
            const Solver& s = self.cast<const Solver&>();
            const solver::CGMRES& c = s.cgmres();
            const int nz = s.problem()->nz();
            return matrix_view(c.trajectory().data(), c.steps() + 1, nz, nz, self);
          },
          "z_k = [x_k; u_k], k = 0 ... N, (N+1, nz), of the last evaluation: a read-only view (row N's u unused)")
      .def_property_readonly(
          "states",
          [](py::object self) {
            const Solver& s = self.cast<const Solver&>();
            const solver::CGMRES& c = s.cgmres();
            return matrix_view(c.trajectory().data(), c.steps() + 1, s.problem()->nx(), s.problem()->nz(), self);
          },
          "the predicted states x_k, (N+1, nx): a read-only view of trajectory's first nx columns")
      .def_property_readonly(
          "input", [](const Solver& s) { return std::vector<double>(s.cgmres().input().begin(), s.cgmres().input().end()); },
          "u_0 to apply until the next update (a list): the first input of the plan at the last update's state, = trajectory[0, nx:]")
      .def("inputs", [](const Solver& s) {
        const solver::CGMRES& c = s.cgmres();
        py::array_t<double> out({c.steps(), s.problem()->nu()});
        c.inputs(std::span<double>(out.mutable_data(), static_cast<std::size_t>(out.size())));
        return out;
      }, "A copy of U, (N, nu).")
      .def_property_readonly("steps", [](const Solver& s) { return s.cgmres().steps(); });
}

}  // namespace mpcb::python
