"""A batch from Python equals `mpcb run` on the same drives (outcome, sets, cycles per state
dimension, the logged trajectory), the GIL is released during it, and a results directory of the
CLI loads."""
import subprocess
import threading
import time

import numpy as np

import mpcbuilder as mb
from conftest import env_path
from test_gil import Ticker

SCENARIO, SEED = "SD", 2  # a drive that succeeds (apps/CMakeLists.txt)


def test_run_matches_the_cli_and_releases_the_gil(out_dir):
    cli_dir = out_dir / "cli"
    subprocess.run([str(env_path("MPCB_CLI")), "run", "--scenario", SCENARIO, "--drives", "1", "--seed", str(SEED),
                    "--jobs", "1", "--save-all", "--out", str(cli_dir)], check=True, capture_output=True)
    cli = mb.load(cli_dir)

    ticker = Ticker()
    ticker.start()
    t0 = time.perf_counter()
    py = mb.run(scenario=SCENARIO, drives=1, seed=SEED, jobs=1, out=out_dir / "py")
    t1 = time.perf_counter()
    ticker.stop = True
    ticker.join()
    assert ticker.during(t0, t1) > 10, "the other thread was stalled during the batch"

    a, b = py.scenario(SCENARIO), cli.scenario(SCENARIO)
    for key in ("drives", "successes", "success_rate", "failures", "primitives_used", "mpc_sets"):
        assert a[key] == b[key], key
    assert a["drives"] == 1 and a["successes"] == 1
    assert [(d["nx"], d["cycles"]) for d in a["by_state_dim"]] == [(d["nx"], d["cycles"]) for d in b["by_state_dim"]]
    assert py.summary["configuration_hash"] == cli.summary["configuration_hash"]

    drive_id = f"{SCENARIO}_{SEED}"
    log, ref = py.drives[drive_id], cli.drives[drive_id]
    assert log.success and log.outcome == "success"
    n = len(log.t)
    assert n > 10 and all(len(getattr(log, f)) == n for f in ("x", "y", "v", "nx", "ddelta", "solve_ms"))
    for f in ("t", "x", "y", "yaw", "v", "ddelta", "da", "nx"):
        np.testing.assert_array_equal(getattr(log, f), getattr(ref, f), err_msg=f)
    assert np.all(log.solve_ms > 0) and set(log.nx) <= {d["nx"] for d in a["by_state_dim"]}


def test_a_temporary_run_keeps_only_what_it_returns():
    r = mb.run(scenario="SD", drives=0)
    assert r.summary["scenarios"]["SD"]["drives"] == 0 and r.drives == {}
    assert not r.dir.exists()
