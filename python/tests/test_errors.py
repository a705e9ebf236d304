"""Bad input raises sagittal.InputError (a ValueError) whose message is the CLI's one line for
the same bad value, each `--option` named as the Python argument; a panic would be a bug and
arrives as sagittal.InternalError, never as a crash or a PanicException."""

import numpy as np
import pytest

import sagittal
from conftest import cli_error

MOTION = ["--from", "90,90,0,-90,-90,-90", "--to", "90,90,80,-90,-90,-90"]
FROM_TO = dict(from_=[90, 90, 0, -90, -90, -90], to=[90, 90, 80, -90, -90, -90])

# (the CLI's arguments, the same request in Python)
CASES = [
    (["--weight", "-3", "--stature", "1.7"], dict(weight=-3, stature=1.7)),
    (["--weight", "80", "--stature", "9"], dict(weight=80, stature=9)),
    (["--percentile", "7"], dict(percentile=7)),
    (["--pelvis-length", "0.5"], dict(pelvis_length=0.5)),
    (["--trunk-mass-split", "1.5"], dict(trunk_mass_split=1.5)),
    (["--trunk-mass-split", "half"], dict(trunk_mass_split="half")),
    (["--lengths", "0.4,0.4,0.1,0.4,0.3,0.25,9"], dict(lengths=[0.4, 0.4, 0.1, 0.4, 0.3, 0.25, 9])),
    (["--load", "-1"], dict(load=-1)),
    (["--load", "2e6"], dict(load=2e6)),
    (["--limit", "strong"], dict(limit="strong")),
    (["--limit", "-5"], dict(limit=-5.0)),
    (["--limit", "1e7"], dict(limit=1e7)),
    (["--shear-limit", "lots"], dict(shear_limit="lots")),
    (["--shear-limit", "none", "--safe-load-by", "compression-and-shear"],
     dict(shear_limit="none", safe_load_by="compression-and-shear")),
    (["--frequency", "-1"], dict(frequency=-1)),
]


@pytest.mark.parametrize("cli, py", CASES, ids=[" ".join(c) for c, _ in CASES])
def test_a_refused_value_gives_the_clis_message(cli, py):
    expected = cli_error("dynamic", *MOTION, "--duration", "2", *cli)
    kwargs = dict(FROM_TO, duration=2.0)
    kwargs.update(py)
    with pytest.raises(sagittal.InputError) as e:
        sagittal.dynamic(**kwargs)
    assert str(e.value) == expected
    assert isinstance(e.value, ValueError)


MOTION_CASES = [
    (["--from", "90,90,0,-90,-90,800", "--to", "90,90,80,-90,-90,-90", "--duration", "2"],
     dict(from_=[90, 90, 0, -90, -90, 800], to=[90, 90, 80, -90, -90, -90], duration=2)),
    (["--from", "90,90,0,-90,-90,60", "--to", "90,90,80,-90,-90,-90", "--duration", "2"],
     dict(from_=[90, 90, 0, -90, -90, 60], to=[90, 90, 80, -90, -90, -90], duration=2)),
    ([*MOTION, "--duration", "1e5"], dict(FROM_TO, duration=1e5)),
    ([*MOTION, "--duration", "-2"], dict(FROM_TO, duration=-2)),
    ([*MOTION, "--mean-velocity", "0"], dict(FROM_TO, mean_velocity=0)),
    ([*MOTION, "--mean-velocity", "1e-9"], dict(FROM_TO, mean_velocity=1e-9)),
    ([*MOTION, "--duration", "2", "--samples", "200000"], dict(FROM_TO, duration=2, samples=200000)),
    ([*MOTION, "--duration", "2", "--samples", "1"], dict(FROM_TO, duration=2, samples=1)),
    ([*MOTION, "--duration", "2", "--step", "1e-6"], dict(FROM_TO, duration=2, step=1e-6)),
    ([*MOTION, "--duration", "2", "--step", "-1"], dict(FROM_TO, duration=2, step=-1)),
]


@pytest.mark.parametrize("cli, py", MOTION_CASES, ids=[" ".join(c) for c, _ in MOTION_CASES])
def test_a_refused_motion_gives_the_clis_message(cli, py):
    expected = cli_error("dynamic", *cli)
    with pytest.raises(sagittal.InputError) as e:
        sagittal.dynamic(**py)
    assert str(e.value) == expected


CRITICAL_CASES = [
    (["--range", "floor-ceiling"], dict(range="floor-ceiling")),
    (["--range", "floor-knuckle", "--step", "0"], dict(range="floor-knuckle", step=0)),
    (["--range", "floor-knuckle", "--step", "5,5,5,5,5,0"], dict(range="floor-knuckle", step=[5, 5, 5, 5, 5, 0])),
    (["--range", "floor-knuckle", "--step", "0.01"], dict(range="floor-knuckle", step=0.01)),
    (["--range", "floor-knuckle", "--step", "1", "--exhaustive"], dict(range="floor-knuckle", step=1, exhaustive=True)),
    (["--range", "floor-knuckle", "--band", "0"], dict(range="floor-knuckle", band=0)),
    (["--range", "floor-knuckle", "--band", "4"], dict(range="floor-knuckle", band=4)),
    (["--range", "floor-knuckle", "--load", "-3"], dict(range="floor-knuckle", load=-3)),
]


@pytest.mark.parametrize("cli, py", CRITICAL_CASES, ids=[" ".join(c) for c, _ in CRITICAL_CASES])
def test_a_refused_search_gives_the_clis_message(cli, py):
    expected = cli_error("critical", *cli)
    r = py.pop("range")
    with pytest.raises(sagittal.InputError) as e:
        sagittal.critical(r, **py)
    assert str(e.value) == expected


def test_a_refusal_carries_its_parts():
    with pytest.raises(sagittal.InputError) as e:
        sagittal.Body(weight=-3, stature=1.7)
    assert e.value.argument == "weight"
    assert e.value.value == "-3"
    assert e.value.expected.startswith("a body mass from")


def test_a_name_outside_the_choices_is_refused():
    with pytest.raises(sagittal.InputError, match=r"^invalid trunk_split: got 'bent', expected one of rigid, pelvic-rhythm, measured$"):
        sagittal.dynamic(**FROM_TO, duration=2, trunk_split="bent")
    with pytest.raises(TypeError, match="unexpected keyword argument 'trunksplit'"):
        sagittal.dynamic(**FROM_TO, duration=2, trunksplit="rigid")


def test_no_panic_crosses_into_python():
    with pytest.raises(sagittal.InternalError, match="a bug in sagittal"):
        sagittal._sagittal._panic_for_test()
    assert issubclass(sagittal.InternalError, RuntimeError)


STATIC_CASES = [
    (["--posture", "80,145,55,-100,-60,60"], dict(posture=[80, 145, 55, -100, -60, 60])),
    (["--posture", "80,145,55,-100,-60,800", "--allow-any-posture"],
     dict(posture=[80, 145, 55, -100, -60, 800], allow_any_posture=True)),
    (["--posture", "80,145,55,-100,-60,60", "--load", "-4"],
     dict(posture=[80, 145, 55, -100, -60, 60], load=-4)),
    (["--posture", "80,145,55,-100,-60,-60", "--trunk-split", "measured"],
     dict(posture=[80, 145, 55, -100, -60, -60], trunk_split="measured")),
    (["--posture", "80,145,55,-100,-60,-60", "--weight", "400", "--stature", "1.8"],
     dict(posture=[80, 145, 55, -100, -60, -60], weight=400, stature=1.8)),
]


@pytest.mark.parametrize("cli, py", STATIC_CASES, ids=[" ".join(c) for c, _ in STATIC_CASES])
def test_a_refused_posture_gives_the_clis_message(cli, py):
    for command, call in (("static", sagittal.static), ("max-load", sagittal.max_load)):
        if command == "max-load" and "load" in py:
            continue
        expected = cli_error(command, *cli)
        with pytest.raises(sagittal.InputError) as e:
            call(**py)
        assert str(e.value) == expected, command
