// report_fixture DIR [DRIVES_PER_SCENARIO]: writes fixture results (report/test/fixture.hpp) to DIR.
#include <cstdlib>
#include <iostream>

#include "report/test/fixture.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: report_fixture DIR [DRIVES_PER_SCENARIO]\n";
    return 2;
  }
  mpcb::report::fixture::FixtureOptions options;
  if (argc == 3) options.drives_per_scenario = std::atoi(argv[2]);
  try {
    mpcb::report::fixture::write_fixture_results(argv[1], options);
  } catch (const std::exception& e) {
    std::cerr << "report_fixture: " << e.what() << "\n";
    return 1;
  }
  std::cout << "report_fixture: wrote " << argv[1] << "\n";
  return 0;
}
