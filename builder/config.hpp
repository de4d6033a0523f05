#pragma once
/// The builder's part of the configuration (config/default.yaml): the primitives' sections
/// (primitives::describe) and the sections `solver`, `aggregator`, `gap_acceptance` and `builder`
/// of MpcBuilderSettings, with the ranges their validate() functions enforce, for reading
/// (config_io::Document::read) and listing (config_io::entries). The whole file is read by
/// sim::load_configuration.
///
/// Not in the file: solver steps and dt (primitives' horizon) and input_bounds (limits.ddelta_max,
/// limits.jerk_max), which the builder derives.

#include "builder/mpc_builder.hpp"
#include "config_io/strict_yaml.hpp"

namespace mpcb::builder {

void describe(config_io::Fields& fields, MpcBuilderSettings& settings);

/// The sections alone.
void describe(config_io::Fields& fields, solver::Settings& solver);
void describe(config_io::Fields& fields, AggregatorSettings& aggregator);
void describe(config_io::Fields& fields, GapAcceptanceSettings& gap_acceptance);

}  // namespace mpcb::builder
