#include "builder/plan_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace mpcb::builder {
namespace {

/// "PV(3)/distance[4]" → "distance".
std::string term_of(const std::string& label) {
  const std::size_t slash = label.rfind('/');
  const std::size_t bracket = label.rfind('[');
  const std::size_t from = slash == std::string::npos ? 0 : slash + 1;
  const std::size_t to = bracket == std::string::npos || bracket < from ? label.size() : bracket;
  return label.substr(from, to - from);
}

std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

}  // namespace

void PlanCheckSettings::validate() const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("[mpcb::builder::PlanCheckSettings] " + what);
  };
  if (!(max_residual > 0.0)) fail("max_residual must be > 0");
  if (!(horizon >= 0.0 && std::isfinite(horizon))) fail("horizon must be finite and >= 0 s");
  if (stage_stride < 1) fail("stage_stride must be >= 1");
  if (!(max_violation >= 0.0 && std::isfinite(max_violation))) fail("max_violation must be finite and >= 0 m");
  if (!(max_bounds_violation >= 0.0 && std::isfinite(max_bounds_violation))) {
    fail("max_bounds_violation must be finite and >= 0 m");
  }
}

PlanCheck::PlanCheck(PlanCheckSettings settings) : settings_(std::move(settings)) {
  settings_.validate();
}

const PlanCheck::CheckedRows& PlanCheck::rows_of(const ocp::Problem& problem) {
  CheckedRows& r = rows_[&problem];
  if (static_cast<int>(r.labels.size()) != problem.ng()) {
    r.labels = problem.inequality_labels();
    r.rows.clear();
    r.limits.clear();
    for (int i = 0; i < static_cast<int>(r.labels.size()); ++i) {
      const std::string term = term_of(r.labels[static_cast<std::size_t>(i)]);
      if (std::find(settings_.terms.begin(), settings_.terms.end(), term) != settings_.terms.end()) {
        r.rows.push_back(i);
        r.limits.push_back(term == "bounds" ? settings_.max_bounds_violation : settings_.max_violation);
      }
    }
  }
  return r;
}

PlanCheck::Scan PlanCheck::scan(const ocp::Problem& problem, std::span<const double> z,
                                double stage_dt, double horizon) {
  Scan out;
  out.worst = -std::numeric_limits<double>::infinity();
  const CheckedRows& rows = rows_of(problem);
  if (rows.rows.empty()) return out;
  const int nz = problem.nz();
  const int stages = static_cast<int>(z.size()) / std::max(nz, 1);
  const int last = std::min(stages - 1, static_cast<int>(std::floor(horizon / stage_dt + 1e-9)));
  g_.resize(static_cast<std::size_t>(problem.ng()));
  threshold_.resize(g_.size());
  for (int k = 0; k <= last; k += settings_.stage_stride) {
    problem.inequalities(z.data() + static_cast<std::ptrdiff_t>(k) * nz, g_.data());
    for (std::size_t j = 0; j < rows.rows.size(); ++j) {
      const int i = rows.rows[j];
      const auto r = static_cast<std::size_t>(i);
      out.worst = std::max(out.worst, g_[r]);
      if (k == 0) {
        threshold_[r] = std::max(rows.limits[j], g_[r] + 0.05);
      } else if (out.first.stage < 0 && g_[r] > threshold_[r]) {
        out.first = {k, i, g_[r]};
      }
    }
  }
  return out;
}

const std::string& PlanCheck::label(const ocp::Problem& problem, int row) {
  return rows_of(problem).labels.at(static_cast<std::size_t>(row));
}

PlanVerdict PlanCheck::check(const ocp::Problem& problem, std::span<const double> z,
                             double stage_dt, double residual, solver::Status status) {
  PlanVerdict v;
  if (!settings_.enabled) return v;
  if (status == solver::Status::kFailed) {
    v.trusted = false;
    v.reason = "solver failed (residual " + format("%.3g", residual) + ")";
    return v;
  }
  if (!std::isfinite(residual) || residual > settings_.max_residual) {
    v.trusted = false;
    v.reason = format("residual %.3g above %.3g", residual, settings_.max_residual);
    return v;
  }
  for (const double x : z) {
    if (!std::isfinite(x)) {
      v.trusted = false;
      v.reason = "non-finite predicted trajectory";
      return v;
    }
  }
  const Scan scanned = scan(problem, z, stage_dt, settings_.horizon);
  v.worst_violation = std::isfinite(scanned.worst) ? scanned.worst : 0.0;
  const Intrusion& in = scanned.first;
  if (in.stage >= 0) {
    v.trusted = false;
    v.intrusion = true;
    v.reason = label(problem, in.row) +
               format(" exceeded by %.2f m at %.2f s of the plan", in.value, in.stage * stage_dt);
  }
  return v;
}

}  // namespace mpcb::builder
