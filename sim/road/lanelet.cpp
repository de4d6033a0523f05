#include "sim/road/lanelet.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace mpcb::sim {

Polyline Lanelet::centre_line() const {
  Polyline c(left.size());
  for (std::size_t i = 0; i < left.size(); ++i) c[i] = 0.5 * (left[i] + right[i]);
  return c;
}

Polygon Lanelet::surface() const {
  Polygon p;
  p.vertices = left;
  p.vertices.insert(p.vertices.end(), right.rbegin(), right.rend());
  return p;
}

void LaneletMap::add(Lanelet lanelet) {
  const std::string where = "[mpcb::sim::LaneletMap::add] lanelet " + std::to_string(lanelet.id);
  if (has(lanelet.id)) throw std::invalid_argument(where + ": duplicate id");
  if (lanelet.left.size() < 2 || lanelet.left.size() != lanelet.right.size()) {
    throw std::invalid_argument(where + ": boundaries need the same number (>= 2) of vertices");
  }
  lanelets_.push_back(std::move(lanelet));
}

void LaneletMap::add_area(std::string name, Polygon area) {
  if (area.vertices.size() < 3) {
    throw std::invalid_argument("[mpcb::sim::LaneletMap::add_area] area '" + name +
                                "' needs at least 3 vertices");
  }
  areas_.emplace_back(std::move(name), std::move(area));
}

void LaneletMap::finalise() {
  for (Lanelet& l : lanelets_) l.predecessors.clear();
  for (const Lanelet& l : lanelets_) {
    const std::string where = "[mpcb::sim::LaneletMap::finalise] lanelet " + std::to_string(l.id);
    for (int s : l.successors) {
      if (!has(s)) throw std::invalid_argument(where + " names unknown successor " + std::to_string(s));
    }
    for (const auto& n : {l.left_neighbour, l.right_neighbour}) {
      if (n && !has(n->id)) {
        throw std::invalid_argument(where + " names unknown neighbour " + std::to_string(n->id));
      }
    }
  }
  for (const Lanelet& l : lanelets_) {
    for (int s : l.successors) {
      auto it = std::find_if(lanelets_.begin(), lanelets_.end(),
                             [s](const Lanelet& x) { return x.id == s; });
      it->predecessors.push_back(l.id);
    }
  }
}

bool LaneletMap::has(int id) const {
  return std::any_of(lanelets_.begin(), lanelets_.end(), [id](const Lanelet& l) { return l.id == id; });
}

const Lanelet& LaneletMap::get(int id) const {
  auto it = std::find_if(lanelets_.begin(), lanelets_.end(), [id](const Lanelet& l) { return l.id == id; });
  if (it == lanelets_.end()) {
    throw std::out_of_range("[mpcb::sim::LaneletMap::get] no lanelet " + std::to_string(id));
  }
  return *it;
}

Polyline LaneletMap::chain_centre_line(const std::vector<int>& ids) const {
  Polyline out;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const Lanelet& l = get(ids[k]);
    if (k > 0) {
      const auto& prev = get(ids[k - 1]).successors;
      if (std::find(prev.begin(), prev.end(), l.id) == prev.end()) {
        throw std::invalid_argument("[mpcb::sim::LaneletMap::chain_centre_line] lanelet " +
                                    std::to_string(l.id) + " is not a successor of " +
                                    std::to_string(ids[k - 1]));
      }
    }
    Polyline c = l.centre_line();
    auto first = c.begin();
    if (!out.empty() && (out.back() - c.front()).norm() < 1e-9) ++first;
    out.insert(out.end(), first, c.end());
  }
  return out;
}

namespace {
double distance_to_polyline(const Vec2& p, const Polyline& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) best = std::min(best, distance_to_segment(p, line[i - 1], line[i]));
  return best;
}
}  // namespace

std::pair<double, double> LaneletMap::lateral_extent(int id, const Vec2& p) const {
  // Walk outwards. `forward` says whether the current lanelet runs in the direction of `id`;
  // in a reversed lanelet, "our left" is its right.
  auto outer = [&](bool to_left) {
    const Lanelet* cur = &get(id);
    bool forward = true;
    for (std::size_t guard = 0; guard < lanelets_.size(); ++guard) {
      const bool use_left = (to_left == forward);
      const auto& next = use_left ? cur->left_neighbour : cur->right_neighbour;
      if (!next) break;
      forward = next->same_direction ? forward : !forward;
      cur = &get(next->id);
    }
    const bool use_left = (to_left == forward);
    return distance_to_polyline(p, use_left ? cur->left : cur->right);
  };
  return {outer(true), outer(false)};
}

}  // namespace mpcb::sim
