"""Composition and inspection: the problem Python composes is the one `mpcb compose` prints."""
import re
import subprocess

import numpy as np
import pytest

import mpcbuilder as mb
from conftest import env_path


def mpcb_compose(*types: str) -> str:
    return subprocess.run([str(env_path("MPCB_CLI")), "compose", *types], check=True,
                          capture_output=True, text=True).stdout


def test_worked_example_matches_the_cli():
    problem = mb.compose(mb.kbm + mb.lk + mb.cs + mb.ped)
    text = mpcb_compose("KBM", "LK", "CS", "PED")
    assert problem.describe() == "KBM ⊕ LK ⊕ CS ⊕ PED(0)"
    assert f"(state dimension {problem.nx})" in text and problem.nx == 12
    assert [b.name for b in problem.blocks] == ["ego", "ped/0"]
    assert [b.offset for b in problem.blocks] == [0, 8]
    assert problem.nu == 2 and problem.inputs == ["ddelta", "da"] and problem.nz == 14
    assert f"({problem.ng} rows per stage)" in text
    # every label the CLI lists, in its order
    g_labels = re.findall(r"^  (\S+\[\d+\])$", text.split("\ng = ")[1].split("\nh = ")[0], re.M)
    assert problem.inequality_labels == g_labels and len(g_labels) == problem.ng
    stage = re.findall(r"^  (\S+)  \(stage\)$", text, re.M)
    terminal = re.findall(r"^  (\S+)  \(terminal\)$", text, re.M)
    assert problem.stage_cost_labels == stage and problem.terminal_cost_labels == terminal
    assert problem.nh == 0 and problem.equality_labels == []
    assert [m.name for m in problem.members] == ["KBM", "LK", "CS", "PED(0)"]
    assert problem.steps == 300 and problem.dt == pytest.approx(0.01)


def test_the_forms_of_composition_give_the_same_problem():
    a = mb.compose(mb.kbm + mb.lk + mb.cs + mb.pv + mb.pv)
    b = mb.compose("KBM LK CS PV(0) PV(1)")
    c = mb.compose([mb.kbm, "LK", mb.cs, mb.pv(0), mb.pv(1)])
    for p in (b, c):
        assert p.describe() == a.describe() == "KBM ⊕ LK ⊕ CS ⊕ PV(0) ⊕ PV(1)"
        assert p.state_names == a.state_names
        assert p.inequality_labels == a.inequality_labels
        np.testing.assert_array_equal(p.parameters, a.parameters)


def test_acc_reads_the_first_parallel_vehicle_by_default():
    p = mb.compose(mb.dbm + mb.lk + mb.acc + mb.pv(0))
    assert p.describe() == "DBM ⊕ LK ⊕ ACC ⊕ PV(0)"
    assert any(label.startswith("ACC/") for label in p.inequality_labels)
    q = mb.compose("DBM LC>pv/1 CS PV(0) PV(1)")
    assert [b.name for b in q.blocks] == ["ego", "pv/0", "pv/1"]


def test_keyword_parameters_are_written_into_the_problem():
    p = mb.compose(mb.kbm + mb.lk(y_ref=3.5) + mb.cs(v_ref=12.5))
    assert p.parameter("LK.y_ref") == 3.5
    assert p.parameter("CS.v_ref") == 12.5
    assert p.parameters[p.parameter_names.index("CS.v_ref")] == 12.5


def test_parameters_are_a_writable_view():
    p = mb.compose(mb.kbm + mb.lk + mb.cs)
    view = p.parameters
    assert view.flags.writeable and not view.flags.owndata
    i = p.parameter_names.index("CS.v_ref")
    view[i] = 7.25
    assert p.parameter("CS.v_ref") == 7.25
    p.set_parameter("CS.v_ref", 9.0)
    assert view[i] == 9.0 and np.shares_memory(view, p.parameters)
    assert len(p.parameter_names) == view.shape[0]


def test_state_sets_named_entries_and_zero_elsewhere():
    p = mb.compose(mb.kbm + mb.lk + mb.cs + mb.pv(0))
    x0 = p.state({"ego.v": 8.0, "pv/0.x": 30.0})
    assert x0.shape == (p.nx,)
    assert x0[p.index_of("ego.v")] == 8.0 and x0[p.index_of("pv/0.x")] == 30.0
    assert np.count_nonzero(x0) == 2
    assert p.state_names[p.index_of("pv/0.x")] == "pv/0.x"


def test_the_stub_names_every_attribute_of_the_module():
    import ast
    from pathlib import Path

    import mpcbuilder._core as core

    stub = ast.parse((Path(mb.__file__).parent / "_core.pyi").read_text())
    classes = {n.name: n for n in stub.body if isinstance(n, ast.ClassDef)}
    functions = {n.name for n in stub.body if isinstance(n, ast.FunctionDef)}
    public = {k for k in dir(core) if not k.startswith("__")}
    assert public == set(classes) | functions
    for name, node in classes.items():
        members = {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        members |= {t.id for n in node.body if isinstance(n, ast.Assign) for t in n.targets}  # enum values
        members |= {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        cls = getattr(core, name)
        if isinstance(cls, type) and not issubclass(cls, Exception):
            bound = {k for k in vars(cls) if not k.startswith("_") and k not in ("name", "value")} - {"__init__"}
            if hasattr(cls, "__members__"):  # enums: their values
                bound = set(cls.__members__) | {k for k in bound if k not in cls.__members__}
                bound -= {"__members__"}
            missing = bound - members
            assert not missing, f"{name}: {missing} not in the stub"
