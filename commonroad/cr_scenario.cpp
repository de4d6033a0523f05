#include "commonroad/cr_scenario.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace mpcb::commonroad {

bool CrLanelet::has_type(const std::string& type) const {
  return std::find(types.begin(), types.end(), type) != types.end();
}

Polyline CrLanelet::centre_line() const {
  Polyline c;
  for (std::size_t i = 0; i < left.size(); ++i) c.push_back(0.5 * (left[i] + right[i]));
  return c;
}

std::optional<double> TrafficSign::speed_limit() const {
  // The maximum-speed sign in the catalogues CommonRoad uses: German/Vienna-convention "274"
  // (used for DEU, FRA, ARG, ZAM, ...) and the US MUTCD "R2-1". Values are in m/s.
  for (const TrafficSignElement& e : elements) {
    if ((e.sign_id == "274" || e.sign_id == "R2-1") && !e.values.empty()) {
      double v = 0.0;
      const std::string& s = e.values.front();
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec == std::errc() && v > 0.0) return v;
    }
  }
  return std::nullopt;
}

std::string TrafficLight::color_at(int step) const {
  int period = 0;
  for (const TrafficLightPhase& p : cycle) period += p.duration;
  if (!active || period <= 0) return "inactive";
  int phase = (step - time_offset) % period;
  if (phase < 0) phase += period;
  for (const TrafficLightPhase& p : cycle) {
    if (phase < p.duration) return p.color;
    phase -= p.duration;
  }
  return cycle.back().color;
}

int TrafficLight::steps_until_red(int step) const {
  int period = 0;
  for (const TrafficLightPhase& p : cycle) period += p.duration;
  for (int k = 0; k <= period; ++k) {
    if (color_at(step + k) == "red") return k;
  }
  return -1;
}

const CrLanelet* Scenario::find_lanelet(int id) const {
  for (const CrLanelet& l : lanelets) {
    if (l.id == id) return &l;
  }
  return nullptr;
}

const CrLanelet& Scenario::lanelet(int id) const {
  const CrLanelet* l = find_lanelet(id);
  if (!l) throw std::out_of_range(file + ": no lanelet " + std::to_string(id));
  return *l;
}

const TrafficSign* Scenario::find_sign(int id) const {
  for (const TrafficSign& s : signs) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

const TrafficLight* Scenario::find_light(int id) const {
  for (const TrafficLight& s : lights) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

const Obstacle* Scenario::find_obstacle(int id) const {
  for (const Obstacle& o : obstacles) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

int Scenario::last_recorded_step() const {
  int last = 0;
  for (const Obstacle& o : obstacles) {
    if (!o.is_static) last = std::max(last, o.last_step());
  }
  return last;
}

}  // namespace mpcb::commonroad
