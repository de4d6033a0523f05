// Drives a scenario with a speed-limit zone twice per seed: with the user's SpeedZone primitive
// registered, and without it (the library alone ignores the zone). Prints, per drive, the
// outcome and the highest speed while the ego's footprint overlapped the zone.
//
// Run: build/bin/speed_zone_drive [scenario.yaml] [drives]
#include <cstdio>
#include <exception>
#include <string>

#include "sim/drive/drive_runner.hpp"
#include "sim/drive/mpc_controller.hpp"
#include "sim/scenario/scenario_parser.hpp"
#include "speed_zone.hpp"
#include "zone_check.hpp"

int main(int argc, char** argv) {
  using namespace mpcb;
  try {
    const std::string file = argc > 1 ? argv[1] : MPCB_SPEED_ZONE_SCENARIO;
    const int drives = argc > 2 ? std::stoi(argv[2]) : 2;
    const sim::Scenario scenario = sim::load_scenario(file);
    std::printf("%s: %zu zone(s)\n%-6s %-28s %-28s\n", file.c_str(), scenario.zones.size(), "seed",
                "with SpeedZone", "library only");
    for (int seed = 0; seed < drives; ++seed) {
      std::string cells[2];
      for (const bool with_zone : {true, false}) {
        sim::MpcController controller(sim::MpcControllerSettings{});
        if (with_zone) speed_zone::register_speed_zone(controller.builder());
        const sim::DriveResult r = sim::run_drive(scenario, static_cast<std::uint64_t>(seed), controller);
        const speed_zone::ZoneSpeeds z = speed_zone::zone_speeds(scenario, r.log);
        char cell[64];
        std::snprintf(cell, sizeof cell, "%s, max %.2f m/s in zone", r.success ? "success" : r.reason.c_str(),
                      z.max_speed_inside);
        cells[with_zone ? 0 : 1] = cell;
      }
      std::printf("%-6d %-28s %-28s\n", seed, cells[0].c_str(), cells[1].c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "speed_zone_drive: %s\n", e.what());
    return 1;
  }
}
