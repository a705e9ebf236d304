"""critical: the bands equal the CLI's for the same search (pruned and exhaustive), and the two
searches give the same bands."""

import pytest

import sagittal
from conftest import cli_json


def same_bands(r, doc):
    assert r.range == doc["range"]
    assert r.considered == doc["considered"]
    assert len(r.bands) == len(doc["bands"])
    for b, d in zip(r.bands, doc["bands"]):
        assert (b.grip_low, b.grip_high) == (d["grip_low"], d["grip_high"])
        for which in ("worst", "best", "safe_in_every"):
            mine, theirs = b[which], d.get(which)
            if theirs is None:
                assert mine is None, which
                continue
            assert mine.posture.to_dict() == theirs["posture"], which
            assert mine.compression == theirs["compression"]
            assert mine.grip_height == theirs["grip_height"]
            if theirs["max_load_status"] == "limited":
                assert mine.max_load == theirs["max_load"]
            else:
                assert mine.max_load == float("inf")


@pytest.mark.parametrize(
    "cli, py",
    [
        (["--range", "floor-knuckle", "--step", "10", "--load", "100"],
         dict(range="floor-knuckle", step=10, load=100)),
        (["--range", "knuckle-shoulder", "--step", "15,10,10,15,15,15", "--band", "0.1",
          "--sex", "female", "--hold", "sides"],
         dict(range="knuckle-shoulder", step=[15, 10, 10, 15, 15, 15], band=0.1, sex="female", hold="sides")),
    ],
)
def test_the_bands_equal_the_clis(cli, py):
    r = py.pop("range")
    same_bands(sagittal.critical(r, **py), cli_json("critical", *cli))


def test_exhaustive_equals_pruned_and_the_cli():
    args = ["--range", "floor-knuckle", "--step", "15", "--load", "150"]
    ex = sagittal.critical("floor-knuckle", step=15, load=150, exhaustive=True)
    doc = cli_json("critical", *args, "--exhaustive")
    same_bands(ex, doc)
    assert ex.kept == doc["kept"]
    same_bands(sagittal.critical("floor-knuckle", step=15, load=150), doc)
