#include "sim/batch/configuration.hpp"

#include "builder/config.hpp"

namespace mpcb::sim {

using config_io::Fields;

void describe(Fields& f, MpcControllerSettings& s) {
  builder::describe(f, s.builder);
  f.section("controller", [&](Fields& c) {
    c.integer("max_fallback_cycles", s.max_fallback_cycles, 0, 1000000);
    c.integer("prediction_stride", s.prediction_stride, 1, 1000000);
  });
}

namespace {

MpcControllerSettings read(config_io::Document doc, const std::vector<std::string>& assignments) {
  MpcControllerSettings s;
  const Fields::Body all = [&](Fields& f) { describe(f, s); };
  for (const std::string& a : assignments) doc.assign(a, all);
  doc.read(all);
  s.builder.primitives.source = doc.source();
  return s;
}

}  // namespace

MpcControllerSettings load_configuration(const std::string& path, const std::vector<std::string>& assignments) {
  if (path.empty()) {
    return read(config_io::Document::of(configuration_entries({}), "<defaults>"), assignments);
  }
  return read(config_io::Document::load(path), assignments);
}

MpcControllerSettings parse_configuration(const std::string& yaml_text, const std::string& source,
                                          const std::vector<std::string>& assignments) {
  return read(config_io::Document::parse(yaml_text, source), assignments);
}

std::vector<config_io::Entry> configuration_entries(const MpcControllerSettings& settings) {
  MpcControllerSettings s = settings;
  return config_io::entries([&](Fields& f) { describe(f, s); });
}

}  // namespace mpcb::sim
