"""dynamic and max_load_dynamic: numpy arrays over the instants equal to the CLI's JSON for the
same motion, to the last bit (the same model code runs), for the three motion forms: from–to
with a duration, from–to with a mean trunk velocity, and sampled postures (given as arrays in
Python, as a CSV file to the CLI; read_motion reads the same file)."""

import numpy as np
import pytest

import sagittal
from conftest import cli_json

FROM = [90, 90, 0, -90, -90, -90]
TO = [90, 90, 80, -90, -90, -90]
ROWS = [
    [0.0, 90, 90, 10, -90, -90, -90],
    [0.5, 88, 95, 30, -85, -80, -80],
    [1.0, 85, 100, 55, -80, -70, -70],
    [1.5, 86, 96, 75, -85, -80, -80],
    [2.0, 90, 90, 85, -90, -90, -90],
]


def csv_file(tmp_path):
    p = tmp_path / "lift.csv"
    lines = ["t,theta1,theta2,theta8,theta5,theta6,theta7"]
    lines += [",".join(repr(float(v)) for v in r) for r in ROWS]
    p.write_text("\n".join(lines) + "\n")
    return p


def same_instants(r, doc):
    assert list(r.t) == [s["t"] for s in doc["samples"]]
    for i, s in enumerate(doc["samples"]):
        for j, joint in enumerate(s["joints"]):
            assert list(r.joint_loads[i, j]) == [joint["fx"], joint["fy"], joint["moment"]]
        assert r.compression[i] == s["l5s1"]["compression"]
        assert r.shear[i] == s["l5s1"]["shear"]
    assert r.peak.t == doc["peak"]["t"]
    assert r.peak.compression == doc["peak"]["compression"]
    assert r.peak.within_limit == doc["peak"]["within_limit"]
    assert r.motion.duration == doc["motion"]["duration"]


FORMS = [
    (["--from", "90,90,0,-90,-90,-90", "--to", "90,90,80,-90,-90,-90", "--duration", "2"],
     dict(from_=FROM, to=TO, duration=2)),
    (["--from", "90,90,0,-90,-90,-90", "--to", "90,90,80,-90,-90,-90", "--mean-velocity", "40",
      "--samples", "9", "--formulation", "literal"],
     dict(from_=FROM, to=TO, mean_velocity=40, samples=9, formulation="literal")),
    (["--from", "90,90,0,-90,-90,-90", "--to", "90,90,80,-90,-90,-90", "--duration", "1.5",
      "--step", "0.1", "--sex", "female", "--trunk-split", "pelvic-rhythm"],
     dict(from_=FROM, to=TO, duration=1.5, step=0.1, sex="female", trunk_split="pelvic-rhythm")),
]


@pytest.mark.parametrize("cli, py", FORMS, ids=["duration", "mean-velocity", "step"])
def test_dynamic_equals_the_cli(cli, py):
    same_instants(sagittal.dynamic(load=120, **py), cli_json("dynamic", *cli, "--load", "120"))


@pytest.mark.parametrize("cli, py", FORMS, ids=["duration", "mean-velocity", "step"])
def test_max_load_dynamic_equals_the_cli(cli, py):
    r = sagittal.max_load_dynamic(**py)
    doc = cli_json("max-load", "--dynamic", *cli)
    same_instants(r, doc)
    for key in ("max_load", "max_load_status", "min_safe_load", "max_load_limited_by"):
        assert r[key] == doc[key], key
    assert r.max_load_search.limited_at_t == doc["max_load_search"]["limited_at_t"]


@pytest.mark.parametrize("fit", ["slote-stone", "spline"])
def test_sampled_postures_equal_a_motion_file(tmp_path, fit):
    path = csv_file(tmp_path)
    t, postures = sagittal.read_motion(path)
    assert t.shape == (5,) and postures.shape == (5, 6)
    r = sagittal.dynamic(t=t, postures=postures, motion_fit=fit, load=50)
    doc = cli_json("dynamic", "--motion", str(path), "--motion-fit", fit, "--load", "50")
    same_instants(r, doc)
    assert r.motion.form == "samples"
    assert r.motion.residual_rms == [x["rms"] for x in doc["motion"]["residual"]]


def test_arrays_in_any_numeric_form():
    a = np.array(ROWS)
    r1 = sagittal.dynamic(t=a[:, 0], postures=a[:, 1:])
    r2 = sagittal.dynamic(t=list(a[:, 0]), postures=a[:, 1:].astype(np.float32).astype(float).tolist())
    assert np.array_equal(r1.compression, r2.compression)


def test_refused_sampled_postures():
    a = np.array(ROWS)
    t = a[:, 0].copy()
    t[3] = t[2]
    with pytest.raises(sagittal.InputError, match=r"^invalid t\[3\]: got 1, expected a time at least 0.000001 s after"):
        sagittal.dynamic(t=t, postures=a[:, 1:])
    with pytest.raises(sagittal.InputError, match="shape"):
        sagittal.dynamic(t=a[:, 0], postures=a[:4, 1:])
    with pytest.raises(sagittal.InputError, match="no smoothing without motion_fit spline"):
        sagittal.dynamic(t=a[:, 0], postures=a[:, 1:], smoothing=0.5)


def test_read_motion_skips_a_bom_and_refuses_extra_columns(tmp_path):
    p = csv_file(tmp_path)
    with_bom = tmp_path / "bom.csv"
    with_bom.write_bytes(b"\xef\xbb\xbf" + p.read_bytes())
    assert np.array_equal(sagittal.read_motion(with_bom)[1], sagittal.read_motion(p)[1])
    extra = tmp_path / "extra.csv"
    lines = p.read_text().splitlines()
    extra.write_text("\n".join([lines[0] + ",note"] + [l + ",x" for l in lines[1:]]) + "\n")
    with pytest.raises(sagittal.InputError, match="each once"):
        sagittal.read_motion(extra)
    j = tmp_path / "lift.json"
    keys = ["t", "theta1", "theta2", "theta8", "theta5", "theta6", "theta7"]
    j.write_text(__import__("json").dumps([dict(zip(keys, r)) for r in ROWS]))
    t, postures = sagittal.read_motion(j)
    assert list(t) == [r[0] for r in ROWS]
