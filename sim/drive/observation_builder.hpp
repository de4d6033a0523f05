#pragma once
/// The observation the MPC Builder receives each cycle (builder/observation.hpp), built from the
/// world with perfect states:
///  - ego: Frenet pose of its centre of gravity on the ego's reference path; v, v_y, r, a, δ
///    straight from the plant;
///  - agents: every agent present now (Agent::present_at) whose centre is within observation_radius of the ego's centre, nearest
///    first (ties by id), as Frenet position of the centre, Frenet velocity (ṡ, ḋ; see
///    sim/road/frenet.hpp), heading relative to the path and footprint;
///  - curvature: the reference path's piecewise-constant κ(s) (exact: lines and arcs);
///  - d_min, d_max: the road surface's lateral bounds around the path at the ego's s;
///  - conflict zones (TI): every conflict area of the map the ego has not left, with the span of
///    ego positions where its footprint overlaps it and the agents' predicted occupancy
///    (sim/road/conflict_zone.hpp; simulation.occupancy_* of the scenario);
///  - zones: the scenario's road zones that overlap [s − observation_radius, s + observation_radius]
///    around the ego's s, as the scenario file places them.

#include "builder/observation.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/drive/world.hpp"

namespace mpcb::sim {

builder::Observation observe(const Scenario& scenario, const World& world);

}  // namespace mpcb::sim
