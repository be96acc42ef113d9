"""The Kaitai Web IDE's pipeline in headless Chromium (tools/webide-check.js, webide-walk.js).

As the IDE does: the pinned compiler's JavaScript build compiles motn.ksy in the page in
debug mode, the result parses a file, and every object and instance is expanded. Every field
read from the file must have a byte range (start and end), no getter may throw, except in
the damaged conformance files, whose damaged records must fail at the field the suite's
manifest names (and nothing else may fail). docs/WEB-IDE.md says what this covers.
"""
from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import pytest

import motn_kaitai
from motn_kaitai.synth.conformance import write_suite

from viewer_browser import browser_or_skip

ROOT = Path(__file__).resolve().parent.parent
CHECK = ROOT / "tools" / "webide-check.js"


def webide_check(*files: Path, release: bool = False) -> dict:
    args = ["node", str(CHECK)] + (["--release"] if release else []) + [str(f) for f in files]
    proc = subprocess.run(args, capture_output=True, text=True, timeout=1200, check=False)
    assert proc.returncode == 0, proc.stderr[-3000:]
    out = json.loads(proc.stdout)
    assert out["console"] == [] and out["pageErrors"] == [], out
    assert out["compile"]["debug"] and out["compile"]["files"] == ["Motn.js"]
    return out


@pytest.fixture(scope="module")
def suite(tmp_path_factory) -> tuple[Path, dict]:
    directory = tmp_path_factory.mktemp("conformance")
    return directory, write_suite(directory)


def _sound(report: dict, label: str) -> None:
    assert report["failures"] == [], f"{label}: {report['failures'][:5]}"
    assert report["missing"] == [], f"{label}: fields without a byte range: {report['missing'][:5]}"
    assert report["objects"] > 1000 and report["instances"] > 100, label


def test_sample_and_sound_conformance_files(suite):
    browser_or_skip()
    directory, manifest = suite
    sound = [directory / f["file"] for f in manifest["files"] if f["profile"] != "damaged"]
    sample = Path(motn_kaitai.sample_path())
    out = webide_check(sample, *sound)
    for path in [sample, *sound]:
        _sound(out["files"][str(path)], path.name)


def _entry_index(path: Path, name: str) -> int:
    return next(s.index for s in motn_kaitai.load(path).sequences if s.name == name)


def test_damaged_conformance_files_fail_at_their_field(suite):
    browser_or_skip()
    directory, manifest = suite
    damaged = [f for f in manifest["files"] if f["profile"] == "damaged"]
    out = webide_check(*(directory / f["file"] for f in damaged))
    for f in damaged:
        path = directory / f["file"]
        report = out["files"][str(path)]
        (name, field), = f["damaged_sequences"].items()
        entry = f"motn.entries[{_entry_index(path, name)}]"
        failures = {x["where"]: x for x in report["failures"]}
        # The damaged entry's record, and the data-section walk that reaches it, stop at the field.
        for where in (f"{entry}.record", "motn.dataSection"):
            assert where in failures and failures[where]["field"] == field, (f["file"], where, failures.get(where))
        # The data section keeps what it read up to the failure: its last record is the partial one.
        partial = max(int(m.group(1)) for w in list(failures) + report["missing"]
                      if (m := re.match(r"motn\.dataSection\.records\[(\d+)\]", w)))
        allowed = (f"{entry}.record", f"motn.dataSection.records[{partial}]")
        for where in list(failures) + report["missing"]:
            ok = where in ("motn.dataSection", "motn.dataSection.records") or where.startswith(allowed)
            assert ok, f"{f['file']}: {where} fails outside the damaged record"
        assert report["objects"] > 1000, f["file"]


def test_real_file(real_path):
    """The whole retail file expanded (each entry's record dropped after its walk, so the
    page holds the data section's tree and one entry's at a time)."""
    browser_or_skip()
    report = webide_check(real_path, release=True)["files"][str(real_path)]
    _sound(report, real_path.name)
    assert report["objects"] > 1_000_000
