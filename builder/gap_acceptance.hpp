#pragma once
/// Gap acceptance (an extension of the paper's Aggregator rules): the builder decides *when* the
/// ego may enter others' space, the MPC how. The MPC sees 3 s ahead, and its soft constraints
/// trade a little overlap against a large cost: left alone it crept into a junction's crossed
/// lane and was caught there, or pulled into the target lane beside a car. Two rules, each
/// rewriting the task command before the Aggregator picks the primitives:
///
///  - Conflict zones (builder/observation.hpp: the crossed lane of a junction, a crosswalk; and
///    the stretch of the ego's path a pedestrian walking across it will cross). From
///    the ego's state at the reference speed the rule predicts when the ego would enter and leave
///    each zone and compares that with the zones' predicted occupancy, with a safety time on each
///    side. Zones with no room for the ego between them are one: it enters the first only when it
///    can pass them all. When the gap is not acceptable and the ego can still stop comfortably
///    before the first zone, the longitudinal task becomes Stop at the zone's entry.
///  - Lane change. Until the target lane has a gap around the ego (bumper gaps to the vehicles
///    ahead and behind in it, after the merge time at the closing speeds, at least a minimum plus
///    a time gap), the ego keeps its lane (LK on the lane it started from) and follows the
///    vehicle ahead in it (ACC) instead of the commanded constant speed; then LC as commanded.
///    Over the merge the ego closes on a target-lane vehicle ahead only from a speed above that
///    vehicle's (behind it, the follow rule holds it at the vehicle's speed), braking towards it.
///    Once the ego has left its lane (lateral offset from it above `started_offset`) the change
///    is committed; before that a gap that closes again sends it back to waiting. A gap that
///    slower vehicles ahead and faster ones behind close (any of them: others pass through each
///    other here) is a squeeze: it is taken only if it stays open for `squeeze_time` after the
///    merge (the ego cannot leave it by braking or by speeding up). When the ego's own lane
///    closes the same way (a faster follower, a slower lead), staying is no option: the merge is
///    judged at the plant's acceleration instead of a comfortable one, and the ego waits close
///    behind its lead. While a vehicle ahead in the target lane or alongside blocks the gap, the
///    ego drops its set speed below that vehicle's by `drop_speed`, so that it falls in behind it
///    instead of riding beside it; it then cruises at that speed rather than following a lead in
///    its own lane that is faster (ACC would hold it at the lead's speed, beside the blocker). A
///    blocking vehicle close behind that does not pass is left behind (the ego speeds up past it)
///    or, with a slower lead in the way, let past.
///  - Following. Constant speed is a cruise control that never drives into a slower vehicle:
///    when a vehicle ahead in the lane of the lateral task (lane keep or lane change) is slower
///    than the reference and the ego would close to within `gap` of it in `look_ahead_time`, the
///    longitudinal task becomes ACC on it (the reference speed stays the set speed; the ACC gap is
///    the smaller of `gap` and the gap when following began, at least half of `gap`) — unless a
///    vehicle faster than that lead is within `gap` behind the ego in the lane. A lead at or above
///    the set speed is not followed: it pulls away by itself, and ACC (no set speed) would take
///    the ego past the set speed behind it. Left alone,
///    the MPC's soft distance rows let it close in at the cruise speed and then swerve out of the
///    lane around the slower vehicle.

#include <vector>

#include "builder/observation.hpp"
#include "builder/task_command.hpp"

namespace mpcb::builder {

struct ZoneGapSettings {
  bool enabled = true;
  double go_acceleration = 1.0;    ///< [m/s²] assumed acceleration towards v_ref when going
  double time_before = 1.0;        ///< [s] a zone must be free this long before the ego enters
  double time_after = 1.5;         ///< [s] and this long after it has left
  double max_deceleration = 3.0;   ///< [m/s²] yield only if the ego can stop at this or less
  double stop_margin = 0.5;        ///< [m] the ego centre waits this far before s_enter
  double join_gap = 1.0;           ///< [m] zones closer than this along the line form one
  /// A pedestrian walking across the ego's path makes a conflict zone of its own: where along
  /// the path the ego's footprint meets the pedestrian's straight walk across its corridor, and
  /// when the pedestrian is in that corridor. Vehicles cross where the map has a conflict area;
  /// a pedestrian crosses anywhere.
  bool crossing_pedestrians = true;
  double crossing_speed = 0.2;     ///< [m/s] a pedestrian crosses from this lateral speed
  double crossing_margin = 0.5;    ///< [m] the corridor is the ego's width grown by this each side
  double crossing_horizon = 10.0;  ///< [s] how far ahead its walk is predicted
  /// A pedestrian standing (slower than crossing_speed) beside the corridor, within
  /// keep_clear_reach of it, may set off across it at any moment: where the ego waits before a
  /// zone, its footprint stays out of that pedestrian's straight way across (the corridor's
  /// margin around it), so that one who sets off walks in front of the standing ego, not into
  /// it. The ego waits further back when it can still stop there; past that place, as soon as it
  /// can when its footprint then stays out of the ways themselves (their margin given up); else
  /// where it would have.
  bool keep_clear = true;
  double keep_clear_reach = 2.5;   ///< [m]
  /// A pedestrian that was crossing and stands still inside the corridor, or short of it within
  /// keep_clear_reach, has paused there and may walk on, or back, at any moment: its place is a
  /// zone occupied for crossing_horizon, so the ego waits before it instead of driving up to it
  /// (and into its way when it goes on).
  bool paused_crossers = true;
};

struct LaneChangeGapSettings {
  bool enabled = true;
  double merge_time = 3.0;         ///< [s] the ego is assumed to need this to reach the lane
  double merge_acceleration = 2.0; ///< [m/s²] towards v_ref meanwhile (the speed it merges at)
  double min_gap = 3.0;            ///< [m] bumper gap left at the end of the merge, plus
  double time_gap_ahead = 0.3;     ///< [s] × the ego's speed to the vehicle ahead
  double time_gap_behind = 0.3;    ///< [s] × the follower's speed to the vehicle behind
  double lane_half_width = 1.75;   ///< [m] a vehicle this close to a lane centre is in the lane
  double follow_gap = 20.0;        ///< [m] ACC's target gap to the vehicle ahead while waiting
  double started_offset = 0.5;     ///< [m] from its lane's centre the ego is committed
  double squeeze_time = 20.0;      ///< [s] a closing gap must stay open this long after the merge
  double drop_speed = 2.0;         ///< [m/s] below a blocking vehicle ahead or alongside while waiting
  /// [s] the ego's own lane is closing when a faster follower and a slower lead leave it less
  /// room than this (0: never): staying is then no option, and the merge is judged at
  double urgent_time = 10.0;
  double urgent_acceleration = 3.0;  ///< [m/s²] (the plant's limit) instead of merge_acceleration
  /// ... and with the time gaps (time_gap_ahead, time_gap_behind) scaled by this: a merge that
  /// leaves min_gap at matched speeds beats being hit from behind in a lane that has run out.
  double urgent_time_gap_scale = 0.0;
  /// [m/s²] behind a slower vehicle ahead in the target lane the ego brakes towards its speed at
  /// this over the merge (the follow rule's ACC on it), closing less than at its own speed
  /// (0: it is assumed to close at its own speed throughout).
  double merge_deceleration = 2.0;
};

/// The side an Avoid task passes its obstacle on, where the task gives none. Only on the saddle
/// of Avoid's cost: the ego still within lane_change.started_offset of the obstacle's lane
/// centre, and both side lanes (lane_width either side, on the road) such that a lane change
/// into them would be accepted now. Then the side whose lane is blocked further on (a road user
/// standing in it beside or beyond the obstacle), else the side the ego leans to, on the line the left.
/// The side stays once the ego has left its lane towards it; before, it goes when no longer
/// free. And off the saddle, a trap: a side lane blocked so soon beyond the obstacle that the ego
/// could not get back into its lane in between (trap_time) is taken by the plan the moment it
/// frees, so the other side is given once a lane change into it would be accepted as a passage
/// (the squeeze, which asks a lane to stay open for long, not counted), and kept while the trap
/// lasts and that holds. When neither side lane is a way round (trapped, taken or off the road,
/// one of them trapped), the lane beyond a trapped side lane is: given when it is on the road, no
/// trap itself and a lane change into it would be accepted, and no traffic moves in the lane
/// crossed; kept while that holds. No side: Table I's Avoid (no lateral reference).
struct AvoidPassSettings {
  bool enabled = true;
  double lane_width = 3.5;  ///< [m] between the obstacle's lane centre and a passing lane's
  /// [m/s] a road user slower than this standing in a side lane beyond the obstacle blocks it
  /// there: of two free sides the one blocked further on is taken.
  double standing_speed = 0.5;
  /// [s] × the ego's speed: a side lane blocked again (as above) less far than this beyond the
  /// obstacle is a trap — no way back into the ego's lane in between — and the other side is
  /// taken as soon as it is free, and kept while the trap lasts (0: no side is ever a trap).
  double trap_time = 3.0;
};

struct FollowSettings {
  bool enabled = true;
  double gap = 20.0;              ///< [m] ACC's target bumper gap (d_acc)
  double look_ahead_time = 3.0;   ///< [s] follow when the gap would close to `gap` within this
};

struct GapAcceptanceSettings {
  /// false: apply() passes the task command through unchanged (both rules off, as in the paper's
  /// set-up, where the MPC alone decides when to turn and to change lanes).
  bool enabled = true;
  ZoneGapSettings zones;
  LaneChangeGapSettings lane_change;
  AvoidPassSettings avoid;
  FollowSettings follow;
  /// While waiting, a gap must pass with its times and distances × (1 + release_extra) before
  /// the ego goes: a gap at the margin does not toggle the task every cycle.
  double release_extra = 0.3;

  /// Throws std::invalid_argument naming the setting when a value is out of range.
  void validate() const;
};

class GapAcceptance {
 public:
  /// `cg_to_front`, `ego_length` and `ego_width` [m]: the Stop line is the front bumper's; gaps
  /// are bumper gaps.
  GapAcceptance(GapAcceptanceSettings settings, double cg_to_front, double ego_length, double ego_width);

  /// The task to compose this cycle: `task`, or the task rewritten by a rule (never when the
  /// settings are not `enabled`).
  const TaskCommand& apply(const Observation& observation, const TaskCommand& task);

  /// The conflict-zone rule replaced the longitudinal task by Stop this cycle.
  bool yielding() const { return yielding_; }
  /// The lane-change rule kept the ego in its lane this cycle.
  bool waiting_for_gap() const { return waiting_; }
  /// The ego's own lane was closing this cycle (see LaneChangeGapSettings::urgent_time).
  bool urgent() const { return urgent_; }
  /// The vehicle the follow rule turned constant speed into ACC on this cycle (-1: none).
  int following() const { return following_; }
  void reset();

 private:
  void zones(const Observation& obs, const TaskCommand& task);
  /// The zones of the pedestrians crossing the ego's corridor (around its lateral offset and the
  /// task's d_ref) ahead of it: the first crossing_count_ of crossing_zones_.
  void collect_crossing_zones(const Observation& obs, const TaskCommand& task);
  /// One more crossing zone, of pedestrian `id`, occupied from t_from to t_to.
  void add_crossing_zone(int id, double s_enter, double s_exit, double t_from, double t_to);
  /// `s_wait` (an ego-centre position ahead of `s`) moved back until the footprint keeps clear
  /// of every standing pedestrian's way across (keep_clear_); `s_wait` itself when the ego at
  /// speed v cannot stop before the place that would need.
  double clear_of_standing(double s_wait, double s, double v) const;
  void lane_change(const Observation& obs, const TaskCommand& task);
  void follow(const Observation& obs);
  void avoid_side(const Observation& obs, const TaskCommand& task);
  /// While waiting: cruise at `blocker`'s speed less drop_speed, to fall in behind it.
  void drop_back(const TaskCommand& task, const AgentObservation& blocker, const AgentObservation* lead);
  /// A vehicle within follow.gap behind the ego in the lane at `d_ref`, faster than `v`.
  bool faster_close_behind(const Observation& obs, double d_ref, double v) const;
  /// The target-lane vehicle that closes the gap (nullptr: the gap is open), the ego merging at
  /// `merge_acceleration` towards v_ref (in a closing own lane, urgent(), the time gaps scaled
  /// by urgent_time_gap_scale); `squeeze`: also a gap that closes within squeeze_time;
  /// `moving_only`: road users standing in the lane (slower than avoid.standing_speed) ignored.
  const AgentObservation* target_lane_blocker(const Observation& obs, const TaskCommand& task, double scale,
                                              double merge_acceleration, bool squeeze = true,
                                              bool moving_only = false) const;
  /// Seconds until a faster follower and a slower lead of the lane at `d_ref` close the room the
  /// ego holds between them (infinity: they do not).
  double lane_closing_time(const Observation& obs, double d_ref) const;
  /// Seconds for the ego to cover `distance` from speed v0 towards v_ref at go_acceleration.
  double time_to_cover(double distance, double v0, double v_ref) const;

  GapAcceptanceSettings settings_;
  double cg_to_front_, ego_length_, ego_width_;
  std::vector<ConflictZone> crossing_zones_;  // this cycle's: the first crossing_count_ (storage
  std::size_t crossing_count_ = 0;            // kept, no allocation once grown)
  struct Interval {
    double enter, exit;  // ego-centre positions between which the footprint is in a way across
  };
  std::vector<Interval> keep_clear_;          // this cycle's standing pedestrians' ways across
  std::vector<int> crossers_, crossers_next_;  // pedestrians crossing or paused in the corridor
  bool yielding_ = false;
  bool waiting_ = false;
  bool urgent_ = false;
  bool dropping_back_ = false;          // waiting, cruising below a target-lane vehicle to fall in behind it
  int following_ = -1;                  // the vehicle the follow rule follows (-1: none)
  double follow_target_ = 0.0;          // its ACC gap, fixed while it follows that vehicle
  bool committed_ = false;              // the lane change has left its lane
  bool have_lane_ = false;              // lane_d_ref_ is known
  double lane_d_ref_ = 0.0;             // the lane the last lane keep held
  int passing_id_ = -1;                 // the obstacle a passing side was chosen for (-1: none)
  double pass_d_ = 0.0;                 // that side's lane centre
  bool changing_ = false;               // a lane change to change_d_ref_ is commanded
  double change_d_ref_ = 0.0;
  TaskCommand effective_;
  std::vector<std::size_t> order_;      // zones by s_enter, reused
};

}  // namespace mpcb::builder
