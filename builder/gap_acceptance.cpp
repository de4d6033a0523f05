#include "builder/gap_acceptance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mpcb::builder {

namespace {

/// A vehicle driving along the reference line in the ego's direction (as the Aggregator's PV).
bool drives_along(const AgentObservation& a) {
  return a.kind == AgentKind::kVehicle && std::cos(a.heading) > std::cos(0.6);
}

/// A vehicle driving along the line in the lane whose centre is at offset `d_ref`.
bool in_lane(const AgentObservation& a, double d_ref, double half_width) {
  return drives_along(a) && std::abs(a.d - d_ref) < half_width;
}

/// The nearest vehicle ahead of the ego in the lane at d_ref (nullptr: none).
const AgentObservation* nearest_ahead(const Observation& obs, double d_ref, double half_width) {
  const AgentObservation* lead = nullptr;
  for (const AgentObservation& a : obs.agents) {
    if (a.s <= obs.ego.s || !in_lane(a, d_ref, half_width)) continue;
    if (!lead || a.s < lead->s) lead = &a;
  }
  return lead;
}

}  // namespace

void GapAcceptanceSettings::validate() const {
  auto check = [](bool ok, const char* name) {
    if (!ok) {
      throw std::invalid_argument(std::string("[mpcb::builder::GapAcceptanceSettings] ") + name +
                                  " is out of range");
    }
  };
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  check(positive(zones.go_acceleration), "zones.go_acceleration");
  check(non_negative(zones.time_before), "zones.time_before");
  check(non_negative(zones.time_after), "zones.time_after");
  check(positive(zones.max_deceleration), "zones.max_deceleration");
  check(non_negative(zones.stop_margin), "zones.stop_margin");
  check(non_negative(zones.join_gap), "zones.join_gap");
  check(positive(zones.crossing_speed), "zones.crossing_speed");
  check(non_negative(zones.crossing_margin), "zones.crossing_margin");
  check(positive(zones.crossing_horizon), "zones.crossing_horizon");
  check(non_negative(zones.keep_clear_reach), "zones.keep_clear_reach");
  check(positive(lane_change.merge_time), "lane_change.merge_time");
  check(non_negative(lane_change.merge_acceleration), "lane_change.merge_acceleration");
  check(non_negative(lane_change.min_gap), "lane_change.min_gap");
  check(non_negative(lane_change.time_gap_ahead), "lane_change.time_gap_ahead");
  check(non_negative(lane_change.time_gap_behind), "lane_change.time_gap_behind");
  check(positive(lane_change.lane_half_width), "lane_change.lane_half_width");
  check(positive(lane_change.follow_gap), "lane_change.follow_gap");
  check(non_negative(lane_change.started_offset), "lane_change.started_offset");
  check(non_negative(lane_change.squeeze_time), "lane_change.squeeze_time");
  check(non_negative(lane_change.drop_speed), "lane_change.drop_speed");
  check(non_negative(lane_change.urgent_time), "lane_change.urgent_time");
  check(non_negative(lane_change.urgent_acceleration), "lane_change.urgent_acceleration");
  check(non_negative(lane_change.merge_deceleration), "lane_change.merge_deceleration");
  check(positive(avoid.lane_width), "avoid.lane_width");
  check(positive(avoid.standing_speed), "avoid.standing_speed");
  check(non_negative(avoid.trap_time), "avoid.trap_time");
  check(positive(follow.gap), "follow.gap");
  check(non_negative(follow.look_ahead_time), "follow.look_ahead_time");
  check(non_negative(release_extra), "release_extra");
}

GapAcceptance::GapAcceptance(GapAcceptanceSettings settings, double cg_to_front, double ego_length,
                             double ego_width)
    : settings_(settings), cg_to_front_(cg_to_front), ego_length_(ego_length), ego_width_(ego_width) {
  settings_.validate();
}

void GapAcceptance::reset() {
  yielding_ = waiting_ = urgent_ = dropping_back_ = committed_ = have_lane_ = changing_ = false;
  following_ = passing_id_ = -1;
  crossers_.clear();
}

const TaskCommand& GapAcceptance::apply(const Observation& obs, const TaskCommand& task) {
  effective_ = task;
  if (!settings_.enabled) {
    yielding_ = waiting_ = urgent_ = dropping_back_ = false;
    following_ = passing_id_ = -1;
    return effective_;
  }
  lane_change(obs, task);
  avoid_side(obs, task);
  follow(obs);
  zones(obs, effective_);
  return effective_;
}

// --- Lane change -------------------------------------------------------------------------------

void GapAcceptance::lane_change(const Observation& obs, const TaskCommand& task) {
  const bool was_waiting = waiting_;
  waiting_ = urgent_ = false;
  dropping_back_ = false;
  if (task.lateral == LateralTask::kLaneKeep) {
    have_lane_ = true;
    lane_d_ref_ = task.d_ref;
  }
  if (task.lateral != LateralTask::kLaneChange) {
    changing_ = committed_ = false;
    return;
  }
  const LaneChangeGapSettings& s = settings_.lane_change;
  if (!changing_ || change_d_ref_ != task.d_ref) {
    changing_ = true;
    change_d_ref_ = task.d_ref;
    committed_ = false;
    if (!have_lane_) {  // a lane change from the first cycle: the lane is where the ego is
      have_lane_ = true;
      lane_d_ref_ = obs.ego.d;
    }
  }
  if (!s.enabled || committed_ || std::abs(lane_d_ref_ - task.d_ref) < s.lane_half_width) return;
  if (std::abs(obs.ego.d - lane_d_ref_) > s.started_offset) {
    committed_ = true;
    return;
  }
  urgent_ = lane_closing_time(obs, lane_d_ref_) < s.urgent_time;
  const AgentObservation* blocker =
      target_lane_blocker(obs, task, was_waiting ? 1.0 + settings_.release_extra : 1.0,
                          urgent_ ? std::max(s.merge_acceleration, s.urgent_acceleration) : s.merge_acceleration);
  if (!blocker) return;

  waiting_ = true;
  effective_.lateral = LateralTask::kLaneKeep;
  effective_.d_ref = lane_d_ref_;
  if (task.longitudinal != LongitudinalTask::kConstantSpeed) return;
  const AgentObservation* lead = nearest_ahead(obs, lane_d_ref_, s.lane_half_width);
  if (lead) {
    effective_.longitudinal = LongitudinalTask::kAdaptiveCruise;
    effective_.lead_id = lead->id;
    // In a closing lane the room behind is what runs out: close up to the lead (the gap the
    // merge asks for ahead), which leaves the faster follower the rest.
    effective_.gap = urgent_ ? std::min(s.follow_gap, s.min_gap + s.time_gap_ahead * std::max(obs.ego.v, 0.0))
                             : s.follow_gap;
  }
  // Riding beside (or closing on) a vehicle of the target lane that the ego cannot pass (its set
  // speed, or its lead's, is not clearly faster) keeps the gap shut: fall in behind it instead.
  const double reachable = lead ? std::min(task.v_ref, lead->vs) : task.v_ref;
  const bool behind = blocker->s - obs.ego.s <= -0.5 * (ego_length_ + blocker->length);
  if (!behind && reachable < blocker->vs + s.drop_speed) {
    drop_back(task, *blocker, lead);
    return;
  }
  // A vehicle close behind in the target lane that is not clearly faster stays there: pull ahead
  // of it if the ego's lead lets it, else let it pass.
  if (behind && blocker->vs < reachable + s.drop_speed) {
    const double v_up = blocker->vs + s.drop_speed;
    if (v_up <= task.v_ref + 2.0 * s.drop_speed && (!lead || lead->vs >= v_up)) {
      effective_.longitudinal = LongitudinalTask::kConstantSpeed;
      effective_.v_ref = v_up;
    } else if (!faster_close_behind(obs, lane_d_ref_, blocker->vs - s.drop_speed)) {
      drop_back(task, *blocker, lead);
    }
  }
}

void GapAcceptance::drop_back(const TaskCommand& task, const AgentObservation& blocker, const AgentObservation* lead) {
  const double v_drop = std::max(0.0, std::min(task.v_ref, blocker.vs - settings_.lane_change.drop_speed));
  effective_.v_ref = v_drop;
  // ACC on a lead faster than that would hold the ego at the lead's speed, beside the blocker
  // (ACC has no set speed): cruise at v_drop and let the lead pull away.
  if (lead && lead->vs > v_drop) {
    effective_.longitudinal = LongitudinalTask::kConstantSpeed;
    dropping_back_ = true;
  }
}

bool GapAcceptance::faster_close_behind(const Observation& obs, double d_ref, double v) const {
  for (const AgentObservation& a : obs.agents) {
    if (a.s >= obs.ego.s || !in_lane(a, d_ref, settings_.lane_change.lane_half_width)) continue;
    const double gap = obs.ego.s - a.s - 0.5 * (ego_length_ + a.length);
    if (gap < settings_.follow.gap && a.vs > v) return true;
  }
  return false;
}

double GapAcceptance::lane_closing_time(const Observation& obs, double d_ref) const {
  const LaneChangeGapSettings& s = settings_.lane_change;
  const AgentObservation* lead = nearest_ahead(obs, d_ref, s.lane_half_width);
  if (!lead) return std::numeric_limits<double>::infinity();
  const AgentObservation* follower = nullptr;
  for (const AgentObservation& a : obs.agents) {
    if (a.s > obs.ego.s || !in_lane(a, d_ref, s.lane_half_width)) continue;
    if (!follower || a.s > follower->s) follower = &a;
  }
  if (!follower || follower->vs <= lead->vs) return std::numeric_limits<double>::infinity();
  const double room = lead->s - follower->s - 0.5 * (lead->length + follower->length) - ego_length_;
  return std::max(room, 0.0) / (follower->vs - lead->vs);
}

const AgentObservation* GapAcceptance::target_lane_blocker(const Observation& obs, const TaskCommand& task,
                                                          double scale, double merge_acceleration, bool squeeze,
                                                          bool moving_only) const {
  const LaneChangeGapSettings& s = settings_.lane_change;
  const double v = std::max(obs.ego.v, 0.0);
  const double dv_max = 0.5 * merge_acceleration * s.merge_time;
  const double v_merge = v + std::clamp(task.v_ref - v, -dv_max, dv_max);  // mean over the merge
  // Where the ego and each vehicle are when the merge ends: which vehicles are ahead of it then.
  const double ego_end = obs.ego.s + v_merge * s.merge_time;
  const auto end_of = [&](const AgentObservation& a) { return a.s + a.vs * s.merge_time; };
  // Closing on a slower vehicle ahead at `dv`, braking to its speed at merge_deceleration: the
  // distance closed over the merge.
  const auto closed_behind = [&](double dv) {
    const double b = s.merge_deceleration, t = s.merge_time;
    if (dv <= 0.0 || b <= 0.0) return dv * t;
    return dv <= b * t ? 0.5 * dv * dv / b : dv * t - 0.5 * b * t * t;
  };
  // A squeeze: squeeze_time after the merge the ego must still fit behind every vehicle that is
  // ahead of it at the end of the merge and ahead of every one behind it. Other road users do
  // not react and pass through each other here, so a faster follower further back or a slower
  // vehicle beyond the one just ahead closes the room as surely as the nearest ones do. The
  // bounds are a minimum and a maximum of straight lines in time: if the room is there at both
  // ends of the span, it is there throughout.
  const double t_squeeze = s.merge_time + scale * s.squeeze_time;
  const double time_gaps = urgent_ ? s.urgent_time_gap_scale : 1.0;  // a closing own lane: min_gap suffices
  // Infinite while no vehicle bounds that side: the room is then never short.
  double room_ahead = std::numeric_limits<double>::infinity();
  double room_behind = -std::numeric_limits<double>::infinity();
  const AgentObservation* squeezer = nullptr;  // the vehicle behind that bounds the room at t_squeeze
  for (const AgentObservation& a : obs.agents) {
    if (!in_lane(a, task.d_ref, s.lane_half_width)) continue;
    if (moving_only && std::hypot(a.vs, a.vd) < settings_.avoid.standing_speed) continue;
    const double ds = a.s - obs.ego.s;
    const double half = 0.5 * (ego_length_ + a.length);
    const bool ahead = ds >= 0.0;
    const double gap_now = std::abs(ds) - half;
    // Behind a vehicle ahead the ego does not speed past it during the merge (the follow rule
    // turns cruising into ACC on it): it closes only from a speed above the vehicle's.
    const double closing = ahead ? std::min(v_merge, std::max(v, a.vs)) - a.vs : a.vs - v_merge;
    const double gap_end = gap_now - (ahead ? closed_behind(closing) : closing * s.merge_time);
    const double need =
        s.min_gap + time_gaps * (ahead ? s.time_gap_ahead * v_merge : s.time_gap_behind * std::max(a.vs, 0.0));
    if (gap_now < scale * s.min_gap || gap_end < scale * need) return &a;
    const double at_squeeze = a.s + a.vs * t_squeeze;
    if (end_of(a) >= ego_end) {
      room_ahead = std::min(room_ahead, at_squeeze - 0.5 * a.length);
    } else if (at_squeeze + 0.5 * a.length > room_behind) {
      room_behind = at_squeeze + 0.5 * a.length;
      squeezer = &a;
    }
  }
  if (squeeze && squeezer && room_ahead - room_behind < ego_length_ + 2.0 * s.min_gap) return squeezer;
  return nullptr;
}

// --- Avoid: the passing side ------------------------------------------------------------------

void GapAcceptance::avoid_side(const Observation& obs, const TaskCommand& task) {
  const AvoidPassSettings& s = settings_.avoid;
  const AgentObservation* obstacle = task.lateral == LateralTask::kAvoid ? obs.find_agent(task.avoid_id) : nullptr;
  if (!s.enabled || !obstacle || !std::isnan(task.pass_d)) {  // off, no Avoid, or the task chose
    passing_id_ = -1;
    return;
  }
  if (passing_id_ != obstacle->id) passing_id_ = -1;
  const double lane = task.d_ref;  // the obstacle's lane, which the ego was in
  const double lean = obs.ego.d - lane;
  const bool centred = std::abs(lean) <= settings_.lane_change.started_offset;
  // Once the ego has left its lane towards the chosen side, that side stays to the end.
  if (passing_id_ >= 0 && !centred && (pass_d_ - lane) * lean > 0.0) {
    effective_.pass_d = pass_d_;
    return;
  }
  // Otherwise a side is given (or kept) only to a centred ego: see the saddle below.
  if (!centred) {
    passing_id_ = -1;
    return;
  }
  const double half = 0.5 * ego_width_;
  // `squeeze`: a lane the ego passes through, not one it stays in, need not stay open for long.
  const auto free_side = [&](double d, bool squeeze = true, bool moving_only = false) {
    if (d - half < obs.d_min || d + half > obs.d_max) return false;  // off the road
    TaskCommand into = task;
    into.d_ref = d;
    return target_lane_blocker(obs, into, 1.0, settings_.lane_change.merge_acceleration, squeeze, moving_only) ==
           nullptr;
  };
  const double left = lane + s.lane_width, right = lane - s.lane_width;
  // Where a side lane is blocked anyway: the nearest road user standing in it that is not
  // behind the obstacle (one alongside it shuts that side at once; a lane that ends at another
  // obstacle further on is the worse way round), as a distance beyond the obstacle.
  const auto blocked_at = [&](double d) {
    double at = std::numeric_limits<double>::infinity();
    for (const AgentObservation& a : obs.agents) {
      if (a.kind == AgentKind::kPedestrian || a.id == obstacle->id ||
          a.s + 0.5 * a.length < obstacle->s - 0.5 * obstacle->length ||
          std::hypot(a.vs, a.vd) >= s.standing_speed || std::abs(a.d - d) >= settings_.lane_change.lane_half_width) {
        continue;
      }
      at = std::min(at, a.s - obstacle->s);
    }
    return at;
  };
  const double at_left = blocked_at(left), at_right = blocked_at(right);
  // A side blocked again so soon beyond the obstacle that the ego could not get back into its
  // own lane in between is a trap: whoever frees it first, the other side is the way round.
  const double reach = s.trap_time * std::max(obs.ego.v, 0.0);
  const bool trap_left = at_left < reach, trap_right = at_right < reach;
  // Through a trapped side lane into the lane beyond it, on the road and itself no trap: the way
  // round when the side lanes offer none (both shut beside and beyond the obstacle, or one off the
  // road). The side lane is crossed before what stands in it (that is the trap), so only traffic
  // moving in it counts, and it need not stay open for long; the lane beyond is a lane entered.
  const auto two_over = [&](bool to_left, bool keep) {
    const double near = to_left ? left : right, far = near + (near - lane);
    if (!(to_left ? trap_left : trap_right) || !(blocked_at(far) >= reach)) return false;
    return free_side(near, false, true) && free_side(far, !keep);
  };
  // Only a centred ego with both sides free is on the saddle of Avoid's cost between the two
  // ways round (where the plan brakes until the obstacle rows are steep enough to tip it one
  // way); with one side taken, the other vehicles' rows already push it to the free one — unless
  // the taken one is a trap, which the plan takes as soon as it frees. A side chosen stays while
  // it is free (a side chosen against a trap, while the trap lasts); otherwise no side.
  if (passing_id_ >= 0) {
    const bool beyond = std::abs(pass_d_ - lane) > 1.5 * s.lane_width;
    const bool to_left = pass_d_ > lane;
    bool keep = false;
    if (beyond) {
      keep = two_over(to_left, true);
    } else {
      const bool against_trap = to_left ? trap_right && !trap_left : trap_left && !trap_right;
      keep = free_side(pass_d_) || (against_trap && free_side(pass_d_, false));
    }
    if (keep) {
      effective_.pass_d = pass_d_;
    } else {
      passing_id_ = -1;
    }
    return;
  }
  double d = 0.0;
  if (free_side(left) && free_side(right)) {
    // The side blocked furthest on; alike, the one the ego leans to (the left one on the line).
    d = at_left != at_right ? (at_left > at_right ? left : right) : (lean < 0.0 ? right : left);
  } else if (trap_left != trap_right && free_side(trap_left ? right : left, false)) {
    d = trap_left ? right : left;  // the way round that is no trap, free to pass through
  } else if (trap_left || trap_right) {
    // No side lane is a way round (a trap, and the other side one too or not free): two lanes
    // over, the side the ego leans to first.
    const bool lean_left = lean >= 0.0;
    if (two_over(lean_left, false)) {
      d = lean_left ? left + s.lane_width : right - s.lane_width;
    } else if (two_over(!lean_left, false)) {
      d = lean_left ? right - s.lane_width : left + s.lane_width;
    } else {
      return;
    }
  } else {
    return;
  }
  passing_id_ = obstacle->id;
  pass_d_ = d;
  effective_.pass_d = d;
}

// --- Following ---------------------------------------------------------------------------------

void GapAcceptance::follow(const Observation& obs) {
  const FollowSettings& f = settings_.follow;
  const int was = following_;
  following_ = -1;
  if (!f.enabled || effective_.longitudinal != LongitudinalTask::kConstantSpeed ||
      effective_.lateral == LateralTask::kAvoid) {
    return;
  }
  const AgentObservation* lead = nearest_ahead(obs, effective_.d_ref, settings_.lane_change.lane_half_width);
  if (!lead) return;
  // Dropping back behind a target-lane vehicle: a lead that is not slower pulls away by itself.
  if (dropping_back_ && lead->vs >= effective_.v_ref) return;
  // Boxed in: a faster vehicle close behind in the lane. Slowing to the lead's speed is what
  // gets the ego hit (other road users do not react here); the MPC keeps its distances to both.
  if (faster_close_behind(obs, effective_.d_ref, lead->vs)) return;
  const double gap = lead->s - obs.ego.s - 0.5 * (ego_length_ + lead->length);
  const double closing = std::max(obs.ego.v - lead->vs, 0.0);
  const double scale = lead->id == was ? 1.0 + settings_.release_extra : 1.0;
  // A lead not slower than the set speed pulls away from a cruising ego; following it (ACC has
  // no set speed) would take the ego past the set speed behind it.
  if (lead->vs >= effective_.v_ref) return;
  if (gap < scale * (f.gap + closing * f.look_ahead_time)) {
    // A lead already nearer than the gap: ACC's gap cost would brake hard to open it (with
    // whoever follows close behind); hold the gap found instead, down to half the target.
    if (lead->id != was) follow_target_ = std::clamp(gap, 0.5 * f.gap, f.gap);
    following_ = lead->id;
    effective_.longitudinal = LongitudinalTask::kAdaptiveCruise;
    effective_.lead_id = lead->id;
    effective_.gap = follow_target_;
  }
}

// --- Conflict zones ----------------------------------------------------------------------------

double GapAcceptance::time_to_cover(double distance, double v0, double v_ref) const {
  if (distance <= 0.0) return 0.0;
  const double a = settings_.zones.go_acceleration;
  v0 = std::max(v0, 0.0);
  if (v0 >= v_ref) return distance / std::max(v_ref, 1e-3);  // slowing to v_ref: v_ref bounds it
  const double t_acc = (v_ref - v0) / a;
  const double d_acc = 0.5 * (v0 + v_ref) * t_acc;
  if (distance <= d_acc) return (std::sqrt(v0 * v0 + 2.0 * a * distance) - v0) / a;
  return t_acc + (distance - d_acc) / v_ref;
}

void GapAcceptance::collect_crossing_zones(const Observation& obs, const TaskCommand& task) {
  const ZoneGapSettings& set = settings_.zones;
  crossing_count_ = 0;
  keep_clear_.clear();
  crossers_next_.clear();
  if (!set.crossing_pedestrians) {
    crossers_.clear();
    return;
  }
  // The corridor the ego sweeps: its width grown by the margin, around where it is and where the
  // lateral task takes it.
  const double half = 0.5 * ego_width_ + set.crossing_margin;
  const double lo = std::min(obs.ego.d, task.d_ref) - half, hi = std::max(obs.ego.d, task.d_ref) + half;
  for (const AgentObservation& a : obs.agents) {
    if (a.kind != AgentKind::kPedestrian) continue;
    const double r = 0.5 * std::max(a.length, a.width);
    if (std::abs(a.vd) < set.crossing_speed) {
      if (std::hypot(a.vs, a.vd) >= set.crossing_speed) continue;  // walking along the corridor
      const double beside = std::max(lo - r - a.d, a.d - r - hi);
      // Where the ego's footprint meets its place (ego centres), grown by the margin.
      const Interval place{a.s - r - set.crossing_margin - cg_to_front_,
                           a.s + r + set.crossing_margin + (ego_length_ - cg_to_front_)};
      if (set.paused_crossers && beside <= set.keep_clear_reach &&
          std::find(crossers_.begin(), crossers_.end(), a.id) != crossers_.end()) {
        // Paused inside the corridor, or short of it on its way across: its place is taken for
        // the horizon, whichever way it goes on.
        if (place.exit > obs.ego.s) add_crossing_zone(a.id, place.enter, place.exit, 0.0, set.crossing_horizon);
        continue;
      }
      // Standing beside the corridor (not in it: the PED rows keep the ego off those).
      if (set.keep_clear && beside > 0.0 && beside <= set.keep_clear_reach) keep_clear_.push_back(place);
      continue;
    }
    // When its centre is within r of the corridor, walking straight on.
    const double t_a = (lo - r - a.d) / a.vd, t_b = (hi + r - a.d) / a.vd;
    const double t_from = std::max(0.0, std::min(t_a, t_b));
    const double t_to = std::min(set.crossing_horizon, std::max(t_a, t_b));
    if (t_to <= t_from) continue;  // walked past the corridor, or reaches it beyond the horizon
    const double s_a = a.s + a.vs * t_from, s_b = a.s + a.vs * t_to;
    const double s_exit = std::max(s_a, s_b) + r + set.crossing_margin + (ego_length_ - cg_to_front_);
    if (s_exit <= obs.ego.s) continue;  // behind the ego
    add_crossing_zone(a.id, std::min(s_a, s_b) - r - set.crossing_margin - cg_to_front_, s_exit, t_from, t_to);
  }
  crossers_.swap(crossers_next_);
}

void GapAcceptance::add_crossing_zone(int id, double s_enter, double s_exit, double t_from, double t_to) {
  crossers_next_.push_back(id);
  if (crossing_count_ == crossing_zones_.size()) crossing_zones_.emplace_back();
  ConflictZone& z = crossing_zones_[crossing_count_++];
  z.s_enter = s_enter;
  z.s_exit = s_exit;
  z.occupancy.assign(1, {id, t_from, t_to});
}

void GapAcceptance::zones(const Observation& obs, const TaskCommand& task) {
  const ZoneGapSettings& set = settings_.zones;
  const bool active = set.enabled && task.longitudinal != LongitudinalTask::kStop;
  if (active) collect_crossing_zones(obs, task);
  // The map's zones, then the crossing pedestrians': zone(i), i < count.
  const std::size_t map_count = obs.conflict_zones.size(), count = map_count + crossing_count_;
  const auto zone = [&](std::size_t i) -> const ConflictZone& {
    return i < map_count ? obs.conflict_zones[i] : crossing_zones_[i - map_count];
  };
  if (!active || count == 0) {
    yielding_ = false;
    return;
  }
  // The first group of zones the ego has not left: zones joined while there is no room between.
  const double s = obs.ego.s;
  double s_enter = 0.0, s_exit = -1e300;
  bool found = false;
  std::size_t first = 0, last = 0;
  std::vector<std::size_t>& order = order_;
  order.resize(count);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return zone(a).s_enter < zone(b).s_enter;
  });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const ConflictZone& z = zone(order[k]);
    if (found && z.s_enter > s_exit + set.join_gap) break;
    if (!found && z.s_exit <= s) continue;
    if (!found) {
      found = true;
      first = k;
      s_enter = z.s_enter;
    }
    last = k;
    s_exit = std::max(s_exit, z.s_exit);
  }
  const double s_wait = s_enter - set.stop_margin;
  const double v = std::max(obs.ego.v, 0.0);
  // Committed: past the waiting point, or (not yet yielding) unable to stop before it.
  const bool committed =
      !found || s > s_wait || (!yielding_ && v * v > 2.0 * set.max_deceleration * (s_wait - s));
  if (committed) {
    yielding_ = false;
    return;
  }
  const double v_go = task.longitudinal == LongitudinalTask::kConstantSpeed ? task.v_ref : std::max(v, 1.0);
  const double scale = yielding_ ? 1.0 + settings_.release_extra : 1.0;
  const double before = scale * set.time_before, after = scale * set.time_after;
  bool conflict = v_go <= 0.0;
  for (std::size_t k = first; k <= last && !conflict; ++k) {
    const ConflictZone& z = zone(order[k]);
    const double t_in = time_to_cover(z.s_enter - s, v, v_go) - before;
    const double t_out = time_to_cover(z.s_exit - s, v, v_go) + after;
    for (const ConflictZone::Occupancy& o : z.occupancy) {
      if (o.t_from < t_out && o.t_to > t_in) {
        conflict = true;
        break;
      }
    }
  }
  yielding_ = conflict;
  if (yielding_) {
    effective_.longitudinal = LongitudinalTask::kStop;
    effective_.s_stop = clear_of_standing(s_wait, s, v) + cg_to_front_;
  }
}

double GapAcceptance::clear_of_standing(double s_wait, double s, double v) const {
  const ZoneGapSettings& set = settings_.zones;
  double wait = s_wait;
  // Each pass moves the wait behind one way across it overlaps; at most one pass per way.
  for (std::size_t pass = 0; pass <= keep_clear_.size(); ++pass) {
    bool moved = false;
    for (const Interval& w : keep_clear_) {
      if (w.enter < wait && wait < w.exit) {
        wait = w.enter - set.stop_margin;
        moved = true;
      }
    }
    if (!moved) break;
  }
  const double soonest = s + v * v / (2.0 * set.max_deceleration);
  if (wait >= soonest) return wait;
  // Too late to wait clear with the margin: the soonest comfortable stop, as long as the footprint
  // stays out of the ways themselves there (stopping later would put it inside one).
  for (const Interval& w : keep_clear_) {
    if (w.enter + set.crossing_margin < soonest && soonest < w.exit - set.crossing_margin) return s_wait;
  }
  return std::min(soonest, s_wait);
}

}  // namespace mpcb::builder
