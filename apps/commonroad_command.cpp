// mpcb commonroad: drive the planning problems of CommonRoad 2020a files with the MPC Builder,
// judge each drive as CommonRoad's solution checker does, write solution files (docs/commonroad.md).
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "apps/commands.hpp"
#include "apps/summary_file.hpp"
#include "commonroad/cr_drive.hpp"
#include "commonroad/importer.hpp"
#include "commonroad/replacement.hpp"
#include "commonroad/replay.hpp"
#include "commonroad/solution_writer.hpp"
#include "commonroad/traffic_side.hpp"
#include "sim/batch/atomic_file.hpp"
#include "sim/batch/batch_runner.hpp"
#include "sim/batch/configuration.hpp"
#include "sim/drive/mpc_controller.hpp"

namespace mpcb::apps {

namespace {

namespace fs = std::filesystem;
namespace cr = mpcb::commonroad;
using nlohmann::json;

struct CommonRoadOptions {
  std::vector<std::string> files;
  std::string out = "results-commonroad";
  bool replace_obstacles = false;
  int vehicle_type = 2;
  double max_duration = 60.0;
  std::string config;
  std::vector<std::string> sets;
};

void add_to_summary(RunSummary& s, const std::string& name, std::int64_t seed, const cr::DriveOutcome& d) {
  sim::ScenarioSummary one;
  std::set<std::string> primitives, sets;
  for (const sim::CycleRecord& c : d.log.cycles) {
    one.add_cycle(c.state_dimension, c.build_time * 1e3, c.solve_time * 1e3, (c.build_time + c.solve_time) * 1e3, c.evaluations);
    if (!c.primitive_set.empty() && sets.insert(c.primitive_set).second) {
      for (const std::string& p : sim::primitives_of_set(c.primitive_set)) primitives.insert(p);
    }
  }
  std::string why;
  if (!d.verdict.valid) {
    why = "CommonRoad step " + std::to_string(d.verdict.failing_step) + ": " + d.verdict.reason + "; the drive ended: " + d.end;
    if (!d.strict_reason.empty()) why += "; 1 ms check: " + d.strict_reason + " at " + std::to_string(d.strict_time) + " s";
    if (!d.message.empty()) why += "; " + d.message;
  }
  one.add_drive(static_cast<std::uint64_t>(seed), d.verdict.valid, d.verdict.reason, primitives, sets, why);
  auto it = s.scenarios.find(name);
  if (it == s.scenarios.end()) s.scenarios.emplace(name, one);
  else it->second.merge(one);
  s.saved_drives[name].push_back("drives/" + name + "_" + std::to_string(seed) + ".json");
}

void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  sim::write_file_atomically(path, text);
}

std::string line_of(const std::string& what, const cr::DriveOutcome& d) {
  std::ostringstream s;
  s << "  " << std::left << std::setw(50) << what << std::setw(28) << (d.verdict.valid ? "valid" : d.verdict.reason)
    << " step " << std::setw(4) << (d.verdict.valid ? d.verdict.goal_step : d.verdict.failing_step) << " feasible "
    << (d.verdict.feasibility.feasible ? "yes" : "no ") << " (max " << std::fixed << std::setprecision(4)
    << d.verdict.feasibility.max_dx << "/" << d.verdict.feasibility.max_dy << "/" << d.verdict.feasibility.max_dpsi << ")"
    << "  1ms: " << (d.strict_reason.empty() ? "ok" : d.strict_reason) << "  " << std::setprecision(3)
    << (d.cycles ? d.compute_time / d.cycles * 1e3 : 0.0) << " ms/cycle\n";
  return s.str();
}

int run(const CommonRoadOptions& o) {
  // Every file is read and checked before anything is driven.
  std::vector<cr::Scenario> scenarios;
  for (const std::string& f : o.files) {
    scenarios.push_back(cr::import_file(f));
    for (const std::string& w : scenarios.back().warnings) std::cerr << "warning: " << w << "\n";
  }
  const cr::VehicleType type = cr::vehicle_type(o.vehicle_type);
  // The MPC's prediction model gets the type's geometry too; --set comes after.
  std::vector<std::string> sets = cr::configuration_assignments(type);
  sets.insert(sets.end(), o.sets.begin(), o.sets.end());
  const sim::MpcControllerSettings settings = sim::load_configuration(o.config, sets);
  sim::MpcController controller(settings);
  cr::DriveSettings ds;
  ds.vehicle_type = o.vehicle_type;
  ds.max_duration = o.max_duration;

  const fs::path out(o.out);
  fs::create_directories(out);
  RunSummary summary;
  set_configuration(summary, sim::configuration_entries(settings));
  summary.machine = machine_description();
  summary.save_all = true;
  json report = {{"format", "mpcb-commonroad/1"}, {"vehicle_type", type.name}, {"files", json::array()}};
  int own = 0, own_valid = 0, replaced = 0, replaced_valid = 0, unreactive = 0;

  for (const cr::Scenario& sc : scenarios) {
    json file = {{"file", sc.file}, {"benchmark_id", sc.benchmark_id}, {"traffic_side", cr::to_string(cr::traffic_side(sc))},
                 {"warnings", sc.warnings}, {"drives", json::array()}, {"replacement_drives", json::array()}};
    std::cout << sc.benchmark_id << " (" << sc.lanelets.size() << " lanelets, " << sc.obstacles.size() << " obstacles, "
              << cr::to_string(cr::traffic_side(sc)) << "-hand traffic)\n";
    cr::SolutionFile solution;
    solution.scenario_benchmark_id = sc.benchmark_id;
    solution.vehicle_type = o.vehicle_type;
    for (const cr::PlanningProblem& pp : sc.problems) {
      const cr::DriveOutcome d = cr::drive_problem(sc, pp, controller, ds);
      ++own;
      own_valid += d.verdict.valid ? 1 : 0;
      std::cout << line_of("planning problem " + std::to_string(pp.id), d);
      solution.problems.push_back({pp.id, d.trajectory});
      solution.computation_time += d.compute_time + d.engage_time;
      write_file(out / "drives" / (sc.benchmark_id + "_" + std::to_string(pp.id) + ".json"),
                 cr::replay_json(sc, d, sc.benchmark_id, pp.id, {}).dump());
      add_to_summary(summary, sc.benchmark_id, pp.id, d);
      json j = cr::outcome_json(d);
      j["planning_problem"] = pp.id;
      file["drives"].push_back(j);
    }
    const std::string name = cr::solution_file_name(solution);
    write_file(out / "solutions" / name, cr::solution_xml(solution));
    file["solution"] = "solutions/" + name;

    if (o.replace_obstacles) {
      const std::string rname = sc.benchmark_id + ".replace";
      for (const cr::ReplacementProblem& rp : cr::replacement_problems(sc)) {
        const std::set<int> excluded{rp.obstacle_id};
        cr::DriveOutcome d = cr::drive_problem(sc, rp.problem, controller, ds, excluded);
        ++replaced;
        replaced_valid += d.verdict.valid ? 1 : 0;
        json j = cr::outcome_json(d);
        j["replaced_obstacle"] = rp.obstacle_id;
        std::string cls;
        if (d.verdict.collision_step >= 0) {
          const std::string& with = d.verdict.collision_with;
          const int other = std::stoi(with.substr(with.find('/') + 1));
          cls = cr::classify_collision(sc, rp.obstacle_id, other, d.trajectory, d.verdict.collision_step);
          j["collision_class"] = cls;
          unreactive += cls == "rear_end_unreactive" ? 1 : 0;
        }
        std::cout << line_of("in place of obstacle " + std::to_string(rp.obstacle_id) + (cls.empty() ? "" : " [" + cls + "]"), d);
        write_file(out / "drives" / (rname + "_" + std::to_string(rp.obstacle_id) + ".json"),
                   cr::replay_json(sc, d, rname, rp.obstacle_id, excluded).dump());
        add_to_summary(summary, rname, rp.obstacle_id, d);
        file["replacement_drives"].push_back(j);
      }
    }
    report["files"].push_back(file);
  }
  report["planning_problems"] = {{"drives", own}, {"valid", own_valid}};
  report["replacement"] = {{"drives", replaced}, {"valid", replaced_valid}, {"rear_end_unreactive", unreactive},
                           {"valid_rate", replaced ? static_cast<double>(replaced_valid) / replaced : 0.0},
                           {"valid_or_unreactive_rate", replaced ? static_cast<double>(replaced_valid + unreactive) / replaced : 0.0}};
  write_file(out / "commonroad.json", report.dump(2));
  write_summary(summary, out);
  std::cout << "planning problems: " << own_valid << " of " << own << " valid (CommonRoad's verdict)\n";
  if (o.replace_obstacles) {
    std::cout << "obstacle replacements: " << replaced_valid << " of " << replaced << " valid ("
              << std::fixed << std::setprecision(1) << (replaced ? 100.0 * replaced_valid / replaced : 0.0) << " %), "
              << unreactive << " rear-end collisions by recorded followers that cannot react\n";
  }
  std::cout << "wrote " << o.out << "/summary.json, commonroad.json, solutions/, drives/\n";
  return 0;
}

}  // namespace

void add_commonroad_command(CLI::App& app) {
  auto o = std::make_shared<CommonRoadOptions>();
  CLI::App* cmd = app.add_subcommand("commonroad", "Drive the planning problems of CommonRoad 2020a files, judge them as "
                                                   "CommonRoad does and write solution files (docs/commonroad.md)");
  cmd->add_option("files", o->files, "CommonRoad 2020a scenario files")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "results directory")->capture_default_str();
  cmd->add_flag("--replace-obstacles", o->replace_obstacles,
                "also drive in place of every recorded vehicle (goal: its last recorded position and time)");
  cmd->add_option("--vehicle-type", o->vehicle_type, "CommonRoad vehicle type of the ego and the solution (1, 2, 3)")
      ->capture_default_str()
      ->check(CLI::Range(1, 3));
  cmd->add_option("--max-duration", o->max_duration, "cap on the simulated time of a drive [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  cmd->add_option("--config", o->config, "configuration file (default: the built-in values, = config/default.yaml)");
  cmd->add_option("--set", o->sets, "KEY=VALUE: override one value of the configuration (repeatable)")->allow_extra_args(false);
  cmd->callback([o] { set_exit_code(run(*o)); });
}

}  // namespace mpcb::apps
