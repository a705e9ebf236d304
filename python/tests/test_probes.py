"""simulate and validate: the rapier2d probes and the cross-validation report through the
harness, equal to the CLI's for the same arguments."""

import json

import pytest

import sagittal
from conftest import binary, cli_json

import subprocess


@pytest.mark.parametrize("probe", ["inverse", "constraint"])
def test_simulate_a_posture_equals_the_cli(probe):
    r = sagittal.simulate(probe=probe, posture=[80, 145, 55, -100, -60, -60], load=100)
    doc = cli_json("simulate", "--probe", probe, "--posture", "80,145,55,-100,-60,-60", "--load", "100")
    assert r.ok
    for j, joint in enumerate(doc["joints"]):
        assert list(r.joint_loads[0, j]) == [joint["fx"], joint["fy"], joint["moment"]]
    assert r.compression[0] == doc["l5s1"]["compression"]
    mine = r.probe.to_dict()
    theirs = dict(doc["probe"])
    for volatile in ("wall_time",):  # the probe run's own clock
        mine.pop(volatile, None)
        theirs.pop(volatile, None)
    assert mine == theirs


def test_simulate_a_motion_equals_the_cli():
    r = sagittal.simulate(
        probe="inverse", from_=[90, 90, 0, -90, -90, -90], to=[90, 90, 80, -90, -90, -90],
        duration=2, samples=7, load=80,
    )
    doc = cli_json(
        "simulate", "--probe", "inverse", "--from", "90,90,0,-90,-90,-90",
        "--to", "90,90,80,-90,-90,-90", "--duration", "2", "--samples", "7", "--load", "80",
    )
    assert list(r.t) == [s["t"] for s in doc["samples"]]
    for i, s in enumerate(doc["samples"]):
        assert r.compression[i] == s["l5s1"]["compression"]
        for j, joint in enumerate(s["joints"]):
            assert list(r.joint_loads[i, j]) == [joint["fx"], joint["fy"], joint["moment"]]


def test_validate_equals_the_cli(tmp_path):
    out = tmp_path / "py"
    report = sagittal.validate(cases=10, seed=7, out=out)
    cli_out = tmp_path / "cli"
    run = subprocess.run(
        [binary(), "validate", "--cases", "10", "--seed", "7", "--out", str(cli_out)],
        capture_output=True, text=True,
    )
    assert run.returncode in (0, 1), run.stderr
    theirs = json.loads((cli_out / "report.json").read_text())
    assert report == theirs
    assert json.loads((out / "report.json").read_text()) == theirs
    assert (out / "report.md").read_text() == (cli_out / "report.md").read_text()
    assert report["pass"] == (run.returncode == 0)
