# OA_dense: OA with 3-5 obstacles in the ego lane instead of 1-3, an extra one in a side lane with
# probability 0.8 instead of 0.3, and 5-9 parallel vehicles instead of 2-6; nothing else changed (a
# tuning variant, not part of the benchmark: docs/scenarios.md, "Variants"). It brings onto tuning
# seeds the case OA showed only on 500 unseen drives: a slow or standing ego hit from behind.
scenario: OA
name: OA_dense

# --- Common to every scenario (docs/scenarios.md, "Common rules") -----------------------------
simulation:
  control_period: 0.01        # [s] the MPC Builder runs at 100 Hz
  plant_step: 0.001           # [s] RK4 step of the ego plant; must divide control_period
  observation_radius: 80.0    # [m] perfect states of every agent within this of the ego centre
  prediction_log_every: 10    # log predicted trajectories every n control cycles (0: never)
  occupancy_horizon: 10.0     # [s] conflict zones (TI): constant-velocity prediction of who occupies them,
  occupancy_step: 0.1         # [s]   sampled this often,
  occupancy_margin: 0.5       # [m]   with footprints grown by this
  observe_friction: true      # the controller observes ego_vehicle.friction (a friction estimate)

ego_vehicle:                  # the plant (not the MPC model); footprint centred at the CG
  length: 4.5                 # [m]
  width: 1.8                  # [m]
  lf: 1.2                     # [m] CG to front axle
  lr: 1.5                     # [m] CG to rear axle (wheelbase 2.7 m)
  mass: 1500.0                # [kg]
  yaw_inertia: 2250.0         # [kg m^2]
  cornering_stiffness_front: 80000.0   # [N/rad]
  cornering_stiffness_rear: 80000.0    # [N/rad]
  friction: 1.0               # tyre-road friction coefficient (tyre force saturation)
  steering_max: 0.6           # [rad]     |delta|
  steering_rate_max: 1.0      # [rad/s]   |delta rate|
  acceleration_min: -8.0      # [m/s^2]
  acceleration_max: 3.0       # [m/s^2]
  jerk_max: 15.0              # [m/s^3]
  kinematic_below: 1.0        # [m/s] purely kinematic single track below this speed
  dynamic_above: 3.0          # [m/s] purely dynamic single track above; blended in between
  relax_time: 0.05            # [s] kinematic model: vy, yaw rate relax onto their kinematic values

agents:
  vehicle_length: 4.5         # [m] rectangles
  vehicle_width: 1.8
  pedestrian_radius: 0.3      # [m] circles
  obstacle_size: 1.5          # [m] squares

spawn:                        # spawn sanity: each agent is redrawn until valid
  min_vehicle_gap: 10.0       # [m] bumper to bumper between vehicles of one lane (ego included)
  max_attempts: 1000          # draws per agent before the spawn fails with an error

erratic:                      # beyond the paper: road users that do not keep their motion (off here;
                              # scenarios/stress/ turns them on). Own random stream: other draws unchanged.
  braking_probability: 0.0    # each moving vehicle brakes hard once with this probability ...
  braking_time: [5.0, 20.0]   # [s]     starting then,
  braking_deceleration: [4.0, 8.0]  # [m/s^2] at this,
  braking_to_speed: [0.0, 3.0]      # [m/s]   down to this (capped at its speed),
  braking_hold: [1.0, 4.0]    # [s]     held this long, then back to its speed at
  resume_acceleration: 1.5    # [m/s^2]
  turn_back_probability: 0.0  # each walking pedestrian (without a pause of its own) stops ...
  turn_back_after: [1.0, 4.0] # [m] after walking this far,
  turn_back_pause: [0.0, 2.0] # [s] stands this long, then walks back the way it came and on

road:
  lanes: 3
  lane_width: 3.5             # [m]
  length: 700.0               # [m] the farthest obstacle the ranges allow is at X = 650 m

ego:
  lane: 1                     # the middle lane
  s: 50.0                     # [m] X of the ego centre at t = 0
  speed: 15.0                 # [m/s]

obstacles:                    # static, in the ego lane
  count: [3, 5]
  first_distance: [60.0, 120.0]   # [m] ahead of the ego
  spacing: [60.0, 120.0]          # [m] each next one after the previous
  lateral_offset: [-0.5, 0.5]     # [m] of the centre from the lane centre
  extra_probability: 0.8          # one extra obstacle at the centre of a random side lane
  extra_distance: [40.0, 200.0]   # [m] ahead of the ego

parallel_traffic:             # in the side lanes (each vehicle's lane drawn uniformly)
  count: [5, 9]
  offset: [-40.0, 150.0]      # [m] from 40 m behind to 150 m ahead of the ego
  speed: [12.0, 18.0]         # [m/s]

task:
  speed: 15.0                 # [m/s] constant speed throughout
  avoid_trigger: 50.0         # [m] avoid when an obstacle in the ego's lane is nearer than this
                              #     (its near face to the ego's front bumper)
  avoid_release: 10.0         # [m] ... until its far face is this far behind the rear bumper

end:
  beyond_last_obstacle: 20.0  # [m] success: the front bumper passes this far beyond the last
                              #     obstacle's centre
  time_limit: 60.0            # [s] (OA: 45 s) up to 620 m to drive
