"""mpc-builder from Python: compose MPC primitives, solve with C/GMRES, drive the Builder, run
scenario batches (docs/python.md).

The real-time path stays C++: a solve, a Builder cycle and a batch run are one call each into the
C++ library (with the GIL released). Primitives are the library's (and C++ extensions'); a
primitive written in Python would run per stage of the horizon, far too slow for a 10 ms cycle.

    import mpcbuilder as mb
    problem = mb.compose(mb.kbm + mb.lk + mb.cs(v_ref=10.0) + mb.pv(0))
    solver = mb.Solver(problem)
    solver.initialize(0.0, problem.state({"ego.v": 8.0}))
    solver.U            # (N, nu) view of the plan's inputs
"""

from __future__ import annotations

import re
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, Iterable, List, Optional, Sequence, Union

import numpy as np

from . import _core
from ._core import (
    AgentKind,
    AgentObservation,
    Block,
    Configuration,
    ConflictZone,
    CurvatureProfile,
    EgoObservation,
    Extension,
    InitializeReport,
    LateralTask,
    LongitudinalTask,
    Member,
    MpcBuilder,
    Observation,
    Occupancy,
    PredictedBlock,
    PrimitiveRequest,
    Problem,
    ResultsError,
    RoadZone,
    ScenarioError,
    Solver,
    SolverSettings,
    Status,
    StepResult,
    TaskCommand,
    UpdateReport,
)

__all__ = [
    "AgentKind", "AgentObservation", "Block", "Composition", "Configuration", "ConflictZone",
    "CurvatureProfile", "DriveLog", "EgoObservation", "Extension", "InitializeReport",
    "LateralTask", "LongitudinalTask", "Member", "MpcBuilder", "Observation", "Occupancy",
    "PredictedBlock", "Primitive", "PrimitiveRequest", "Problem", "Results", "ResultsError",
    "RoadZone", "ScenarioError", "Solver", "SolverSettings", "Status", "StepResult",
    "TaskCommand", "UpdateReport", "compose", "load", "run",
    "kbm", "dbm", "lk", "avoid", "lc", "cs", "acc", "stop", "pv", "cv", "ped",
]


# --- composition ---------------------------------------------------------------------------------


class Primitive:
    """A primitive type of the pool by name, as one member of a composition.

    ``slot``: the agent slot of the block it brings ("PV(0)" brings "pv/0"); ``None`` for a type
    with ``slotted=True`` takes the next free slot of its type in the composition. ``reads``: the
    block of another agent it refers to (ACC's lead, LC's target). Keyword ``parameters`` are
    written into the closed problem ("CS.v_ref" for ``cs(v_ref=10)``). Calling a primitive gives a
    copy with a slot, a block or parameters: ``pv(1)``, ``acc(reads="pv/1")``, ``lk(y_ref=3.5)``.
    ``a + b`` is the composition a ⊕ b.
    """

    def __init__(self, type: str, slot: Optional[int] = None, reads: str = "",
                 slotted: bool = False, **parameters: float) -> None:
        if not isinstance(type, str) or not type:
            raise TypeError("Primitive: type must be a non-empty string")
        if slot is not None and (not isinstance(slot, int) or slot < 0):
            raise ValueError(f"Primitive {type}: slot must be a non-negative int, got {slot!r}")
        self.type = type
        self.slot = slot
        self.reads = reads
        self.slotted = slotted or slot is not None
        self.parameters = dict(parameters)

    def __call__(self, slot: Optional[int] = None, *, reads: Optional[str] = None,
                 **parameters: float) -> "Primitive":
        return Primitive(self.type, self.slot if slot is None else slot,
                         self.reads if reads is None else reads, self.slotted,
                         **{**self.parameters, **parameters})

    def __add__(self, other: Union["Primitive", "Composition"]) -> "Composition":
        return Composition([self]) + other

    def __repr__(self) -> str:
        text = self.type + (f"({self.slot})" if self.slot is not None else "")
        text += f">{self.reads}" if self.reads else ""
        if self.parameters:
            text += "{" + ", ".join(f"{k}={v}" for k, v in self.parameters.items()) + "}"
        return text


class Composition:
    """P_1 ⊕ P_2 ⊕ …: primitives in composition order. ``compose()`` closes it into a Problem."""

    def __init__(self, members: Iterable[Primitive]) -> None:
        self.members: List[Primitive] = list(members)

    def __add__(self, other: Union[Primitive, "Composition"]) -> "Composition":
        if isinstance(other, Primitive):
            return Composition(self.members + [other])
        if isinstance(other, Composition):
            return Composition(self.members + other.members)
        return NotImplemented

    def compose(self, config: Optional[Configuration] = None,
                builder: Optional[MpcBuilder] = None) -> Problem:
        return compose(self, config=config, builder=builder)

    def __repr__(self) -> str:
        return " ⊕ ".join(map(repr, self.members)) or "∅"


_TOKEN = re.compile(r"^(?P<type>[A-Za-z_]\w*)(?:\((?P<slot>\d+)\))?(?:>(?P<reads>\S+))?$")


def _parse(token: str) -> Primitive:
    """'PV(0)', 'ACC>pv/1', 'KBM': the syntax of a set's signature."""
    match = _TOKEN.match(token)
    if not match:
        raise ValueError(f"compose: '{token}' is not TYPE, TYPE(slot) or TYPE>block")
    known = _LIBRARY.get(match["type"])
    base = known if known is not None else Primitive(match["type"])
    slot = int(match["slot"]) if match["slot"] is not None else None
    return base(slot, reads=match["reads"])


def _members(items) -> List[Primitive]:
    if isinstance(items, Composition):
        return list(items.members)
    if isinstance(items, Primitive):
        return [items]
    if isinstance(items, str):
        items = items.split()
    members = []
    for item in items:
        if isinstance(item, str):
            members.append(_parse(item))
        elif isinstance(item, Primitive):
            members.append(item)
        else:
            raise TypeError(f"compose: expected a Primitive or a name, got {type(item).__name__}")
    return members


def compose(items, config: Optional[Configuration] = None,
            builder: Optional[MpcBuilder] = None) -> Problem:
    """Composes primitives and closes the problem O_t = {U, X, f, J, g, h}.

    ``items``: a Composition (``kbm + lk + cs + pv(0)``), a list of Primitives or names, or a
    signature string ("KBM LK CS PV(0)"). The types come from the driving library built from
    ``config`` (default: the built-in configuration), or from ``builder``'s pool (its extensions'
    types included; then its configuration applies). Raises ValueError with the library's message
    for an unknown type, two lateral tasks, a block no member brings, an unknown parameter.
    """
    members = _members(items)
    next_slot: Dict[str, int] = {}
    requests, parameters = [], []
    for m in members:
        slot = m.slot
        if slot is None and m.slotted:
            slot = next_slot.get(m.type, 0)
        if slot is not None:
            next_slot[m.type] = max(next_slot.get(m.type, 0), slot + 1)
        request = PrimitiveRequest(m.type, -1 if slot is None else slot, m.reads)
        requests.append(request)
        parameters += [(request.instance_name() + "." + k, v) for k, v in m.parameters.items()]
    if builder is not None:
        if config is not None:
            raise ValueError("compose: give config or builder, not both (a builder has its configuration)")
        problem = builder.compose(requests)
    else:
        problem = _core._compose(requests, config)
    for name, value in parameters:
        problem.set_parameter(name, float(value))
    return problem


#: The eleven primitive types of the paper's Table I (docs/primitives.md).
kbm = Primitive("KBM")
dbm = Primitive("DBM")
lk = Primitive("LK")
avoid = Primitive("Avoid")
lc = Primitive("LC")
cs = Primitive("CS")
acc = Primitive("ACC", reads="pv/0")
stop = Primitive("Stop")
pv = Primitive("PV", slotted=True)
cv = Primitive("CV", slotted=True)
ped = Primitive("PED", slotted=True)
_LIBRARY = {p.type: p for p in (kbm, dbm, lk, avoid, lc, cs, acc, stop, pv, cv, ped)}


# --- results -------------------------------------------------------------------------------------


@dataclass
class DriveLog:
    """One drive's replay log (DIR/drives/<SC>_<seed>.json) as arrays, one entry per frame
    (every ``frame_dt`` seconds: the log is decimated to 0.1 s as the report's replay is).

    World frame, SI units: ``x, y, yaw, v, delta, a`` of the ego; ``nx`` the state dimension,
    ``ddelta, da`` the inputs, ``residual``, ``build_ms``, ``solve_ms``, ``evaluations`` of the
    cycle; ``primitives`` the primitive set per frame. ``raw``: the whole validated document.
    """

    id: str
    scenario: str
    seed: int
    outcome: str
    frame_dt: float
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    v: np.ndarray
    delta: np.ndarray
    a: np.ndarray
    nx: np.ndarray
    ddelta: np.ndarray
    da: np.ndarray
    residual: np.ndarray
    build_ms: np.ndarray
    solve_ms: np.ndarray
    evaluations: np.ndarray
    primitives: List[str]
    raw: dict = field(repr=False)

    @property
    def success(self) -> bool:
        return self.outcome == "success"

    @classmethod
    def from_file(cls, path: Union[str, Path]) -> "DriveLog":
        d = _core._load_drive(Path(path))
        frames = d["frames"]

        def column(get, dtype=float) -> np.ndarray:
            return np.array([get(f) for f in frames], dtype=dtype)

        return cls(
            id=Path(path).stem, scenario=d["scenario"], seed=d["seed"], outcome=d["outcome"],
            frame_dt=d["frame_dt"], t=column(lambda f: f["t"]),
            **{k: column(lambda f, k=k: f["ego"][k]) for k in ("x", "y", "yaw", "v", "delta", "a")},
            nx=column(lambda f: f["nx"], int), ddelta=column(lambda f: f["ddelta"]),
            da=column(lambda f: f["da"]), residual=column(lambda f: f["residual"]),
            build_ms=column(lambda f: f["build_ms"]), solve_ms=column(lambda f: f["solve_ms"]),
            evaluations=column(lambda f: f["evaluations"], int),
            primitives=[f["primitives"] for f in frames], raw=d)


@dataclass
class Results:
    """A results directory (docs/results-format.md): ``summary`` is summary.json as a dict,
    ``drives`` the saved replay logs by id ("TI_3")."""

    dir: Path
    summary: dict
    drives: Dict[str, DriveLog]

    def scenario(self, name: str) -> dict:
        """The summary of one scenario (drives, successes, success_rate, by_state_dim, …)."""
        return self.summary["scenarios"][name]


def load(dir: Union[str, Path]) -> Results:
    """Reads DIR/summary.json and every replay it lists, validated (ResultsError names the file
    and the field when something is malformed)."""
    dir = Path(dir)
    summary = _core._load_summary(dir)
    drives = {}
    for scenario in summary["scenarios"].values():
        for rel in scenario.get("saved_drives", []):
            log = DriveLog.from_file(dir / rel)
            drives[log.id] = log
    return Results(dir, summary, drives)


def run(scenario: Union[str, Sequence[str]] = "all", drives: int = 10, seed: int = 0,
        jobs: int = 2, config: Optional[Configuration] = None,
        scenario_file: Union[None, str, Sequence[str]] = None,
        out: Union[None, str, Path] = None, extensions: Sequence[Extension] = (),
        save_all: bool = True, safe_plan_check: bool = True) -> Results:
    """Closed-loop drives with the MPC Builder, as ``mpcb run``: drive i of each scenario uses
    seed + i, on ``jobs`` threads (the GIL is released for the whole run).

    ``scenario``: "AL", "OA", "TI", "SD", "all" or a list of them; ``scenario_file``: scenario
    files (scenarios/*.yaml format) to run instead. ``out``: the results directory to write
    (summary.json and drives/, readable by ``mpcb report``); None: a temporary one, read and
    removed. ``save_all``: keep every drive's log (else the failures and one success per
    scenario). ``extensions``: C++ primitive types and rules installed in every drive's builder.
    ``safe_plan_check``: for each drive that failed on safety, search offline whether a safe plan
    existed, and for each timeout whether the task could have been completed (the failure's
    ``safe_plan`` entry; ``mpcb run --no-safe-plan-check`` to skip).
    Returns load(out).
    """
    names = [] if scenario_file is not None else ([scenario] if isinstance(scenario, str) else list(scenario))
    files = [] if scenario_file is None else ([str(scenario_file)] if isinstance(scenario_file, (str, Path))
                                                else [str(f) for f in scenario_file])
    if not isinstance(drives, int) or drives < 0:
        raise ValueError(f"run: drives must be a non-negative int, got {drives!r}")
    if not isinstance(seed, int) or seed < 0:
        raise ValueError(f"run: seed must be a non-negative int, got {seed!r}")
    temporary = out is None
    target = Path(tempfile.mkdtemp(prefix="mpcb-run-")) if temporary else Path(out)
    try:
        _core._run(target, names, files, drives, seed, jobs, config, list(extensions), save_all,
                   bool(safe_plan_check))
        return load(target)
    finally:
        if temporary:
            shutil.rmtree(target, ignore_errors=True)
