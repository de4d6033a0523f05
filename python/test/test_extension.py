"""A C++ user primitive (examples/speed_zone: the SpeedZone type and its rule, registered through
the open-primitive interface) reaches Python through an extension module
(examples/python/speed_zone_module.cpp)."""
import pytest

import mpcbuilder as mb
import speed_zone_primitives as sz


def zone_observation(s: float) -> mb.Observation:
    zone = mb.RoadZone(kind="speed_limit", id=1, s_begin=30.0, s_end=80.0, value=4.0)
    return mb.Observation(ego=mb.EgoObservation(s=s, v=10.0), zones=[zone])


def test_the_extension_adds_the_type_to_the_pool():
    assert isinstance(sz.extension, mb.Extension) and sz.extension.name == "SpeedZone"
    builder = mb.MpcBuilder(extensions=[sz.extension])
    assert "SpeedZone" in builder.primitive_types and builder.extensions == ["SpeedZone"]
    assert "SpeedZone" not in mb.MpcBuilder().primitive_types
    p = mb.compose("KBM LK CS SpeedZone(0)", builder=builder)
    assert p.describe() == "KBM ⊕ LK ⊕ CS ⊕ SpeedZone(0)"
    assert "SpeedZone(0)/speed_limit[0]" in p.inequality_labels
    assert {"SpeedZone(0).s_begin", "SpeedZone(0).s_end", "SpeedZone(0).v_max"} <= set(p.parameter_names)
    with pytest.raises(ValueError, match="unknown primitive 'SpeedZone'"):
        mb.compose("KBM LK CS SpeedZone(0)")


def test_its_rule_selects_it_and_its_binding_writes_the_zone():
    with_zone = mb.MpcBuilder(extensions=[sz.extension])
    without = mb.MpcBuilder()
    task = mb.TaskCommand(v_ref=10.0)
    r = with_zone.step(zone_observation(10.0), task)
    assert "SpeedZone" in r.set_summary
    assert with_zone.problem.parameter("SpeedZone(0).v_max") == 4.0
    assert with_zone.problem.parameter("SpeedZone(0).s_begin") == 30.0
    assert "SpeedZone" not in without.step(zone_observation(10.0), task).set_summary
    # far before the zone (beyond the rule's look-ahead) it is not selected
    far = mb.MpcBuilder(extensions=[sz.extension]).step(zone_observation(-200.0), task)
    assert "SpeedZone" not in far.set_summary


def test_installing_later_and_scenario_file():
    builder = mb.MpcBuilder()
    builder.install(sz.extension)
    assert "SpeedZone" in builder.primitive_types
    with pytest.raises(ValueError, match="SpeedZone"):
        builder.install(sz.extension)  # a type is registered once
    assert sz.scenario_file.endswith("school_zone.yaml")
