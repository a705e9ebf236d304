"""docs/python.md runs as written: its ```python blocks run in order in one namespace (in a
temporary directory, where the plot is written), and each block's printed output equals the
```text block that follows it on the page."""

import contextlib
import io
import os
import re
from pathlib import Path

from conftest import ROOT

PAGE = ROOT / "docs" / "python.md"


def blocks():
    text = PAGE.read_text(encoding="utf-8")
    found = re.findall(r"```(python|text)\n(.*?)```", text, re.S)
    pairs = []
    for i, (kind, body) in enumerate(found):
        if kind != "python":
            continue
        expected = found[i + 1][1] if i + 1 < len(found) and found[i + 1][0] == "text" else None
        pairs.append((body, expected))
    return pairs


def test_the_page_runs_as_written(tmp_path):
    pairs = blocks()
    assert len(pairs) >= 4
    namespace = {}
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        for code, expected in pairs:
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                exec(compile(code, str(PAGE), "exec"), namespace)
            if expected is not None:
                assert out.getvalue() == expected, code
    finally:
        os.chdir(cwd)
    png = tmp_path / "compression.png"
    assert png.exists() and png.stat().st_size > 10_000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
