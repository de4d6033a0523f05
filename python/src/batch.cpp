// Scenario batches (sim/batch/batch_runner.hpp) and results directories (docs/results-format.md):
// a batch writes DIR/summary.json and the replays exactly as `mpcb run --out DIR` does, so
// `mpcb report DIR` and mpcbuilder.load(DIR) read it; the run releases the GIL.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "apps/summary_file.hpp"
#include "bindings.hpp"
#include "json_to_python.hpp"
#include "mpcbuilder/extension.hpp"
#include "report/results.hpp"
#include "sim/batch/batch_runner.hpp"
#include "sim/batch/configuration.hpp"
#include "sim/batch/results_dir.hpp"
#include "sim/drive/mpc_controller.hpp"
#include "sim/scenario/scenario_parser.hpp"

namespace mpcb::python {

namespace py = pybind11;

namespace {

/// The named built-in scenarios ("AL", "OA", "TI", "SD", "all") and the scenario files.
std::vector<sim::Scenario> scenarios_of(const std::vector<std::string>& names, const std::vector<std::string>& files) {
  std::vector<sim::Scenario> list;
  for (const std::string& name : names) {
    bool known = false;
    for (const sim::ScenarioKind k : {sim::ScenarioKind::kAL, sim::ScenarioKind::kOA, sim::ScenarioKind::kTI,
                                      sim::ScenarioKind::kSD}) {
      if (name == "all" || name == sim::to_string(k)) {
        list.push_back(sim::builtin_scenario(k));
        known = true;
      }
    }
    if (!known) throw std::invalid_argument("scenario '" + name + "' is none of AL, OA, TI, SD, all");
  }
  for (const std::string& file : files) list.push_back(sim::load_scenario(file));
  if (list.empty()) throw std::invalid_argument("run: no scenario given");
  return list;
}

void run_to(const std::filesystem::path& out, const std::vector<std::string>& names,
            const std::vector<std::string>& files, int drives, std::uint64_t seed, int jobs,
            const sim::MpcControllerSettings* config, const std::vector<Extension>& extensions, bool save_all,
            bool safe_plan_check) {
  if (out.empty()) throw std::invalid_argument("run: out is empty");
  if (jobs < 1 || jobs > 256) throw std::invalid_argument("run: jobs must be in 1..256, got " + std::to_string(jobs));
  const std::vector<sim::Scenario> scenarios = scenarios_of(names, files);
  const sim::MpcControllerSettings settings = config ? *config : sim::MpcControllerSettings{};
  // As `mpcb run` (apps/run_command.cpp): the directory checked and locked before the first
  // drive, each drive recorded as it ends, a second run of the same batch continued.
  sim::ResultsDir dir(out);
  apps::RunSummary s;
  apps::set_configuration(s, sim::configuration_entries(settings));
  sim::BatchOptions b;
  b.drives = drives;
  b.base_seed = seed;
  b.jobs = jobs;
  b.results = &dir;
  b.identity = {{"configuration_hash", s.configuration_hash}};
  b.save_all = save_all;
  b.check_safe_plans = safe_plan_check;

  sim::BatchResult result;
  {
    const py::gil_scoped_release release;  // the extensions' install functions are C++
    result = sim::run_batch(scenarios, b, [&] {
      auto controller = std::make_unique<sim::MpcController>(settings);
      for (const Extension& e : extensions) e.install(controller->builder());
      return controller;
    });
  }
  if (!result.complete) throw std::runtime_error("run: the batch stopped before every drive ended");
  s.machine = apps::machine_description();
  s.base_seed = seed;
  s.drives_per_scenario = drives;
  s.shards = {"0/1"};
  s.scenarios = result.scenarios;
  s.saved_drives = result.saved;
  s.save_all = save_all;
  for (const sim::Scenario& sc : scenarios) s.scenario_definitions[sc.name] = sc.definition_hash;
  apps::write_summary(s, out);
}

}  // namespace

void bind_batch(py::module_& m) {
  py::register_exception<sim::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  py::register_exception<report::ResultsError>(m, "ResultsError", PyExc_ValueError);

  m.def("_run", &run_to, py::arg("out"), py::arg("scenarios"), py::arg("scenario_files"), py::arg("drives"),
        py::arg("seed"), py::arg("jobs"), py::arg("config"), py::arg("extensions"), py::arg("save_all"),
        py::arg("safe_plan_check"),
        "Runs a batch into `out` (use mpcbuilder.run).");
  m.def(
      "_load_summary",
      [](const std::filesystem::path& dir) { return to_python(report::load_summary(dir).json); }, py::arg("dir"),
      "DIR/summary.json, validated, as a dict (use mpcbuilder.load).");
  m.def(
      "_load_drive",
      [](const std::filesystem::path& file) { return to_python(report::load_drive(file, file.string())); },
      py::arg("file"), "One replay log, validated, as a dict (use mpcbuilder.load).");
}

}  // namespace mpcb::python
