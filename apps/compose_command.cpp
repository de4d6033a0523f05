// mpcb compose KBM LK CS PED: compose a primitive set and print the problem it gives.
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>

#include "apps/commands.hpp"
#include "builder/composer.hpp"
#include "builder/driving/driving_library.hpp"
#include "primitives/config.hpp"
#include "primitives/ego_state.hpp"
#include "sim/batch/configuration.hpp"

namespace mpcb::apps {

namespace {

struct ComposeOptions {
  std::vector<std::string> types;
  std::string config;
};

/// Requests for the named types: safety primitives take slots 0, 1, … per type; ACC follows the
/// first PV of the set.
builder::PrimitiveSet requests_for(const std::vector<std::string>& types) {
  builder::PrimitiveSet set;
  std::map<std::string, int> next_slot;
  for (const std::string& t : types) {
    builder::PrimitiveRequest r;
    r.type = t;
    if (t == "PV" || t == "CV" || t == "PED") r.slot = next_slot[t]++;
    if (t == "ACC") r.reads_block = "pv/0";
    set.requests.push_back(r);
  }
  return set;
}

int run_compose(const ComposeOptions& o) {
  const primitives::Config config = sim::load_configuration(o.config).builder.primitives;
  builder::PrimitivePool pool;
  builder::driving::register_types(pool, config);
  builder::Composer composer(pool, primitives::input_space(), config.horizon);
  const ocp::Problem& p = composer.compose(requests_for(o.types));

  std::cout << "O_t = {U, " << p.primitive().describe() << "}\n";
  std::cout << "U = {";
  for (std::size_t i = 0; i < p.inputs().names.size(); ++i) std::cout << (i ? ", " : "") << p.inputs().names[i];
  std::cout << "}, N = " << p.horizon().steps << ", dtau = " << p.horizon().dt << " s\n\n";

  std::cout << "X = ";
  for (std::size_t i = 0; i < p.blocks().size(); ++i) std::cout << (i ? " x " : "") << "X_" << p.blocks()[i].name;
  std::cout << "   (state dimension " << p.nx() << ")\n";
  for (const ocp::BlockLayout& b : p.blocks()) {
    std::cout << "  " << b.name << " [";
    for (std::size_t i = 0; i < b.variables.size(); ++i) std::cout << (i ? ", " : "") << b.variables[i];
    std::cout << "]  x[" << b.offset << ".." << b.offset + b.size() - 1 << "]  f from "
              << p.members()[static_cast<std::size_t>(b.member)].name
              << (b.controlled ? "" : "  (uncontrolled: independent of U)") << "\n";
  }

  std::cout << "\nJ = ";
  bool first = true;
  for (const ocp::MemberLayout& m : p.members()) {
    if (m.num_stage_costs + m.num_terminal_costs == 0) continue;
    std::cout << (first ? "" : " + ") << "J_" << m.name;
    first = false;
  }
  std::cout << (first ? "0" : "") << "\n";
  for (const auto& def : p.primitive().members()) {
    for (const ocp::Term& t : def->stage_costs) std::cout << "  " << def->name << "/" << t.label << "  (stage)\n";
    for (const ocp::Term& t : def->terminal_costs) std::cout << "  " << def->name << "/" << t.label << "  (terminal)\n";
  }

  std::cout << "\ng = [";
  first = true;
  for (const ocp::MemberLayout& m : p.members()) {
    if (m.num_inequalities == 0) continue;
    std::cout << (first ? "" : ", ") << "g_" << m.name;
    first = false;
  }
  std::cout << "] <= 0   (" << p.ng() << " rows per stage)\n";
  for (const std::string& label : p.inequality_labels()) std::cout << "  " << label << "\n";
  std::cout << "\nh = " << (p.nh() == 0 ? "∅" : std::to_string(p.nh()) + " rows") << "\n";
  for (const std::string& label : p.equality_labels()) std::cout << "  " << label << "\n";
  return 0;
}

}  // namespace

void add_compose_command(CLI::App& app) {
  auto o = std::make_shared<ComposeOptions>();
  CLI::App* cmd = app.add_subcommand("compose", "Compose primitives (e.g. KBM LK CS PED) and print the problem");
  cmd->add_option("primitives", o->types, "primitive types, in composition order")->required();
  cmd->add_option("--config", o->config, "configuration file, its primitive sections used (default: built-in defaults = config/default.yaml)");
  cmd->callback([o] { set_exit_code(run_compose(*o)); });
}

}  // namespace mpcb::apps
