"""Running `motn view` pages in headless Chromium for the tests: tools/viewer-browser.js
(playwright-core pinned in tools/, driving Debian's /usr/bin/chromium; no browser download).

Tests that need the browser call :func:`browser_or_skip` first: it skips with the reason
where Chromium or the npm tools are absent, and fails instead under ``CI=true``.
"""
from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parent.parent
RUNNER = ROOT / "tools" / "viewer-browser.js"
CHROMIUM = Path(os.environ.get("MOTN_CHROMIUM", "/usr/bin/chromium"))
PLAYWRIGHT = ROOT / "tools" / "node_modules" / "playwright-core"


def browser_or_skip() -> None:
    """Skip (fail under CI) unless node, the npm tools and Chromium are all present."""
    missing = None
    if shutil.which("node") is None:
        missing = "node is not installed"
    elif not PLAYWRIGHT.is_dir():
        missing = "tools/node_modules/playwright-core is missing (npm ci --prefix tools --no-audit --no-fund)"
    elif not CHROMIUM.is_file():
        missing = f"Chromium is not at {CHROMIUM} (Debian: apt-get install -y chromium)"
    if missing:
        if os.environ.get("CI"):
            pytest.fail(missing + "; CI must run the browser tests")
        pytest.skip(missing)


def run_job(page: Path, steps: list[dict[str, Any]], *, timeout: float = 600,
            **options: Any) -> dict[str, Any]:
    """Open ``page`` in Chromium, wait for ``window.motn.ready``, run ``steps`` (see
    tools/viewer-browser.js) and return {"results", "console", "pageErrors"}."""
    with tempfile.TemporaryDirectory() as tmp:
        job = Path(tmp) / "job.json"
        job.write_text(json.dumps({"page": str(page), "steps": steps, **options}))
        proc = subprocess.run(["node", str(RUNNER), str(job)], capture_output=True, text=True,
                              timeout=timeout, check=False)
    if proc.returncode != 0:
        raise AssertionError(f"tools/viewer-browser.js failed ({proc.returncode}): {proc.stderr[-3000:]}")
    return json.loads(proc.stdout)


def as_float(value: float | str) -> float:
    """A value from the page ("NaN", "Infinity" and "-Infinity" come as strings)."""
    return float(value.replace("Infinity", "inf")) if isinstance(value, str) else float(value)


def same_values(a: list[float | str], b: list[float], tolerance: float = 1e-9) -> tuple[bool, str]:
    """True when the two rows agree within ``tolerance`` (NaN matches NaN, infinities match)."""
    if len(a) != len(b):
        return False, f"{len(a)} values, expected {len(b)}"
    for i, (x, y) in enumerate(zip(a, b)):
        x = as_float(x)
        if math.isnan(y) and math.isnan(x):
            continue
        if math.isinf(y) or math.isinf(x):
            if x != y:
                return False, f"frame {i}: {x} != {y}"
            continue
        if not abs(x - y) <= tolerance:
            return False, f"frame {i}: {x!r} vs {y!r} (|diff| {abs(x - y):.3g})"
    return True, ""
