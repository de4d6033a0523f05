# TI_stress: TI with more and faster crossing vehicles that may brake hard in the junction, more
# pedestrians that pause or turn back on the crosswalk, on a wet road (mu 0.6).
scenario: TI
name: TI_stress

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
  friction: 0.6               # tyre-road friction coefficient (tyre force saturation)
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

erratic:                      # road users that do not keep their motion (docs/scenarios.md, "Stress set")
  braking_probability: 0.4
  braking_time: [0.5, 12.0]
  braking_deceleration: [3.0, 5.5]
  braking_to_speed: [0.0, 3.0]
  braking_hold: [0.5, 3.0]
  resume_acceleration: 1.5
  turn_back_probability: 0.4
  turn_back_after: [1.0, 5.0]
  turn_back_pause: [0.0, 2.0]

road:
  lane_width: 3.5             # [m] one lane each way per road
  junction_size: 7.0          # [m] the junction box is junction_size x junction_size
  arm_length: 80.0            # [m] approach and exit arms
  turn_radius: 5.25           # [m] the ego's route: a circular arc tangent to both lane centres;
                              #     at most junction_size/2 + lane_width/2 (then it spans the box)

ego:
  front_gap_to_junction: 40.0 # [m] front bumper to the junction box at t = 0
  speed: 8.0                  # [m/s]

speed_reference:              # the route planner's reference speed
  near: 5.0                   # [m/s] while the ego is within near_distance of the junction box
  far: 8.0                    # [m/s] elsewhere
  near_distance: 20.0         # [m] along the route, front bumper before / rear bumper after the box

crossing_traffic:             # southbound, straight through, in the lane the ego must cross
  count: [2, 4]
  speed: [9.0, 14.0]          # [m/s]
  arrival_time: [1.0, 12.0]   # [s] their front bumper reaches the junction box
  min_separation: 2.0         # [s] between the arrivals of two crossing vehicles

pedestrians:                  # crossing the exit arm on a crosswalk, kerb to kerb
  count: [2, 6]
  crosswalk_distance: 3.0     # [m] from the junction box to the crosswalk's centre line
  crosswalk_width: 3.0        # [m] pedestrians walk anywhere across it (drawn uniformly)
  speed: [0.8, 2.0]           # [m/s]
  start_time: [0.0, 10.0]     # [s] they wait at the kerb until then; direction drawn 50/50
  stop_probability: 0.4       # one of them stops in the middle of the road ...
  stop_duration: [3.0, 8.0]   # [s] ... for this long, then goes on

end:
  exit_distance: 30.0         # [m] success: the rear bumper is this far into the exit arm
  time_limit: 40.0            # [s]
