# mpc-builder: configuration of the MPC controller: the primitives (weights, limits, horizon;
# library part `primitives`), the C/GMRES solver, the Aggregator, gap acceptance, the builder and
# the controller. `mpcb run --config FILE` and `mpcb compose --config FILE` read it; without
# --config the built-in defaults apply, which equal this file (a test keeps the two equal).
#
# Every key below is required and no other key (nor section) is allowed: copy this file and change
# values. Errors name the file, the line and the key. `mpcb run --set key=value` (repeatable,
# dotted key: --set gap_acceptance.enabled=false) changes one value of the loaded file before it
# is checked. Units are SI. The math of each primitive, and how each value enters it, is in
# docs/primitives.md. Weights Q_* multiply squared terms of Table I ("{‖e‖²}_Q" = Σ q_i e_i²); all
# must be ≥ 0.

# Prediction horizon (paper: N = 300, Δτ = 0.01 s, so 3 s ahead).
horizon:
  steps: 300            # N, number of Euler steps (integer, 1 … 10000)
  dt: 0.01              # Δτ, step length [s] (> 0)

# Ego vehicle (docs/scenarios.md, "Common rules"). The ego state's (x, y) is its centre of gravity.
vehicle:
  length: 4.5           # bumper to bumper [m]
  width: 1.8            # [m]
  wheelbase: 2.7        # L [m]; must equal l_f + l_r
  l_f: 1.2              # centre of gravity to front axle [m]
  l_r: 1.5              # centre of gravity to rear axle [m]
  front_overhang: 1.05  # front axle to front bumper [m]; with these overhangs the CG is the centre of the footprint
  rear_overhang: 0.75   # rear axle to rear bumper [m]; l_f + l_r + overhangs must equal length
  mass: 1500.0          # m [kg] (DBM)
  yaw_inertia: 2250.0   # I_z [kg m²] (DBM)
  cornering_stiffness_front: 80000.0  # C_f [N/rad] (DBM, linear tyres)
  cornering_stiffness_rear: 80000.0   # C_r [N/rad]

# Limits (the ego's physical limits, docs/scenarios.md, "Common rules"). Defaults of the
# parameters of the same names.
limits:
  delta_min: -0.6       # δ_min [rad]: LK, Avoid, LC constraint δ_min − δ ≤ 0
  delta_max: 0.6        # δ_max [rad]: δ − δ_max ≤ 0
  ddelta_max: 1.0       # |δ̇| ≤ ddelta_max [rad/s]: plant saturation, for the solver (not in Table I)
  a_min: -8.0           # a_min [m/s²]: CS, ACC, Stop constraint a_min − a ≤ 0
  a_max: 3.0            # a_max [m/s²]: a − a_max ≤ 0
  jerk_max: 15.0        # |ȧ| ≤ jerk_max [m/s³]: plant saturation, for the solver (not in Table I)
  grip_use: 1.0         # CS, ACC, Stop: friction circle (v² tan δ / L)² + a² ≤ (grip_use μ̂ g)², μ̂ the
                        #   observed road friction (1 when not observed); (0, 1] (not in Table I)
  y_min: -5.0           # y_min [m]: default road edge bounding the ego footprint's corners; the builder
  y_max: 5.0            # y_max [m]   sets the road's edges (d_min, d_max) every cycle
  road_margin: 0.15     # ... moved this far inside the road [m]: the footprint keeps clear of the edge

# Reference line curvature κ(s), piecewise constant, steps smoothed by logistic functions.
reference_line:
  curvature_smoothing: 0.5  # width w of each step σ((s − s_i)/w) [m] (> 0)

# Covering circles for safety distances (DESIGN.md): each vehicle is covered by n circles of
# equal spacing along its length; radius = sqrt((length / 2n)² + (width / 2)²).
footprint:
  ego_circles: 3        # circles on the ego (1..4)
  vehicle_circles: 3    # circles on another vehicle, PV and CV (1..4)

# Terminal cost φ(x_N) = terminal_scale · Δτ · (state part of the stage cost at x_N):
# 1.0 is Table I's J_{0:N} read literally (stage N weighted like any other stage).
cost:
  terminal_scale: 1.0

# One section per primitive of Table I.
primitives:
  kbm:                  # kinematic bicycle
    lag_time: 0.05      # time constant of vy and r towards their kinematic values [s] (> 0)
  dbm:                  # dynamic bicycle, linear tyres
    speed_floor: 1.0    # slip angles use max(v, speed_floor), smoothed [m/s] (> 0)
    speed_floor_width: 0.2  # softness of that floor [m/s] (> 0)
  lk:                   # lane keep: Q_lk on (y − y_ref, ẏ, θ, θ̇, δ − δ_κ, δ̇)
    q_y: 1.0
    q_y_dot: 0.7        # lateral speed ẏ: sqrt(q_y_dot / q_y) ≈ 0.8 s, the lateral time constant
    q_theta: 2.0
    q_theta_dot: 0.5
    q_delta: 1.0
    q_delta_dot: 1.0
  avoid:                # avoid a static obstacle: Q_av on (ẏ, θ, θ̇, δ − δ_κ, δ̇), no lateral reference
    q_y_dot: 0.7
    q_theta: 2.0
    q_theta_dot: 0.5
    q_delta: 1.0
    q_delta_dot: 1.0
    q_y_pass: 0.3       # q_y towards the passing lane's centre once a side is chosen (0 until then)
    obstacle_size: 1.5  # side of the square obstacle [m]; its circle has radius size/√2
    margin: 0.5         # d_safe^av = r_ego + r_obstacle + margin [m]
  lc:                   # lane change: Q_lc on (y − y_ref, ẏ, θ, θ̇, δ − δ_κ, δ̇)
    q_y: 1.0
    q_y_dot: 1.5        # ≈ 1.2 s lateral time constant: a 3.5 m change takes about 4 s
    q_theta: 2.0
    q_theta_dot: 0.5
    q_delta: 1.0
    q_delta_dot: 1.0
    d_safe: 10.0        # d_safe^lc: |x − x_pv| to the target-lane vehicle, centre to centre [m]
    gate_offset: 3.0    # ... required where |y − y_ref| < gate_offset (the ego entering the target lane;
    gate_width: 0.25    #   its near edge crosses a 3.5 m lane's line at 2.65), blended over gate_width [m]
  cs:                   # constant speed: Q_cs on (v − v_ref, a, ȧ)
    q_v: 1.0
    q_a: 0.5
    q_jerk: 0.1
  acc:                  # adaptive cruise: Q_acc on (gap − d_acc, a, ȧ)
    q_gap: 0.1
    q_a: 0.5
    q_jerk: 0.1
    d_acc: 20.0         # default target gap, bumper to bumper [m]
    d_safe: 5.0         # d_safe^acc: smallest gap, bumper to bumper [m]
    lead_length: 4.5    # default length of the lead vehicle [m]
  stop:                 # stop before a line: Q_stop on (x_front − (x_stop − target_gap), v, a, ȧ)
    q_x: 0.5            # sqrt(q_x / q_v) ≈ 0.7 /s: within the 3 s horizon the stop converges
    q_v: 1.0
    q_a: 0.5
    q_jerk: 0.1
    target_gap: 0.15    # the front bumper aims this far before the line [m] (the barrier of
                        #   d_safe holds it back a little more: it rests ≈ 0.13 m before)
    d_safe: 0.1         # d_safe^stop: the front bumper stays this far before the line [m]
  ped:                  # pedestrian: ego circles vs one pedestrian circle
    radius: 0.3         # default pedestrian radius [m]
    margin: 0.5         # d_safe^ped = r_ego + radius + margin [m]; the circles over-cover the ego's
                        #   sides by 0.27 m: 0.77 m between bodies side by side, and on SD's 6 m road
                        #   the ego can pass a pedestrian walking 2.5 m from an edge
    speed_cost:         # Table I's {‖v‖²}_Q_ped, faded out with distance d (ego centre to agent):
      q: 0.1            #   q · v² · σ((range − d) / width)
      range: 15.0       #   [m] distance of half weight
      width: 3.0        #   [m] (> 0)
  pv:                   # parallel vehicle: circle pairs, no cost
    length: 4.5         # default footprint of the other vehicle [m]
    width: 1.8
    margin: 0.5         # d_safe^pv = r_ego + r_pv + margin per circle pair [m]
    predict_braking: true  # an observed deceleration goes on to a standstill over the horizon
                        #   (false: constant velocity, as Table I)
  cv:                   # crossing vehicle: circle pairs and the speed cost
    length: 4.5
    width: 1.8
    margin: 0.5
    speed_cost:
      q: 0.5
      range: 20.0
      width: 4.0

# C/GMRES solver (solver/settings.hpp, docs/solver.md). Its N and Δτ are horizon.steps and
# horizon.dt; its input bounds |δ̇| ≤ limits.ddelta_max, |ȧ| ≤ limits.jerk_max.
solver:
  horizon_growth: 0.0   # α of the growing horizon T(t) = T_f (1 − e^{−α t}) [1/s]; 0: T_f from the start (≥ 0)
  zeta: 100.0           # ζ of the stabilised continuation dF/dt = −ζ F [1/s] (> 0)
  sampling_period: 0.01 # Δt of one update, U ← U + Δt U̇ [s] (> 0)
  kmax: 10              # GMRES iterations per update (integer ≥ 1)
  state_derivative: linearized  # F_x ẋ of an update: linearized (from the linearisation, in the
                        #   sweep of F_U U̇; no second evaluation) or difference (F at x + h ẋ)
  difference_step: 1.0e-8  # h of the differences of F_x ẋ + F_t (> 0, below 1e-2)
  constraint_curvature: exact  # curvature of the g rows in F_U: exact (ψ'' ∇g∇gᵀ + ψ' ∇²g) or
                        #   gauss-newton (without ψ' ∇²g: ≈ 30 % faster, tracks worse); F is the same
  barrier_weight: 0.01  # r of the barrier ψ(g) = −r ln(−g) (> 0)
  barrier_relaxation: 0.01  # δ: below −g = δ the barrier continues as a quadratic (> 0)
  newton_tolerance: 1.0e-8  # Newton-GMRES stops at ‖F‖ ≤ this (2-norm over all stages) (> 0)
  newton_max_iterations: 50 # Newton iterations of the cold start at most (integer ≥ 0)
  newton_kmax: 50       # Krylov dimension of one Newton step (integer ≥ 1)
  newton_forcing: 0.1   # η of the inexact Newton steps while running, ‖F_U d + F‖ ≤ η ‖F‖, in (0, 1)
  switch_newton_iterations: 4   # Newton iterations after a problem switch (integer ≥ 0)
  newton_settled_residual: 1.0  # those, and the ones below, stop at ‖F‖ ≤ this (0: all run)
  recovery_residual: 100.0      # an update starting above this ‖F‖ first runs ... (0: never)
  recovery_newton_iterations: 1 #   ... this many Newton iterations (integer ≥ 0)
  restart_residual: 10000.0     # still above this ‖F‖ after the recovery: restart from the cheapest
                                #   of itself, the shifted previous plan and zero inputs (0: never)
  restart_newton_iterations: 5  #   ... and this many Newton iterations from there (integer ≥ 0)
  correction_residual: 100.0    # above this ‖F‖ (after those) the correction −ζF is line-searched (0: never)
  evaluation_budget: 12 # evaluations of the terms in one update at most, Newton iterations
                        #   included (integer; 0: unbounded, else ≥ 2)
  threads: 1            # threads of one evaluation: 1 or 2 (results bit-identical)
  failure_residual: 1.0e6   # ‖F‖ above this (or not finite) is a failed update (> 0)

# Aggregator (builder/aggregator.hpp): the rules that pick the primitive set each cycle.
aggregator:
  kbm_max_speed: 5.0    # KBM at or below this speed, DBM above (paper) [m/s] (≥ 0)
  hysteresis: 0.25      # half-width of the switching band around kbm_max_speed [m/s] (≥ 0, ≤ kbm_max_speed)
  consider_distance: 60.0  # agents farther from the ego are left out [m] (> 0)
  max_parallel: 8       # PV primitives at most, nearest first (integer ≥ 0)
  max_crossing: 3       # CV primitives at most (integer ≥ 0)
  max_pedestrians: 3    # PED primitives at most (integer ≥ 0)
  crossing_heading: 0.6 # a vehicle heading farther than this from the reference line's is a CV [rad] (in (0, π/2))
  lc_merged_offset: 1.0 # the lane change has merged once the ego centre is this close to the
                        #   target lane's centre: LC's distance row then keeps to the vehicle ahead [m] (≥ 0)

# Gap acceptance (builder/gap_acceptance.hpp): rewrites the task command before the Aggregator,
# deciding *when* the ego may enter others' space (the MPC decides how).
gap_acceptance:
  enabled: true         # false: the task command passes unchanged (the paper's set-up: the MPC
                        #   alone decides when to turn and to change lanes)
  release_extra: 0.3    # a waiting ego goes when a gap passes with its times and distances
                        #   × (1 + release_extra): no toggling at the margin (≥ 0)
  zones:                # Stop before a conflict zone (junction's crossed lane, crosswalk) until it can pass
    enabled: true
    go_acceleration: 1.0    # assumed acceleration towards v_ref when going [m/s²] (> 0)
    time_before: 1.0        # a zone must be free this long before the ego enters [s] (≥ 0)
    time_after: 1.5         # ... and this long after it has left [s] (≥ 0)
    max_deceleration: 3.0   # yield only if the ego can stop at this deceleration or less [m/s²] (> 0)
    stop_margin: 0.5        # the ego centre waits this far before the zone's entry [m] (≥ 0)
    join_gap: 1.0           # zones closer than this along the line form one [m] (≥ 0)
    crossing_pedestrians: true  # a pedestrian walking across the ego's path makes a zone of its own
    crossing_speed: 0.2     # ... from this lateral speed [m/s] (> 0)
    crossing_margin: 0.5    # ... where it meets the ego's width grown by this each side [m] (≥ 0)
    crossing_horizon: 10.0  # ... its walk predicted this far ahead [s] (> 0)
    keep_clear: true        # waiting, the ego's footprint stays out of the way across of a pedestrian standing
    keep_clear_reach: 2.5   # ... within this of its corridor (who may set off at any moment) [m] (≥ 0)
    paused_crossers: true   # a crossing pedestrian standing still in the corridor, or within keep_clear_reach
                            #   short of it on its way across, holds its place as a zone
  lane_change:          # keep the lane (and follow its lead) until the target lane has a gap
    enabled: true
    merge_time: 3.0         # the ego is assumed to need this to reach the target lane [s] (> 0)
    merge_acceleration: 2.0 # towards v_ref meanwhile (the speed it merges at) [m/s²] (≥ 0)
    min_gap: 3.0            # bumper gap left at the end of the merge [m] (≥ 0), plus
    time_gap_ahead: 0.3     #   this × the ego's speed to the vehicle ahead [s] (≥ 0)
    time_gap_behind: 0.3    #   this × the follower's speed to the vehicle behind [s] (≥ 0)
    lane_half_width: 1.75   # a vehicle this close to a lane centre is in the lane [m] (> 0)
    follow_gap: 20.0        # ACC's target gap to the vehicle ahead while waiting [m] (> 0)
    started_offset: 0.5     # this far from its lane's centre the ego is committed to the change [m] (≥ 0)
    squeeze_time: 20.0      # a gap that slower vehicles ahead and faster ones behind close must stay open
                            #   this long after the merge [s] (≥ 0; 0: not checked)
    drop_speed: 2.0         # while waiting, the set speed drops this far below a blocking vehicle ahead
                            #   or alongside in the target lane, to fall in behind it, or rises this far
                            #   above one close behind that does not pass [m/s] (≥ 0)
    urgent_time: 10.0       # the ego's own lane is closing when a faster follower and a slower lead leave
                            #   it less room than this [s] (≥ 0; 0: never); the merge is then judged at
    urgent_acceleration: 3.0 #  this instead of merge_acceleration [m/s²] (≥ 0)
    urgent_time_gap_scale: 0.0 #  and the time gaps (time_gap_ahead, _behind) scaled by this (≥ 0): min_gap alone
    merge_deceleration: 2.0 # behind a slower target-lane vehicle the ego brakes to its speed at this over
                            #   the merge [m/s²] (≥ 0; 0: assumed to close at its own speed throughout)
  avoid:                # an Avoid task without a passing side passes on a side lane a lane change would take now
    enabled: true
    lane_width: 3.5         # a passing lane's centre is this far beside the obstacle's lane [m] (> 0)
    standing_speed: 0.5     # of two free sides, the one whose lane is blocked further on by a road user
                            #   standing (slower than this) beyond the obstacle [m/s] (> 0)
    trap_time: 3.0          # a side lane blocked so again less than this × the ego's speed beyond the
                            #   obstacle is a trap: the other side, once free to pass through [s] (≥ 0; 0: off)
  follow:               # constant speed becomes ACC on a slower vehicle ahead in the task's lane
    enabled: true
    gap: 20.0               # ACC's target bumper gap [m] (> 0)
    look_ahead_time: 3.0    # ... once the ego would close to within gap in this time [s] (≥ 0)

# MPC Builder (builder/mpc_builder.hpp).
builder:
  task_change_newton_iterations: 2  # Newton iterations when the task changes a reference (d_ref,
                                    #   v_ref, gap, s_stop) or its kind on the same problem (integer ≥ 0)
  # When a plan is trusted (builder/plan_check.hpp); an untrusted plan is never applied.
  plan_check:
    enabled: true         # false: every plan is applied, as the paper does
    max_residual: 1000.0  # a plan whose optimality residual ‖F‖ is above this is not trusted (> 0)
    horizon: 2.0          # [s] of the plan whose safety rows (distance, road bounds, obstacle) are checked (≥ 0)
    stage_stride: 5       # every how many stages they are evaluated (integer ≥ 1)
    max_violation: 0.5    # [m] a safety row (margins included) may exceed 0 by this much, and by 5 cm more
                          #   than at the current state (≥ 0)
    max_bounds_violation: 0.15  # [m] the same for the road edges (their margin is road_margin): a corner
                                #   of the footprint may reach the edge, not leave the road (≥ 0)
  # What is applied instead (builder/minimal_risk.hpp): the last trusted plan, braking in lane, cruising
  # to a lane centre, braking into the task's lane, braking hard.
  minimal_risk:
    hold_time: 1.0        # [s] the last trusted plan, shifted, is a candidate this long (≥ 0)
    deceleration: 4.0     # [m/s²] braking target in lane (> 0; bounded by limits.a_min)
    lane_capture: 1.0     # [m] within this of the task's lane centre the ego holds that centre,
                          #   otherwise the lateral offset it had when braking began (> 0)
    lateral_gain: 1.0     # [1/s] lateral error to steering (Stanley law) (> 0)
    steering_time: 0.2    # [s] time constant of δ towards its target (> 0)
    accel_time: 0.3       # [s] time constant of a towards the braking target (> 0)
    speed_gain: 0.5       # [1/s] cruising to a lane centre: speed error to acceleration (> 0)
    grip_use: 0.8         # share of the lateral grip the friction circle leaves beside the acceleration
                          #   target that the steering may ask for: v² tan δ / L within it (0 < · ≤ 1)
    assumed_friction: 1.0 # μ for that limit when the road's friction is not observed (> 0)
  # A plan that keeps the ego standing under a constant-speed task is discarded (builder/stall_watch.hpp):
  # at v = 0 steering moves nothing, and the continuation can settle on a plan that never drives off.
  stall_watch:
    enabled: true
    speed: 0.1            # [m/s] below this the ego stands (> 0)
    time: 2.0             # [s] standing this long under a constant-speed task discards the plan, and again
                          #   every this long while it still stands (> 0)
    newton_iterations: 5  # Newton-GMRES iterations from zero inputs, within the cycle's evaluation budget
                          #   (integer ≥ 1)

# The MPC Builder as the simulator's controller (sim/drive/mpc_controller.hpp).
controller:
  max_fallback_cycles: 500 # consecutive cycles on the minimal-risk manoeuvre (no trusted plan) before
                           #   the drive ends with solver_failure (integer ≥ 0; 500 = 5 s at 100 Hz)
  prediction_stride: 10 # stages between the predicted points returned for the replay (integer ≥ 1)
