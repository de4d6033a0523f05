// The closed problem O_t = {U, X, f, J, g, h}: what it is made of (blocks, members, labels,
// dimensions) and its parameters, a writable NumPy view.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "builder/driving/driving_library.hpp"
#include "compose.hpp"
#include "sim/drive/mpc_controller.hpp"

namespace mpcb::python {

namespace py = pybind11;
using ocp::Problem;

namespace {

std::vector<std::string> member_term_labels(const Problem& p, bool terminal) {
  std::vector<std::string> labels;
  for (const auto& def : p.primitive().members()) {
    for (const ocp::Term& t : terminal ? def->terminal_costs : def->stage_costs) labels.push_back(def->name + "/" + t.label);
  }
  return labels;
}

std::vector<std::string> parameter_names(const Problem& p) {
  std::vector<std::string> names;
  for (const auto& def : p.primitive().members()) {
    for (const std::string& n : def->parameter_names) names.push_back(def->name + "." + n);
  }
  return names;
}

std::vector<std::string> state_names(const Problem& p) {
  std::vector<std::string> names;
  for (const ocp::BlockLayout& b : p.blocks()) {
    for (const std::string& v : b.variables) names.push_back(b.name + "." + v);
  }
  return names;
}

/// x0 with the named states set and the others zero; names must be states ("block.variable").
py::array_t<double> state_vector(const Problem& p, const std::map<std::string, double>& values) {
  py::array_t<double> x(p.nx());
  std::fill(x.mutable_data(), x.mutable_data() + p.nx(), 0.0);
  for (const auto& [name, value] : values) {
    const int i = p.index_of(name);
    if (i >= p.nx()) throw std::invalid_argument("state: '" + name + "' is an input, not a state");
    x.mutable_data()[i] = value;
  }
  return x;
}

std::string repr(const Problem& p) {
  return "<mpcbuilder.Problem " + p.primitive().describe() + ": nx " + std::to_string(p.nx()) + ", nu " +
         std::to_string(p.nu()) + ", ng " + std::to_string(p.ng()) + ", nh " + std::to_string(p.nh()) + ", N " +
         std::to_string(p.horizon().steps) + ">";
}

}  // namespace

void bind_problem(py::module_& m) {
  py::class_<ocp::BlockLayout>(m, "Block", "A state block of a problem: its variables sit at x[offset : offset + size].")
      .def_readonly("name", &ocp::BlockLayout::name)
      .def_readonly("variables", &ocp::BlockLayout::variables)
      .def_readonly("offset", &ocp::BlockLayout::offset)
      .def_readonly("member", &ocp::BlockLayout::member, "index of the member primitive that brings it")
      .def_readonly("controlled", &ocp::BlockLayout::controlled, "its dynamics depend on U")
      .def_property_readonly("size", &ocp::BlockLayout::size)
      .def("__repr__", [](const ocp::BlockLayout& b) {
        return "<Block " + b.name + " x[" + std::to_string(b.offset) + ":" + std::to_string(b.offset + b.size()) + "]>";
      });
  py::class_<ocp::MemberLayout>(m, "Member", "Where one member primitive's elements sit in the composed problem.")
      .def_readonly("name", &ocp::MemberLayout::name)
      .def_readonly("exclusive_group", &ocp::MemberLayout::exclusive_group)
      .def_readonly("parameter_offset", &ocp::MemberLayout::parameter_offset)
      .def_readonly("num_parameters", &ocp::MemberLayout::num_parameters)
      .def_readonly("inequality_offset", &ocp::MemberLayout::inequality_offset)
      .def_readonly("num_inequalities", &ocp::MemberLayout::num_inequalities)
      .def_readonly("equality_offset", &ocp::MemberLayout::equality_offset)
      .def_readonly("num_equalities", &ocp::MemberLayout::num_equalities)
      .def_readonly("num_stage_costs", &ocp::MemberLayout::num_stage_costs)
      .def_readonly("num_terminal_costs", &ocp::MemberLayout::num_terminal_costs)
      .def("__repr__", [](const ocp::MemberLayout& l) { return "<Member " + l.name + ">"; });

  py::class_<Problem, std::shared_ptr<Problem>>(m, "Problem", R"doc(
A composed and closed optimal control problem (ocp/problem.hpp). Made by mpcbuilder.compose() or
MpcBuilder.compose(); read-only except for its parameters.)doc")
      .def_property_readonly("nx", &Problem::nx, "state dimension")
      .def_property_readonly("nu", &Problem::nu, "input dimension")
      .def_property_readonly("nz", &Problem::nz, "stage vector z = [x; u] size")
      .def_property_readonly("ng", &Problem::ng, "inequality rows per stage")
      .def_property_readonly("nh", &Problem::nh, "equality rows per stage")
      .def_property_readonly("steps", [](const Problem& p) { return p.horizon().steps; }, "N")
      .def_property_readonly("dt", [](const Problem& p) { return p.horizon().dt; }, "stage length [s]")
      .def_property_readonly("inputs", [](const Problem& p) { return p.inputs().names; }, "names of U")
      .def_property_readonly("blocks", [](const Problem& p) {
        return std::vector<ocp::BlockLayout>(p.blocks().begin(), p.blocks().end());
      }, "the state blocks X, in x order")
      .def_property_readonly("members", [](const Problem& p) {
        return std::vector<ocp::MemberLayout>(p.members().begin(), p.members().end());
      }, "the member primitives, in composition order")
      .def_property_readonly("state_names", &state_names, "'block.variable' of every entry of x")
      .def_property_readonly("stage_cost_labels", [](const Problem& p) { return member_term_labels(p, false); },
                             "'member/term' of every stage cost term of J")
      .def_property_readonly("terminal_cost_labels", [](const Problem& p) { return member_term_labels(p, true); },
                             "'member/term' of every terminal cost term of J")
      .def_property_readonly("inequality_labels", &Problem::inequality_labels, "a label per row of g <= 0")
      .def_property_readonly("equality_labels", &Problem::equality_labels, "a label per row of h = 0")
      .def_property_readonly("parameter_names", &parameter_names, "'member.parameter', in parameters order")
      .def_property_readonly(
          "parameters",
          [](py::object self) {
            Problem& p = self.cast<Problem&>();
            return vector_view(p.parameters().data(), static_cast<long>(p.parameters().size()), self, true);
          },
          "the parameter vector: a writable view (no copy); written values are used by the next solve")
      .def(
          "set_parameter",
          [](Problem& p, const std::string& name, double value) { p.set_parameter(p.parameter_index(name), value); },
          py::arg("name"), py::arg("value"), "Sets 'member.parameter' (ValueError if there is none).")
      .def(
          "parameter",
          [](const Problem& p, const std::string& name) {
            return p.parameters()[static_cast<std::size_t>(p.parameter_index(name))];
          },
          py::arg("name"), "The value of 'member.parameter'.")
      .def("index_of", &Problem::index_of, py::arg("variable"), "Index in z of 'block.variable' or 'u.input'.")
      .def("state", &state_vector, py::arg("values"),
           "An initial state x0 (nx,) with the named entries ({'ego.v': 8.0, ...}) set and the others 0.")
      .def("describe", [](const Problem& p) { return p.primitive().describe(); }, "'KBM ⊕ LK ⊕ CS ⊕ PV(0)'")
      .def("__repr__", &repr);

  m.def(
      "_compose",
      [](const std::vector<builder::PrimitiveRequest>& requests, const sim::MpcControllerSettings* config) {
        const sim::MpcControllerSettings settings = config ? *config : sim::MpcControllerSettings{};
        builder::PrimitivePool pool;
        builder::driving::register_types(pool, settings.builder.primitives);
        return compose_problem(pool, requests, settings.builder.primitives.horizon);
      },
      py::arg("requests"), py::arg("config") = nullptr,
      "Composes requests for the driving library's types (use mpcbuilder.compose).");

  py::class_<builder::PrimitiveRequest>(m, "PrimitiveRequest",
                                        "One primitive to take from a pool: type, slot, the block it reads.")
      .def(py::init([](std::string type, int slot, std::string reads_block) {
             builder::PrimitiveRequest r;
             r.type = std::move(type);
             r.slot = slot;
             r.reads_block = std::move(reads_block);
             return r;
           }),
           py::arg("type"), py::arg("slot") = -1, py::arg("reads_block") = "")
      .def_readonly("type", &builder::PrimitiveRequest::type)
      .def_readonly("slot", &builder::PrimitiveRequest::slot)
      .def_readonly("reads_block", &builder::PrimitiveRequest::reads_block)
      .def("instance_name", &builder::PrimitiveRequest::instance_name);
}

}  // namespace mpcb::python
