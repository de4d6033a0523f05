"""Type stub of mpcbuilder._core, the C++ part of mpcbuilder (python/src/). Kept by hand beside
the bindings; test_problem.py checks that it names every public attribute of the module."""

from __future__ import annotations

import enum
from os import PathLike
from typing import Dict, List, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

ArrayLike = Union[npt.ArrayLike, Sequence[float]]

class ScenarioError(ValueError): ...
class ResultsError(ValueError): ...

# --- configuration --------------------------------------------------------------------------

class SolverSettings:
    steps: int
    dt: float
    horizon_growth: float
    zeta: float
    sampling_period: float
    kmax: int
    difference_step: float
    state_derivative: str
    constraint_curvature: str
    barrier_weight: float
    barrier_relaxation: float
    input_bounds: List[float]
    newton_tolerance: float
    newton_max_iterations: int
    newton_kmax: int
    newton_forcing: float
    switch_newton_iterations: int
    newton_settled_residual: float
    recovery_residual: float
    recovery_newton_iterations: int
    restart_residual: float
    restart_newton_iterations: int
    evaluation_budget: int
    threads: int
    failure_residual: float
    def __init__(self, **fields: object) -> None: ...
    def validate(self) -> None: ...

class Configuration:
    def __init__(self, path: str = "", set: Sequence[str] = ()) -> None: ...
    @property
    def source(self) -> str: ...
    @property
    def hash(self) -> str: ...
    solver: SolverSettings
    def to_dict(self) -> dict: ...
    def effective_solver_settings(self) -> SolverSettings: ...

# --- problems -------------------------------------------------------------------------------

class Block:
    name: str
    variables: List[str]
    offset: int
    member: int
    controlled: bool
    size: int

class Member:
    name: str
    exclusive_group: str
    parameter_offset: int
    num_parameters: int
    inequality_offset: int
    num_inequalities: int
    equality_offset: int
    num_equalities: int
    num_stage_costs: int
    num_terminal_costs: int

class PrimitiveRequest:
    type: str
    slot: int
    reads_block: str
    def __init__(self, type: str, slot: int = -1, reads_block: str = "") -> None: ...
    def instance_name(self) -> str: ...

class Problem:
    nx: int
    nu: int
    nz: int
    ng: int
    nh: int
    steps: int
    dt: float
    inputs: List[str]
    blocks: List[Block]
    members: List[Member]
    state_names: List[str]
    stage_cost_labels: List[str]
    terminal_cost_labels: List[str]
    inequality_labels: List[str]
    equality_labels: List[str]
    parameter_names: List[str]
    @property
    def parameters(self) -> npt.NDArray[np.float64]: ...
    def set_parameter(self, name: str, value: float) -> None: ...
    def parameter(self, name: str) -> float: ...
    def index_of(self, variable: str) -> int: ...
    def state(self, values: Dict[str, float]) -> npt.NDArray[np.float64]: ...
    def describe(self) -> str: ...

def _compose(requests: Sequence[PrimitiveRequest], config: Optional[Configuration] = None) -> Problem: ...

# --- solver ---------------------------------------------------------------------------------

class Status(enum.Enum):
    OK = 0
    FAILED = 1

class UpdateReport:
    residual: float
    gmres_iterations: int
    newton_iterations: int
    restarted: bool
    evaluations: int
    products: int
    newton_deferred: int
    time_us: float
    status: Status

class InitializeReport:
    residual: float
    newton_iterations: int
    gmres_iterations: int
    time_us: float
    converged: bool
    status: Status
    evaluations: int
    products: int
    iterations_left: int

class Solver:
    def __init__(self, problem: Problem, settings: Optional[SolverSettings] = None,
                 config: Optional[Configuration] = None) -> None: ...
    def initialize(self, t: float, x0: ArrayLike) -> InitializeReport: ...
    def newton(self, t: float, x0: ArrayLike, iterations: int) -> InitializeReport: ...
    def update(self, t: float, x0: ArrayLike) -> UpdateReport: ...
    def residual_norm(self, t: float, x0: ArrayLike) -> float: ...
    def inputs(self) -> npt.NDArray[np.float64]: ...
    @property
    def problem(self) -> Problem: ...
    @property
    def settings(self) -> SolverSettings: ...
    @property
    def U(self) -> npt.NDArray[np.float64]: ...
    @property
    def multipliers(self) -> npt.NDArray[np.float64]: ...
    @property
    def solution(self) -> npt.NDArray[np.float64]: ...
    @property
    def trajectory(self) -> npt.NDArray[np.float64]: ...
    @property
    def states(self) -> npt.NDArray[np.float64]: ...
    @property
    def input(self) -> List[float]: ...
    @property
    def steps(self) -> int: ...

# --- observation and task -------------------------------------------------------------------

class AgentKind(enum.Enum):
    VEHICLE = 0
    PEDESTRIAN = 1
    OBSTACLE = 2

class LateralTask(enum.Enum):
    LANE_KEEP = 0
    LANE_CHANGE = 1
    AVOID = 2

class LongitudinalTask(enum.Enum):
    CONSTANT_SPEED = 0
    ADAPTIVE_CRUISE = 1
    STOP = 2

class EgoObservation:
    s: float
    d: float
    heading: float
    v: float
    a: float
    delta: float
    vy: float
    yaw_rate: float
    def __init__(self, **fields: float) -> None: ...

class AgentObservation:
    id: int
    kind: AgentKind
    s: float
    d: float
    vs: float
    vd: float
    acceleration: float
    heading: float
    length: float
    width: float
    def __init__(self, **fields: object) -> None: ...

class CurvatureProfile:
    s_start: List[float]
    kappa: List[float]
    def __init__(self, **fields: object) -> None: ...

class Occupancy:
    agent_id: int
    t_from: float
    t_to: float
    def __init__(self, **fields: object) -> None: ...

class ConflictZone:
    s_enter: float
    s_exit: float
    occupancy: List[Occupancy]
    def __init__(self, **fields: object) -> None: ...

class RoadZone:
    kind: str
    id: int
    s_begin: float
    s_end: float
    d_right: float
    d_left: float
    value: float
    def __init__(self, **fields: object) -> None: ...

class Observation:
    time: float
    ego: EgoObservation
    agents: List[AgentObservation]
    curvature: CurvatureProfile
    d_min: float
    d_max: float
    conflict_zones: List[ConflictZone]
    zones: List[RoadZone]
    road_friction: float
    def __init__(self, **fields: object) -> None: ...
    def validate(self) -> None: ...

class TaskCommand:
    lateral: LateralTask
    d_ref: float
    avoid_id: int
    pass_d: float
    longitudinal: LongitudinalTask
    v_ref: float
    lead_id: int
    gap: float
    s_stop: float
    def __init__(self, **fields: object) -> None: ...

# --- builder --------------------------------------------------------------------------------

class Extension:
    @property
    def name(self) -> str: ...

class PredictedBlock:
    block: str
    track_id: int
    offset: int
    size: int

class StepResult:
    ddelta: float
    da: float
    state_dim: int
    set_summary: str
    signature: str
    composed_now: bool
    switched: bool
    yielding: bool
    waiting_for_gap: bool
    build_ms: float
    solve_ms: float
    residual: float
    gmres_iterations: int
    evaluations: int
    products: int
    status: Status
    @property
    def fallback(self) -> str: ...
    fallback_reason: str
    worst_violation: float
    blocks: List[PredictedBlock]
    @property
    def trajectory(self) -> npt.NDArray[np.float64]: ...
    def predicted(self, block: str) -> npt.NDArray[np.float64]: ...

class MpcBuilder:
    def __init__(self, config: Optional[Configuration] = None, extensions: Sequence[Extension] = ()) -> None: ...
    def install(self, extension: Extension) -> None: ...
    def engage(self, observation: Observation, task: TaskCommand) -> InitializeReport: ...
    def step(self, observation: Observation, task: TaskCommand) -> StepResult: ...
    def reset(self) -> None: ...
    def compose(self, requests: Sequence[PrimitiveRequest]) -> Problem: ...
    @property
    def problem(self) -> Optional[Problem]: ...
    @property
    def primitive_types(self) -> List[str]: ...
    @property
    def extensions(self) -> List[str]: ...

# --- batches and results --------------------------------------------------------------------

def _run(out: Union[str, PathLike], scenarios: Sequence[str], scenario_files: Sequence[str], drives: int,
         seed: int, jobs: int, config: Optional[Configuration], extensions: Sequence[Extension],
         save_all: bool, safe_plan_check: bool) -> None: ...
def _load_summary(dir: Union[str, PathLike]) -> dict: ...
def _load_drive(file: Union[str, PathLike]) -> dict: ...
