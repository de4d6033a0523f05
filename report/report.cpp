#include "report/report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>

#include "report/comparison.hpp"

#ifndef MPCB_REPORT_WEB_DIR
#define MPCB_REPORT_WEB_DIR ""
#endif

namespace mpcb::report {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string read_text(const fs::path& file, const std::string& hint) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("report: " + file.string() + " not found" + hint);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Six significant digits are millimetres on an 800 m road and keep small residuals: the
/// embedded logs shrink to about a third of their full-precision size.
void compact_numbers(json& j) {
  if (j.is_number_float()) {
    const double x = j.get<double>();
    if (std::isfinite(x)) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.6g", x);
      j = std::strtod(buf, nullptr);
    }
  } else if (j.is_array() || j.is_object()) {
    for (auto& v : j) compact_numbers(v);
  }
}

/// JSON that can sit inside <script type="application/json">: no "</script" nor "<!--" can
/// appear when every '<' is written as its \u escape (valid only inside strings, which is where
/// JSON can hold one).
std::string embeddable(const json& j) {
  const std::string s = j.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string out;
  out.reserve(s.size() + 64);
  for (const char ch : s) {
    if (ch == '<') out += "\\u003c";
    else out += ch;
  }
  return out;
}

/// A script that can be inlined: "</script" ends a script element wherever it stands, so write
/// it "<\/script" (the same text inside a JavaScript string or regular expression).
std::string inlinable_script(std::string s) {
  for (std::size_t pos = 0; (pos = s.find("</", pos)) != std::string::npos; pos += 2) {
    std::string next = s.substr(pos + 2, 6);
    for (char& ch : next) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (next == "script") s.replace(pos, 2, "<\\/");
  }
  return s;
}

/// Fills the template's markers in one pass over the template text, so a marker-like text inside
/// an inserted part is never replaced. Every marker must appear exactly once.
std::string fill_template(const std::string& text, const std::vector<std::pair<std::string, std::string>>& parts,
                          const fs::path& template_file) {
  std::vector<std::pair<std::size_t, std::size_t>> at;  // position in text, index in parts
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto pos = text.find(parts[i].first);
    if (pos == std::string::npos || text.find(parts[i].first, pos + 1) != std::string::npos)
      throw std::runtime_error("report: " + template_file.string() + " must hold the marker " + parts[i].first +
                               " exactly once");
    at.emplace_back(pos, i);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  std::size_t from = 0;
  for (const auto& [pos, i] : at) {
    out.append(text, from, pos - from);
    out += parts[i].second;
    from = pos + parts[i].first.size();
  }
  out.append(text, from, std::string::npos);
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

fs::path resolve_web_dir(const ReportOptions& options) {
  if (!options.web_dir.empty()) return options.web_dir;
  if (const char* env = std::getenv("MPCB_REPORT_WEB_DIR"); env && *env) return env;
  return MPCB_REPORT_WEB_DIR;
}

ReportInfo write_report(const fs::path& results_dir, const fs::path& out_html, const ReportOptions& options) {
  if (fs::is_directory(out_html)) {
    throw std::runtime_error("report: " + out_html.string() + " is a directory; --out takes a file name (e.g. " +
                             (out_html / "report.html").string() + ")");
  }
  // Front-end files first: a missing `npm ci` is the most likely setup error.
  const fs::path web = resolve_web_dir(options);
  if (web.empty() || !fs::is_directory(web))
    throw std::runtime_error("report: front-end folder '" + web.string() +
                             "' not found (set MPCB_REPORT_WEB_DIR to the project's report/web)");
  const fs::path plotly_js = web / "node_modules" / "plotly.js-dist-min" / "plotly.min.js";
  const std::string npm_hint = "; run `npm ci --prefix " + web.string() + "` (scripts/setup.sh does it)";
  const std::string plotly = read_text(plotly_js, npm_hint);
  const fs::path template_file = web / "template.html";
  std::string html = read_text(template_file, "");
  const std::string viewer = read_text(web / "viewer.js", "");
  const std::string style = read_text(web / "style.css", "");

  const Summary summary = load_summary(results_dir);
  const std::vector<DriveRef> chosen =
      options.drives.empty() ? default_drives(summary, options.max_failures) : named_drives(results_dir, options.drives);

  std::map<std::string, std::map<long long, std::string>> reasons;  // scenario → seed → reason
  for (const ScenarioSummary& sc : summary.scenarios)
    for (const Failure& f : sc.failures) reasons[sc.name][f.seed] = f.reason;

  ReportInfo info;
  json drives = json::array();
  for (const DriveRef& r : chosen) {
    const std::string display = (results_dir / r.file).string();
    json log = load_drive(results_dir / r.file, display);
    if (log["scenario"].get<std::string>() != r.scenario || log["seed"].get<long long>() != r.seed)
      throw ResultsError(display + ": scenario/seed: the file holds " + log["scenario"].get<std::string>() + " seed " +
                         std::to_string(log["seed"].get<long long>()) + ", its name says " + r.id);
    const std::string outcome = log["outcome"].get<std::string>();
    std::string reason;
    if (const auto it = reasons[r.scenario].find(r.seed); it != reasons[r.scenario].end()) reason = it->second;
    else if (log.contains("reason") && log["reason"].is_string()) reason = log["reason"].get<std::string>();
    else if (outcome != "success") reason = outcome;
    compact_numbers(log);
    drives.push_back({{"id", r.id},
                      {"scenario", r.scenario},
                      {"seed", r.seed},
                      {"outcome", outcome == "success" && reason.empty() ? "success" : "failure"},
                      {"reason", reason},
                      {"file", r.file.generic_string()},
                      {"log", std::move(log)}});
    info.drive_ids.push_back(r.id);
  }

  json intervals = json::object();  // Table II's row under the success rates
  for (const ScenarioSummary& sc : summary.scenarios) {
    const RateInterval ci = wilson_interval(sc.successes, sc.drives);
    intervals[sc.name] = {ci.low, ci.high};
  }
  json data = {{"title", options.title},
               {"generated", utc_now()},
               {"results_dir", fs::absolute(results_dir).lexically_normal().string()},
               {"label", options.label},
               {"summary", summary.json},
               {"success_intervals", std::move(intervals)},
               {"drives", std::move(drives)}};
  info.configuration_hash = summary.configuration_hash;
  if (!options.baseline.empty()) {
    const Summary base = load_summary(options.baseline);
    const json& ours_config = summary.json.contains("configuration") ? summary.json["configuration"] : json();
    const json& base_config = base.json.contains("configuration") ? base.json["configuration"] : json();
    info.baseline_label = options.baseline_label;
    if (info.baseline_label.empty()) {
      info.baseline_label = configuration_value(base_config, "gap_acceptance.enabled") == json(false)
                                ? "paper's set-up (gap acceptance off)"
                                : "baseline";
    }
    info.baseline_configuration_hash = base.configuration_hash;
    json differences = json::array();
    for (const std::string& key : configuration_differences(ours_config, base_config)) {
      differences.push_back({{"key", key},
                             {"ours", configuration_value(ours_config, key)},
                             {"baseline", configuration_value(base_config, key)}});
    }
    data["baseline"] = {{"label", info.baseline_label},
                        {"results_dir", fs::absolute(options.baseline).lexically_normal().string()},
                        {"summary", base.json},
                        {"differences", std::move(differences)}};
  }

  html = fill_template(html,
                       {{"{{TITLE}}", html_escape(options.title)},
                        {"/*MPCB:STYLE*/", style},
                        {"/*MPCB:DATA*/", embeddable(data)},
                        {"/*MPCB:PLOTLY*/", inlinable_script(plotly)},
                        {"/*MPCB:VIEWER*/", inlinable_script(viewer)}},
                       template_file);

  if (out_html.has_parent_path()) fs::create_directories(out_html.parent_path());
  const fs::path tmp = out_html.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("report: cannot write " + tmp.string());
    out << html;
    out.close();
    if (!out) {
      fs::remove(tmp);
      throw std::runtime_error("report: writing " + tmp.string() + " failed");
    }
  }
  std::error_code renamed;
  fs::rename(tmp, out_html, renamed);
  if (renamed) {  // e.g. the output is a directory: no temporary may stay behind
    fs::remove(tmp);
    throw std::runtime_error("report: cannot write " + out_html.string() + ": " + renamed.message());
  }
  info.html = out_html;
  info.bytes = fs::file_size(out_html);
  return info;
}

}  // namespace mpcb::report
