#pragma once
/// CommonRoad solution files (CommonRoadSolution_schema.xsd; ../shared/COMMONROAD.md §9): one
/// `ksTrajectory` per planning problem, states at consecutive steps from the initial one,
/// benchmark_id "KS<type>:<cost>:<scenario benchmarkID>:2020a" (lists "[KS2,KS2]:[SM1,SM1]:…" for
/// several problems), date as xs:dateTime, computation_time in seconds.

#include <string>
#include <vector>

#include "commonroad/ks_feasibility.hpp"

namespace mpcb::commonroad {

struct ProblemSolution {
  int planning_problem_id = 0;
  std::vector<KsState> trajectory;
};

struct SolutionFile {
  std::string scenario_benchmark_id;
  int vehicle_type = 2;
  std::string cost_function = "SM1";
  double computation_time = 0.0;  ///< [s]
  std::string date;               ///< YYYY-MM-DDThh:mm:ss; empty: now (UTC)
  std::string processor_name;     ///< empty: this machine's (/proc/cpuinfo)
  std::vector<ProblemSolution> problems;
};

/// The XML text; throws std::invalid_argument on a trajectory that is empty or not consecutive.
std::string solution_xml(const SolutionFile& solution);
/// "solution_KS2:SM1:FRA_Anglet-1_1_T-1:2020a.xml", with ':' as '_' (portable file names).
std::string solution_file_name(const SolutionFile& solution);

}  // namespace mpcb::commonroad
