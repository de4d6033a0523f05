# SD_dense: SD with 5-9 pedestrians instead of 2-6, nothing else changed (a tuning variant,
# not part of the benchmark: docs/scenarios.md, "Variants"). More pedestrians bring onto tuning
# seeds the cases that failed SD on the unseen range: a pedestrian crossing or walking into the
# ego while it stands or creeps among others.
scenario: SD
name: SD_dense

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
  width: 6.0                  # [m] no lane markings
  length: 160.0               # [m]
  stop_line: 130.0            # [m] X of the stop line

ego:
  s: 5.0                      # [m] X of the ego centre at t = 0 (on the centre line)
  speed: 5.0                  # [m/s]

pedestrians:
  count: [5, 9]
  crossing_probability: 0.6   # crossing (perpendicular, from a random kerb); else walking along
  speed: [0.5, 1.5]           # [m/s]
  start_time: [0.0, 20.0]     # [s] they stand at their start point until then
  position: [20.0, 125.0]     # [m] X of the start point
  edge_distance: [0.5, 2.5]   # [m] walking along: centre's distance from a random edge; direction 50/50

task:
  speed: 5.0                  # [m/s] reference speed
  stop_trigger: 30.0          # [m] stop command once the stop line is nearer than this to the front bumper

end:
  stop_window: 1.0            # [m] success: standing with the front bumper within this before
                              #     the stop line, and not beyond it
  standstill_speed: 0.05      # [m/s] |v| below this counts as standing ...
  standstill_time: 1.0        # [s]   ... for this long
  time_limit: 60.0            # [s]
