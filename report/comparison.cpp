#include "report/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace mpcb::report {

namespace {

using json = nlohmann::json;

/// A count summary.json must record for a comparison (−1 in Summary: not recorded).
long long recorded(long long value, const char* key) {
  if (value < 0) {
    throw ResultsError(std::string("summary.json: ") + key + ": not recorded (expected a summary of mpcb run)");
  }
  return value;
}

std::string percent(double fraction) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << 100.0 * fraction;
  return o.str();
}

std::string seed_list(const std::vector<long long>& seeds) {
  std::string out;
  for (long long s : seeds) out += (out.empty() ? "" : ", ") + std::to_string(s);
  return out;
}

}  // namespace

RateInterval wilson_interval(long long successes, long long drives, double z) {
  if (drives <= 0) return {};
  const double n = static_cast<double>(drives), p = static_cast<double>(successes) / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  // At 0 or all successes one end is exact (the formula lands an ulp inside it).
  return {successes <= 0 ? 0.0 : std::max(0.0, centre - half), successes >= drives ? 1.0 : std::min(1.0, centre + half)};
}

double mcnemar_p_value(long long fixed, long long broken) {
  const long long n = fixed + broken, k = std::min(fixed, broken);
  if (n <= 0) return 1.0;
  // 2 P(X ≤ k), X ~ Binomial(n, 1/2), summed in logarithms (n may be in the thousands).
  double tail = 0.0;
  const double log_all = std::lgamma(static_cast<double>(n) + 1.0) - static_cast<double>(n) * std::log(2.0);
  for (long long i = 0; i <= k; ++i) {
    tail += std::exp(log_all - std::lgamma(static_cast<double>(i) + 1.0) -
                     std::lgamma(static_cast<double>(n - i) + 1.0));
  }
  return std::min(1.0, 2.0 * tail);
}

Comparison compare_runs(const Summary& a, const Summary& b) {
  Comparison out;
  out.configuration_differences =
      configuration_differences(a.json.value("configuration", json()), b.json.value("configuration", json()));
  const long long seed_a = recorded(a.base_seed, "base_seed"), seed_b = recorded(b.base_seed, "base_seed");
  const long long per_a = recorded(a.drives_per_scenario, "drives_per_scenario"),
                  per_b = recorded(b.drives_per_scenario, "drives_per_scenario");
  std::map<std::string, const ScenarioSummary*> in_b;
  for (const ScenarioSummary& s : b.scenarios) in_b[s.name] = &s;
  for (const ScenarioSummary& sa : a.scenarios) {
    const auto it = in_b.find(sa.name);
    if (it == in_b.end()) {
      out.only_in_a.push_back(sa.name);
      continue;
    }
    const ScenarioSummary& sb = *it->second;
    in_b.erase(it);  // what stays is in B only
    for (const auto& [s, per, which] : {std::tuple{&sa, per_a, "A"}, std::tuple{&sb, per_b, "B"}}) {
      if (s->drives != per) {
        throw ResultsError("scenario " + s->name + ": run " + which + " drove " + std::to_string(s->drives) + " of " +
                           std::to_string(per) + " drives; which seeds is unknown until the run is complete");
      }
    }
    ScenarioComparison c;
    c.name = sa.name;
    c.first_seed = std::max(seed_a, seed_b);
    const long long end = std::min(seed_a + per_a, seed_b + per_b);
    if (end <= c.first_seed) {
      throw ResultsError("scenario " + sa.name + ": seeds " + std::to_string(seed_a) + "…" + std::to_string(seed_a + per_a - 1) +
                         " and " + std::to_string(seed_b) + "…" + std::to_string(seed_b + per_b - 1) +
                         " have no drive in common");
    }
    c.drives = end - c.first_seed;
    const auto in_range = [&](long long seed) { return seed >= c.first_seed && seed < end; };
    const auto failed_in = [&](const ScenarioSummary& sc) {
      std::set<long long> seeds;
      for (const Failure& f : sc.failures) {
        if (in_range(f.seed)) seeds.insert(f.seed);
      }
      return seeds;
    };
    const std::set<long long> failed_a = failed_in(sa), failed_b = failed_in(sb);
    c.successes_a = c.drives - static_cast<long long>(failed_a.size());
    c.successes_b = c.drives - static_cast<long long>(failed_b.size());
    std::set_difference(failed_a.begin(), failed_a.end(), failed_b.begin(), failed_b.end(), std::back_inserter(c.fixed));
    std::set_difference(failed_b.begin(), failed_b.end(), failed_a.begin(), failed_a.end(), std::back_inserter(c.broken));
    c.p_value = mcnemar_p_value(static_cast<long long>(c.fixed.size()), static_cast<long long>(c.broken.size()));
    const auto fallback_total = [&](const ScenarioSummary& sc) {
      if (!sc.fallback_recorded) return -1LL;
      long long sum = 0;
      for (const auto& [seed, n] : sc.fallback_cycles) sum += in_range(seed) ? n : 0;
      return sum;
    };
    c.fallback_a = fallback_total(sa);
    c.fallback_b = fallback_total(sb);
    out.scenarios.push_back(std::move(c));
  }
  for (const ScenarioSummary& sb : b.scenarios) {
    if (in_b.count(sb.name)) out.only_in_b.push_back(sb.name);  // in B's order
  }
  if (out.scenarios.empty()) throw ResultsError("the two runs have no scenario in common");
  return out;
}

std::string comparison_table(const Comparison& comparison, const std::string& label_a, const std::string& label_b) {
  std::ostringstream o;
  o << "A: " << label_a << "\nB: " << label_b << "\n";
  if (comparison.configuration_differences.empty()) {
    o << "configurations: the same\n";
  } else {
    std::string keys;
    for (const std::string& k : comparison.configuration_differences) keys += (keys.empty() ? "" : ", ") + k;
    o << "configurations differ in: " << keys << "\n";
  }
  o << "scenario      drives  A rate [95 % CI]       B rate [95 % CI]       fixed  broken  p (McNemar)  fallback cycles A -> B\n";
  const auto rate = [](long long successes, long long drives) {
    const RateInterval ci = wilson_interval(successes, drives);
    std::ostringstream r;
    r << std::setw(5) << percent(static_cast<double>(successes) / static_cast<double>(drives)) << " % [" << std::setw(5)
      << percent(ci.low) << ", " << std::setw(5) << percent(ci.high) << "]";
    return r.str();
  };
  const auto cycles = [](long long n) { return n < 0 ? std::string("-") : std::to_string(n); };
  for (const ScenarioComparison& c : comparison.scenarios) {
    std::ostringstream p;
    p << std::fixed << std::setprecision(3) << c.p_value;
    o << std::left << std::setw(12) << c.name << std::right << std::setw(8) << c.drives << "  " << rate(c.successes_a, c.drives)
      << "  " << rate(c.successes_b, c.drives) << std::setw(7) << c.fixed.size() << std::setw(8) << c.broken.size()
      << std::setw(13) << p.str() << "  " << cycles(c.fallback_a) << " -> " << cycles(c.fallback_b) << "\n";
  }
  for (const ScenarioComparison& c : comparison.scenarios) {
    if (!c.fixed.empty()) o << "  " << c.name << " fixed (fail in A only): " << seed_list(c.fixed) << "\n";
    if (!c.broken.empty()) o << "  " << c.name << " broken (fail in B only): " << seed_list(c.broken) << "\n";
  }
  for (const std::string& n : comparison.only_in_a) o << "  " << n << ": in A only, not compared\n";
  for (const std::string& n : comparison.only_in_b) o << "  " << n << ": in B only, not compared\n";
  return o.str();
}

nlohmann::json comparison_json(const Comparison& comparison) {
  json scenarios = json::object();
  for (const ScenarioComparison& c : comparison.scenarios) {
    const RateInterval ia = wilson_interval(c.successes_a, c.drives), ib = wilson_interval(c.successes_b, c.drives);
    const auto cycles = [](long long n) { return n < 0 ? json() : json(n); };
    scenarios[c.name] = {{"first_seed", c.first_seed},
                         {"drives", c.drives},
                         {"successes", {c.successes_a, c.successes_b}},
                         {"rate_ci95", {{ia.low, ia.high}, {ib.low, ib.high}}},
                         {"fixed", c.fixed},
                         {"broken", c.broken},
                         {"p_value", c.p_value},
                         {"fallback_cycles", {cycles(c.fallback_a), cycles(c.fallback_b)}}};
  }
  return {{"scenarios", scenarios},
          {"only_in_a", comparison.only_in_a},
          {"only_in_b", comparison.only_in_b},
          {"configuration_differences", comparison.configuration_differences}};
}

}  // namespace mpcb::report
