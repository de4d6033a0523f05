#pragma once
/// The whole configuration file (config/default.yaml) of the MPC controller: the builder's
/// sections (builder/config.hpp: primitives, solver, aggregator, gap_acceptance, builder) and
/// `controller` (MpcControllerSettings). Reading is strict (config_io/strict_yaml.hpp): every key
/// required, no unknown key nor section, errors "<file>:<line>:<column>: key '<a.b.c>': <what>".

#include <string>
#include <vector>

#include "config_io/strict_yaml.hpp"
#include "sim/drive/mpc_controller.hpp"

namespace mpcb::sim {

/// Every section of the file.
void describe(config_io::Fields& fields, MpcControllerSettings& settings);

/// Reads the file at `path` (empty: the built-in defaults, which equal config/default.yaml),
/// applies `assignments` ("key=value", dotted keys, as `mpcb run --set`) and reads the result.
/// Throws std::invalid_argument naming the file, line and key, or the assignment.
MpcControllerSettings load_configuration(const std::string& path, const std::vector<std::string>& assignments = {});
/// The same from YAML text; `source` names it in messages.
MpcControllerSettings parse_configuration(const std::string& yaml_text, const std::string& source,
                                          const std::vector<std::string>& assignments = {});

/// Every value of `settings` at its dotted key, in the file's order: the effective configuration.
std::vector<config_io::Entry> configuration_entries(const MpcControllerSettings& settings);

}  // namespace mpcb::sim
