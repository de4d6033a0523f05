#pragma once
/// Two runs of the same drives compared drive by drive (`mpcb compare A B`, docs/report.md).
///
/// A change of behaviour moves a few marginal drives either way; whether the rate moved by more
/// than that is a question about the drives that changed outcome. With the same seeds on both
/// sides the comparison is paired: the drives that failed in A only ("fixed") and in B only
/// ("broken") decide, by the exact McNemar test, how likely a difference at least this uneven
/// would be if the change did nothing.

#include <string>
#include <vector>

#include "report/results.hpp"

namespace mpcb::report {

/// A two-sided confidence interval of a success rate, as fractions.
struct RateInterval {
  double low = 0.0, high = 1.0;
};

/// The Wilson score interval of `successes` of `drives` at the normal quantile z (1.96: 95 %);
/// drives = 0 gives [0, 1].
RateInterval wilson_interval(long long successes, long long drives, double z = 1.96);

/// The exact two-sided McNemar p-value: P(a split of fixed + broken discordant drives at least as
/// uneven as this one) when each is equally likely to go either way; 1 without discordant drives.
double mcnemar_p_value(long long fixed, long long broken);

struct ScenarioComparison {
  std::string name;
  long long first_seed = 0, drives = 0;     ///< the seeds both runs drove: first_seed … + drives − 1
  long long successes_a = 0, successes_b = 0;  ///< among those drives
  std::vector<long long> fixed;             ///< seeds that fail in A and not in B
  std::vector<long long> broken;            ///< seeds that fail in B and not in A
  double p_value = 1.0;
  /// Fallback cycles over those drives (summary.json's fallback.per_drive); −1: not recorded.
  long long fallback_a = -1, fallback_b = -1;
};

struct Comparison {
  std::vector<ScenarioComparison> scenarios;  ///< in A's order, the scenarios both ran
  std::vector<std::string> only_in_a, only_in_b;
  /// Configuration keys whose values differ (report::configuration_differences).
  std::vector<std::string> configuration_differences;
};

/// Compares the scenarios both summaries ran. Throws ResultsError (naming the scenario) for a
/// scenario whose run is incomplete (fewer drives than drives_per_scenario: which seeds ran is
/// then unknown), when a scenario's seed ranges do not overlap, or when no scenario is shared.
Comparison compare_runs(const Summary& a, const Summary& b);

/// The comparison as a text table, each changed drive by seed.
std::string comparison_table(const Comparison& comparison, const std::string& label_a, const std::string& label_b);

/// The comparison as JSON (docs/report.md, "Comparing two runs").
nlohmann::json comparison_json(const Comparison& comparison);

}  // namespace mpcb::report
