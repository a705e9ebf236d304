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


def test_the_stabilised_replay_equals_the_cli():
    motion = dict(from_=[90, 90, 0, -90, -90, -90], to=[90, 90, 80, -90, -90, -90], duration=2, samples=5)
    r = sagittal.simulate(probe="replay", feed_forward="model", load=100, **motion)
    doc = cli_json(
        "simulate", "--probe", "replay", "--feed-forward", "model", "--from", "90,90,0,-90,-90,-90",
        "--to", "90,90,80,-90,-90,-90", "--duration", "2", "--samples", "5", "--load", "100",
    )
    assert r.ok
    assert [list(x) for x in r.compression.reshape(-1, 1)] == [[s["l5s1"]["compression"]] for s in doc["samples"]]
    assert r.probe["sources"] == doc["probe"]["sources"]


@pytest.mark.parametrize(
    "cli, py",
    [
        (["--probe", "inverse", "--feed-forward", "model"], dict(probe="inverse", feed_forward="model")),
        (["--probe", "replay", "--natural-frequency", "50"], dict(probe="replay", natural_frequency=50)),
        (["--probe", "replay", "--feed-forward", "model", "--damping-ratio", "-1"],
         dict(probe="replay", feed_forward="model", damping_ratio=-1)),
        (["--probe", "inverse", "--iterations", "5"], dict(probe="inverse", iterations=5)),
        (["--probe", "constraint", "--dt", "0"], dict(probe="constraint", dt=0)),
        (["--probe", "wobbly"], dict(probe="wobbly")),
    ],
)
def test_refused_probe_settings_give_the_clis_message(cli, py):
    from conftest import cli_error

    motion = ["--from", "90,90,0,-90,-90,-90", "--to", "90,90,80,-90,-90,-90", "--duration", "2"]
    expected = cli_error("simulate", *cli, *motion)
    with pytest.raises(sagittal.InputError) as e:
        sagittal.simulate(from_=[90, 90, 0, -90, -90, -90], to=[90, 90, 80, -90, -90, -90], duration=2, **py)
    assert str(e.value) == expected
