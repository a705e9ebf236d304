"""static_many: the model at N postures on all cores, equal row for row to the CLI's figures
for the same posture and load, and to a loop of one-posture calls (bit for bit: the same code
runs). The rows are drawn at random inside the ranges of motion and outside them."""

import numpy as np
import pytest

import sagittal
from conftest import cli_json, csv_angles

RNG = np.random.default_rng(27)


def random_postures(n):
    return np.column_stack(
        [
            RNG.uniform(50, 110, n),
            RNG.uniform(90, 180, n),
            RNG.uniform(-20, 110, n),
            RNG.uniform(-150, 60, n),
            RNG.uniform(-150, 60, n),
            RNG.uniform(-150, 60, n),
        ]
    )


def test_rows_equal_the_cli_to_the_last_bit():
    postures = random_postures(8)
    loads = RNG.uniform(0, 300, 8)
    r = sagittal.static_many(postures, loads, allow_any_posture=True)
    assert r.joint_loads.shape == (8, 7, 3)
    for i in range(8):
        doc = cli_json(
            "static", "--posture", csv_angles(postures[i]), "--load", repr(float(loads[i])),
            "--allow-any-posture",
        )
        for j, joint in enumerate(doc["joints"]):
            assert list(r.joint_loads[i, j]) == [joint["fx"], joint["fy"], joint["moment"]]
        assert r.compression[i] == doc["l5s1"]["compression"]
        assert r.shear[i] == doc["l5s1"]["shear"]
        m = cli_json(
            "max-load", "--posture", csv_angles(postures[i]), "--allow-any-posture"
        )
        expected = {
            "limited": m["max_load"],
            "unlimited": np.inf,
            "none": -np.inf,
        }[m["max_load_status"]]
        assert r.max_load[i] == expected
        assert r.min_safe_load[i] == (m["min_safe_load"] or 0.0)


def test_a_batch_equals_a_loop_of_single_rows():
    postures = random_postures(3000)
    loads = RNG.uniform(0, 400, 3000)
    whole = sagittal.static_many(postures, loads, allow_any_posture=True)
    for i in range(0, 3000, 97):
        one = sagittal.static_many(postures[i : i + 1], loads[i], allow_any_posture=True)
        for key in ("joint_loads", "compression", "shear", "max_load", "min_safe_load"):
            assert np.array_equal(one[key][0], whole[key][i]), (key, i)


def test_options_and_body_apply_as_in_the_cli():
    p = np.array([[80, 145, 55, -100, -60, -60]], dtype=float)
    r = sagittal.static_many(
        p, 50.0, sex="female", percentile=95, trunk_split="pelvic-rhythm", limit="niosh-action",
        safe_load_by="compression-and-shear", shear_limit=700,
    )
    args = [
        "--posture", csv_angles(p[0]), "--sex", "female", "--percentile", "95",
        "--trunk-split", "pelvic-rhythm", "--limit", "niosh-action",
        "--safe-load-by", "compression-and-shear", "--shear-limit", "700",
    ]
    doc = cli_json("static", *args, "--load", "50")
    assert r.compression[0] == doc["l5s1"]["compression"]
    m = cli_json("max-load", *args)
    assert r.max_load[0] == m["max_load"]


def test_a_refused_row_is_named():
    p = np.array([[90, 90, 90, -90, -90, -90]] * 5, dtype=float)
    p[3, 5] = 60  # wrist flexed 150°: outside its range of motion
    with pytest.raises(sagittal.InputError) as e:
        sagittal.static_many(p, 0.0)
    assert str(e.value).startswith("invalid postures[3] (wrist angle theta7 - theta6): got 150.00°")
    w = np.zeros(5)
    w[2] = -1
    p[3, 5] = -90
    with pytest.raises(sagittal.InputError, match=r"^invalid loads\[2\]: got -1, expected"):
        sagittal.static_many(p, w)
    with pytest.raises(sagittal.InputError, match="shape"):
        sagittal.static_many(np.zeros((4, 5)), 0.0)
    with pytest.raises(sagittal.InputError, match="one load per posture"):
        sagittal.static_many(p, np.zeros(4))
