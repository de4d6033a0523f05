// The MPC Builder (builder/mpc_builder.hpp) one cycle at a time: observation + task command in,
// the input, the set, timings and the predicted trajectory out. engage() and step() release the
// GIL. C++ extensions (mpcbuilder/extension.hpp) add their primitive types and rules.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "arrays.hpp"
#include "bindings.hpp"
#include "builder/mpc_builder.hpp"
#include "compose.hpp"
#include "exclusive_use.hpp"
#include "mpcbuilder/extension.hpp"
#include "sim/drive/mpc_controller.hpp"

namespace mpcb::python {

namespace py = pybind11;

namespace {

/// A step's result with a copy of the predicted trajectory (the next step overwrites the
/// builder's, and a problem switch reallocates it).
struct StepOutput : builder::StepResult {
  std::vector<double> trajectory;
  int nz = 0;
};

class Builder : public std::enable_shared_from_this<Builder> {
 public:
  Builder(const sim::MpcControllerSettings& config, const std::vector<Extension>& extensions)
      : builder_(config.builder) {
    for (const Extension& e : extensions) install(e);
  }

  void install(const Extension& e) {
    const auto use = busy_.enter("MpcBuilder");
    if (!e.install) throw std::invalid_argument("extension '" + e.name + "' has no install function");
    e.install(builder_);
    extensions_.push_back(e.name);
  }

  // The observation is copied before the GIL is released: another Python thread may change the
  // object passed in while this one solves.
  solver::InitializeReport engage(builder::Observation o, const builder::TaskCommand& t) {
    const auto use = busy_.enter("MpcBuilder");
    const builder::TaskCommand task = t;
    const py::gil_scoped_release release;
    return builder_.engage(o, task);
  }

  StepOutput step(builder::Observation o, const builder::TaskCommand& t) {
    const auto use = busy_.enter("MpcBuilder");
    const builder::TaskCommand task = t;
    const py::gil_scoped_release release;
    StepOutput out;
    static_cast<builder::StepResult&>(out) = builder_.step(o, task);
    const std::span<const double> z = builder_.trajectory();
    out.trajectory.assign(z.begin(), z.end());
    out.nz = builder_.stage_size();
    return out;
  }

  void reset() {
    const auto use = busy_.enter("MpcBuilder");
    builder_.reset();
  }

  /// The current problem, sharing ownership with this builder (it lives in the Composer's cache).
  std::shared_ptr<ocp::Problem> problem() {
    ocp::Problem* p = const_cast<ocp::Problem*>(builder_.problem());
    if (!p) return nullptr;
    return std::shared_ptr<ocp::Problem>(shared_from_this(), p);
  }

  std::shared_ptr<ocp::Problem> compose(const std::vector<builder::PrimitiveRequest>& requests) {
    const auto use = busy_.enter("MpcBuilder");
    return compose_problem(builder_.pool(), requests, builder_.settings().primitives.horizon);
  }

  std::vector<std::string> types() { return builder_.pool().types(); }
  const std::vector<std::string>& extensions() const { return extensions_; }

 private:
  builder::MpcBuilder builder_;
  std::vector<std::string> extensions_;
  ExclusiveUse busy_;
};

}  // namespace

void bind_builder(py::module_& m) {
  py::class_<Extension>(m, "Extension", R"doc(
Primitive types and selection rules of C++ code (mpcbuilder/extension.hpp), made by a C++
extension module; pass it to MpcBuilder(extensions=[...]) or run(extensions=[...]).)doc")
      .def_readonly("name", &Extension::name)
      .def("__repr__", [](const Extension& e) { return "<mpcbuilder.Extension " + e.name + ">"; });

  py::class_<builder::PredictedBlock>(m, "PredictedBlock", "Where a block's states sit in the trajectory's columns.")
      .def_readonly("block", &builder::PredictedBlock::block)
      .def_readonly("track_id", &builder::PredictedBlock::track_id, "the observed agent's id; -1 for the ego")
      .def_readonly("offset", &builder::PredictedBlock::offset)
      .def_readonly("size", &builder::PredictedBlock::size);

  py::class_<StepOutput>(m, "StepResult", "One cycle of MpcBuilder.step (builder/mpc_builder.hpp, StepResult).")
      .def_readonly("ddelta", &StepOutput::ddelta, "the input to apply")
      .def_readonly("da", &StepOutput::da, "the input to apply")
      .def_readonly("state_dim", &StepOutput::state_dim)
      .def_readonly("set_summary", &StepOutput::set_summary, "'{DBM, LC, CS, PV×3}'")
      .def_readonly("signature", &StepOutput::signature)
      .def_readonly("composed_now", &StepOutput::composed_now)
      .def_readonly("switched", &StepOutput::switched)
      .def_readonly("yielding", &StepOutput::yielding)
      .def_readonly("waiting_for_gap", &StepOutput::waiting_for_gap)
      .def_readonly("build_ms", &StepOutput::build_ms)
      .def_readonly("solve_ms", &StepOutput::solve_ms)
      .def_readonly("residual", &StepOutput::residual)
      .def_readonly("gmres_iterations", &StepOutput::gmres_iterations)
      .def_readonly("evaluations", &StepOutput::evaluations)
      .def_readonly("products", &StepOutput::products)
      .def_readonly("status", &StepOutput::status)
      .def_property_readonly(
          "fallback", [](const StepOutput& s) { return std::string(builder::to_string(s.fallback)); },
          "'none' (the plan's input); the plan was not trusted: 'shifted_plan', 'brake_in_lane', 'cruise_to_lane', 'brake_to_lane', 'brake_hard', 'solver_plan' (builder/minimal_risk.hpp)")
      .def_readonly("fallback_reason", &StepOutput::fallback_reason, "why the plan was not trusted")
      .def_readonly("worst_violation", &StepOutput::worst_violation,
                    "the plan check's largest safety row [m] (<= 0: inside every margin)")
      .def_readonly("blocks", &StepOutput::blocks)
      .def_property_readonly(
          "trajectory",
          [](py::object self) {
            const StepOutput& s = self.cast<const StepOutput&>();
            const long rows = s.nz ? static_cast<long>(s.trajectory.size()) / s.nz : 0;
            return matrix_view(s.trajectory.data(), rows, s.nz, s.nz, self);
          },
          "z_k = [x_k; u_k] of the plan, (N+1, nz), read-only (this result's own copy)")
      .def(
          "predicted",
          [](py::object self, const std::string& block) {
            const StepOutput& s = self.cast<const StepOutput&>();
            for (const builder::PredictedBlock& b : s.blocks) {
              if (b.block != block) continue;
              const long rows = s.nz ? static_cast<long>(s.trajectory.size()) / s.nz : 0;
              return matrix_view(s.trajectory.data() + b.offset, rows, b.size, s.nz, self);
            }
            throw py::key_error("no block '" + block + "' in this step's problem");
          },
          py::arg("block"), "The predicted states of one block ('ego', 'pv/0'), (N+1, size), read-only.");

  py::class_<Builder, std::shared_ptr<Builder>>(m, "MpcBuilder", R"doc(
The MPC Builder (builder/mpc_builder.hpp): every cycle the Aggregator picks the primitives for the
observation and task, the Composer folds them (cached), C/GMRES solves. MpcBuilder(config=None,
extensions=[]) registers the driving library, then each extension's types and rules. step() and
engage() release the GIL; one thread at a time per builder (another gets RuntimeError).)doc")
      .def(py::init([](const sim::MpcControllerSettings* config, const std::vector<Extension>& extensions) {
             return std::make_shared<Builder>(config ? *config : sim::MpcControllerSettings{}, extensions);
           }),
           py::arg("config") = nullptr, py::arg("extensions") = std::vector<Extension>{})
      .def("install", &Builder::install, py::arg("extension"), "Registers an extension's types and rules (before the first step).")
      .def("engage", &Builder::engage, py::arg("observation"), py::arg("task"),
           "The cold start: compose the situation's problem and converge C/GMRES on it.")
      .def("step", &Builder::step, py::arg("observation"), py::arg("task"), "One control cycle.")
      .def("reset", &Builder::reset, "Start a new drive (forget the warm start and what the rules keep).")
      .def_property_readonly("problem", &Builder::problem, "the problem of the last cycle (None before the first)")
      .def("compose", &Builder::compose, py::arg("requests"),
           "A problem of its own from requests for this builder's types (extensions' included).")
      .def_property_readonly("primitive_types", &Builder::types, "the pool's type names")
      .def_property_readonly("extensions", &Builder::extensions, "names of the installed extensions");
}

}  // namespace mpcb::python
