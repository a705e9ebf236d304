"""What the package's tests share: the `sagittal` binary (SAGITTAL_BIN, else the workspace's
release build) run for the same arguments, its JSON, and its one-line error in the package's
spelling (each `--option-name` written `option_name`, as the package names its arguments)."""

import json
import os
import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def binary() -> str:
    b = os.environ.get("SAGITTAL_BIN") or str(ROOT / "target" / "release" / "sagittal")
    if not Path(b).exists():
        pytest.fail(f"no sagittal binary at {b} (cargo build --release, or SAGITTAL_BIN)")
    return b


def cli_json(*args: str):
    """`sagittal ARGS --json`, parsed."""
    out = subprocess.run([binary(), *args, "--json"], capture_output=True, text=True)
    assert out.returncode in (0, 1), out.stderr
    return json.loads(out.stdout)


def cli_error(*args: str) -> str:
    """The message of `sagittal ARGS`, which must refuse its input (exit code 2), in the
    package's spelling."""
    out = subprocess.run([binary(), *args], capture_output=True, text=True)
    assert out.returncode == 2, (out.returncode, out.stdout, out.stderr)
    line = out.stderr.strip()
    assert "\n" not in line, line
    assert line.startswith("error: "), line
    return pythonic(line[len("error: "):])


def pythonic(message: str) -> str:
    """`--pelvis-length` → `pelvis_length`: the CLI's option named as the Python argument."""
    return re.sub(r"--([a-z][a-z0-9-]*)", lambda m: m.group(1).replace("-", "_"), message)


def csv_angles(a) -> str:
    return ",".join(repr(float(x)) for x in a)
