"""static and max_load: .to_dict() equal to `sagittal static --json` / `max-load --json`
parsed, key for key and bit for bit (both come from the harness's one document builder), for
the defaults and for every choice; static_many equal to a loop of static; the issue's
one-liner."""

import subprocess
import sys

import numpy as np
import pytest

import sagittal
from conftest import ROOT, cli_json, csv_angles

POSTURE = [80, 145, 55, -100, -60, -60]

CHOICES = [
    ([], {}),
    (["--sex", "female", "--percentile", "5"], dict(sex="female", percentile=5)),
    (["--weight", "92.5", "--stature", "1.83", "--lengths", "0.45,0.44,0.09,0.43,0.33,0.27,0.19"],
     dict(weight=92.5, stature=1.83, lengths=[0.45, 0.44, 0.09, 0.43, 0.33, 0.27, 0.19])),
    (["--anthropometry", "nhanes-2016", "--mass-residual", "scaled", "--trunk-mass-split", "0.3",
      "--gyration", "de-leva", "--pelvis-length", "0.06"],
     dict(anthropometry="nhanes-2016", mass_residual="scaled", trunk_mass_split=0.3,
          gyration="de-leva", pelvis_length=0.06)),
    (["--trunk-split", "pelvic-rhythm", "--limit", "niosh-maximum", "--shear-limit", "frequent",
      "--safe-load-by", "compression-and-shear"],
     dict(trunk_split="pelvic-rhythm", limit="niosh-maximum", shear_limit="frequent",
          safe_load_by="compression-and-shear")),
    (["--hold", "sides"], dict(hold="sides")),
    (["--limit", "4000", "--shear-limit", "none", "--hold", "sides", "--load-rule", "carries",
      "--frequency", "4", "--work-duration", "long", "--coupling", "poor"],
     dict(limit=4000.0, shear_limit="none", hold="sides", load_rule="carries", frequency=4,
          work_duration="long", coupling="poor")),
]


@pytest.mark.parametrize("cli, py", CHOICES, ids=[" ".join(c) or "defaults" for c, _ in CHOICES])
def test_static_equals_the_cli(cli, py):
    r = sagittal.static(POSTURE, load=100, **py)
    assert r.to_dict() == cli_json("static", "--posture", csv_angles(POSTURE), "--load", "100", *cli)


@pytest.mark.parametrize("cli, py", CHOICES, ids=[" ".join(c) or "defaults" for c, _ in CHOICES])
def test_max_load_equals_the_cli(cli, py):
    r = sagittal.max_load(POSTURE, **py)
    assert r.to_dict() == cli_json("max-load", "--posture", csv_angles(POSTURE), *cli)


def test_outside_the_ranges_of_motion_when_allowed():
    p = [90, 90, 100, 60, 60, 60]
    r = sagittal.static(p, load=50, allow_any_posture=True)
    assert r.to_dict() == cli_json("static", "--posture", csv_angles(p), "--load", "50", "--allow-any-posture")
    m = sagittal.max_load(p, allow_any_posture=True, formulation="literal")
    assert m.to_dict() == cli_json("max-load", "--posture", csv_angles(p), "--allow-any-posture", "--formulation", "literal")


def test_a_body_object_is_the_keywords():
    body = sagittal.Body(sex="female", weight=61, stature=1.64)
    a = sagittal.static(POSTURE, load=80, body=body).to_dict()
    b = sagittal.static(POSTURE, load=80, sex="female", weight=61, stature=1.64).to_dict()
    assert a == b
    with pytest.raises(sagittal.InputError, match="not both"):
        sagittal.static(POSTURE, body=body, sex="male")


def test_static_many_equals_a_loop_of_static():
    rng = np.random.default_rng(9)
    postures = np.column_stack([rng.uniform(60, 100, 200), rng.uniform(90, 160, 200),
                                rng.uniform(0, 90, 200), rng.uniform(-120, 0, 200),
                                rng.uniform(-90, 0, 200), rng.uniform(-90, 0, 200)])
    loads = rng.uniform(0, 300, 200)
    batch = sagittal.static_many(postures, loads, allow_any_posture=True, sex="female")
    for i in range(200):
        one = sagittal.static(postures[i], load=loads[i], allow_any_posture=True, sex="female")
        for j, joint in enumerate(one.joints):
            assert list(batch.joint_loads[i, j]) == [joint.fx, joint.fy, joint.moment]
        assert batch.compression[i] == one.l5s1.compression
        assert batch.shear[i] == one.l5s1.shear


def test_the_issues_one_liner():
    code = ("import sagittal; print(sagittal.static([80,145,55,-100,-60,-60], "
            "load=100).l5s1.compression)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    doc = cli_json("static", "--posture", "80,145,55,-100,-60,-60", "--load", "100")
    assert out.stdout.strip() == repr(doc["l5s1"]["compression"])


def test_a_result_is_read_only_and_a_mapping():
    r = sagittal.static(POSTURE, load=100)
    assert r["l5s1"]["compression"] == r.l5s1.compression
    assert "l5s1" in r and set(r) == set(r.to_dict())
    with pytest.raises(AttributeError):
        r.l5s1 = 0
    d = r.to_dict()
    d["l5s1"]["compression"] = 0
    assert r.l5s1.compression != 0
