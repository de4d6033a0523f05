# mpc-builder: configuration of the MPC primitives (library part `primitives`).
#
# Every key below is required and no other key is allowed: copy this file and change values.
# Errors name the file, the line and the key. Units are SI. The math of each primitive, and how
# each value enters it, is in docs/primitives.md. Weights Q_* multiply squared terms of Table I
# ("{‖e‖²}_Q" = Σ q_i e_i²); all must be ≥ 0.

# Prediction horizon (paper: N = 300, Δτ = 0.01 s, so 3 s ahead).
horizon:
  steps: 300            # N, number of Euler steps (integer ≥ 1)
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
  cv:                   # crossing vehicle: circle pairs and the speed cost
    length: 4.5
    width: 1.8
    margin: 0.5
    speed_cost:
      q: 0.5
      range: 20.0
      width: 4.0
