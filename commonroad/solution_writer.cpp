#include "commonroad/solution_writer.hpp"

#include <pugixml.hpp>

#include <charconv>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mpcb::commonroad {

namespace {

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string processor() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

/// The shortest text that reads back to the same double.
std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string list(const std::string& item, std::size_t n) {
  if (n == 1) return item;
  std::string out = "[";
  for (std::size_t i = 0; i < n; ++i) out += (i ? "," : "") + item;
  return out + "]";
}

std::string benchmark_id(const SolutionFile& s) {
  const std::size_t n = s.problems.size();
  return list("KS" + std::to_string(s.vehicle_type), n) + ":" + list(s.cost_function, n) + ":" +
         s.scenario_benchmark_id + ":2020a";
}

}  // namespace

std::string solution_xml(const SolutionFile& s) {
  if (s.problems.empty()) throw std::invalid_argument("a solution needs at least one planning problem");
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  pugi::xml_node root = doc.append_child("CommonRoadSolution");
  root.append_attribute("benchmark_id") = benchmark_id(s).c_str();
  root.append_attribute("date") = (s.date.empty() ? now_utc() : s.date).c_str();
  root.append_attribute("computation_time") = number(s.computation_time).c_str();
  root.append_attribute("processor_name") = (s.processor_name.empty() ? processor() : s.processor_name).c_str();
  for (const ProblemSolution& p : s.problems) {
    if (p.trajectory.empty()) {
      throw std::invalid_argument("planning problem " + std::to_string(p.planning_problem_id) + ": empty trajectory");
    }
    pugi::xml_node traj = root.append_child("ksTrajectory");
    traj.append_attribute("planningProblem") = p.planning_problem_id;
    for (std::size_t i = 0; i < p.trajectory.size(); ++i) {
      const KsState& k = p.trajectory[i];
      if (i > 0 && k.time != p.trajectory[i - 1].time + 1) {
        throw std::invalid_argument("planning problem " + std::to_string(p.planning_problem_id) + ": state at step " +
                                    std::to_string(k.time) + " does not follow step " + std::to_string(p.trajectory[i - 1].time));
      }
      pugi::xml_node st = traj.append_child("ksState");
      st.append_child("x").text() = number(k.x).c_str();
      st.append_child("y").text() = number(k.y).c_str();
      st.append_child("steeringAngle").text() = number(k.steering).c_str();
      st.append_child("velocity").text() = number(k.velocity).c_str();
      st.append_child("orientation").text() = number(k.orientation).c_str();
      st.append_child("time").text() = k.time;
    }
  }
  std::ostringstream out;
  doc.save(out, "  ");
  return out.str();
}

std::string solution_file_name(const SolutionFile& s) {
  std::string id = benchmark_id(s);
  for (char& c : id) {
    if (c == ':' || c == '[' || c == ']' || c == ',') c = '_';
  }
  return "solution_" + id + ".xml";
}

}  // namespace mpcb::commonroad
