"""`motn view` in a real browser: headless Chromium runs the page (tests/viewer_browser.py).

The page's `window.motn.sequences()` must equal `motn list --json` and `sample()` must equal
`Sequence.sample()` (|diff| <= 1e-9), on the bundled sample, every conformance file and a
fixed sample of the real file's sequences of each kind; `open()` switches files; bad files
show one message; no console error and no uncaught error on any of them.
"""
from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai.synth.conformance import write_suite
from motn_kaitai.viewer import write_page

from viewer_browser import browser_or_skip, run_job, same_values

ROOT = Path(__file__).resolve().parent.parent
#: "sequence 'NAME', field F, offset 0xN: reason": the part both sides must agree on.
ERROR_WHERE = re.compile(r"^(sequence .*?, field [a-z0-9_.]+, offset 0x[0-9a-f]+): ")
#: Real-file sequences sampled, per kind: every Nth entry of that kind in table order.
REAL_STRIDE = {"keyframed": 97, "sampled": 2, "prop": 4}


def motn_list_json(path: Path) -> list[dict]:
    """What `motn list FILE --json` prints (exit 1 when some entry is damaged)."""
    proc = subprocess.run([sys.executable, "-m", "motn_kaitai", "list", str(path), "--json"],
                          capture_output=True, text=True, check=False)
    assert proc.returncode in (0, 1), proc.stderr
    return json.loads(proc.stdout)


def expected_samples(path: Path, names: list[str]) -> dict[str, list[tuple[tuple, np.ndarray]]]:
    f = motn_kaitai.load(path)
    out = {}
    for name in names:
        seq = f[name]
        labels = [(t.bone_id, t.channel, t.axis) for t in seq.tracks]
        out[name] = list(zip(labels, seq.sample()))
    return out


def check_list(page_rows: list[dict], listed: list[dict], label: str) -> None:
    assert len(page_rows) == len(listed), label
    for got, want in zip(page_rows, listed):
        got = dict(got)
        got.pop("shared")
        assert got.pop("checked") is True, label  # every record went through the parser
        error, want_error = got.pop("error"), want.get("error")
        want = {k: v for k, v in want.items() if k != "error"}
        assert got == want, f"{label}: {got} != {want}"
        if want_error is None:
            assert error is None, f"{label} #{got['index']}: {error}"
        else:
            # The library's decoder and the generated parser word some reasons differently;
            # the sequence, the ksy field and the offset must be the same.
            assert error is not None, f"{label} #{got['index']}: the page found no error"
            where = ERROR_WHERE.match(want_error)
            assert where and error.startswith(where.group(1) + ": "), f"{label}: {error!r} vs {want_error!r}"


def check_samples(page: dict, expected: dict, label: str) -> int:
    n = 0
    for name, rows in expected.items():
        got = page[name]
        assert "error" not in got, f"{label} {name}: {got.get('error')}"
        assert len(got["tracks"]) == len(rows), f"{label} {name}"
        for track, ((bone, channel, axis), values) in zip(got["tracks"], rows):
            assert (track["bone_id"], track["channel"], track["axis"]) == (bone, channel, axis), name
            ok, why = same_values(track["values"], values.tolist())
            assert ok, f"{label} {name} {bone}.{channel}.{axis}: {why}"
            n += 1
    return n


@pytest.fixture(scope="module")
def suite(tmp_path_factory) -> tuple[Path, dict]:
    directory = tmp_path_factory.mktemp("conformance")
    manifest = write_suite(directory)
    return directory, manifest


@pytest.fixture(scope="module")
def empty_page(tmp_path_factory) -> Path:
    return write_page(tmp_path_factory.mktemp("page") / "view.html")


def _files_job(files: list[Path], names: dict[Path, list[str]]) -> list[dict]:
    steps: list[dict] = []
    for path in files:
        steps += [{"op": "open", "file": str(path)}, {"op": "sequences"},
                  {"op": "sample", "names": names[path]}]
    return steps


def test_sample_and_every_conformance_file(suite, empty_page):
    """One page opens the sample and every conformance file in turn (open() switches files)."""
    browser_or_skip()
    directory, _ = suite
    files = [Path(motn_kaitai.sample_path())] + sorted(directory.glob("*.motn"))
    listed = {p: motn_list_json(p) for p in files}
    names = {p: [r["name"] for r in listed[p] if "error" not in r] for p in files}
    out = run_job(empty_page, _files_job(files, names))
    assert out["console"] == [] and out["pageErrors"] == [], out
    checked = 0
    for i, path in enumerate(files):
        opened, rows, samples = out["results"][3 * i:3 * i + 3]
        assert opened == {"ok": True, "error": None}, path.name
        check_list(rows, listed[path], path.name)
        checked += check_samples(samples, expected_samples(path, names[path]), path.name)
    assert checked > 1000  # every track of every sound sequence of 13 files


def test_damaged_entries_are_listed_with_their_error(suite, empty_page):
    """A damaged record shows the library's field and offset; the rest stays usable."""
    browser_or_skip()
    directory, manifest = suite
    damaged = [f for f in manifest["files"] if f["profile"] == "damaged"]
    assert damaged
    steps = []
    for f in damaged:
        name = next(iter(f["damaged_sequences"]))
        steps += [{"op": "open", "file": str(directory / f["file"])}, {"op": "select", "name": name},
                  {"op": "dom", "selector": "#detail-error"}, {"op": "sample", "names": [name]},
                  {"op": "message"}]
    out = run_job(empty_page, steps)
    assert out["console"] == [] and out["pageErrors"] == [], out
    for i, f in enumerate(damaged):
        opened, selected, shown, sample, message = out["results"][5 * i:5 * i + 5]
        assert opened["ok"], f["file"]
        assert selected["row"]["error"], f["file"]
        assert shown == [selected["row"]["error"]]
        assert list(sample.values())[0]["error"] == selected["row"]["error"]
        field = next(iter(f["damaged_sequences"].values()))
        assert f"field {field}, " in selected["row"]["error"]  # where the manifest says it fails
        assert "1 damaged entry is listed" in message


def test_bad_files_show_one_message(tmp_path, empty_page):
    browser_or_skip()
    data = Path(motn_kaitai.sample_path()).read_bytes()
    bad = {"empty.motn": b"", "text.motn": b"this is not a MOTN file\n" * 10,
           "truncated.motn": data[:len(data) // 2]}
    steps = []
    for name, content in bad.items():
        (tmp_path / name).write_bytes(content)
        steps += [{"op": "open", "file": str(tmp_path / name)}, {"op": "message"},
                  {"op": "sequences"}]
    # After the bad ones, a good file opens normally in the same page.
    steps += [{"op": "open", "file": str(Path(motn_kaitai.sample_path()))}, {"op": "message"}]
    out = run_job(empty_page, steps)
    assert out["console"] == [] and out["pageErrors"] == [], out
    for i, name in enumerate(bad):
        opened, message, rows = out["results"][3 * i:3 * i + 3]
        assert not opened["ok"] and opened["error"] == message, name
        assert name in message and ("MOTN" in message), message
        assert rows == []
    assert out["results"][-2]["ok"] and out["results"][-1] == ""
    empty = out["results"][1]
    assert "empty" in empty
    truncated = out["results"][7]
    assert "field file_header.len_file" in truncated  # the header's length check names the field


#: Sets the list's filters and the unit toggle as a user would; returns the texts they change.
FILTERS = """(async () => {
  const $ = (id) => document.getElementById(id);
  const set = (el, value) => { el.value = value; el.dispatchEvent(new Event("input")); };
  const out = [];
  set($("search"), "WALK"); out.push($("count").textContent);
  set($("search"), ""); set($("kind"), "sampled"); out.push($("count").textContent);
  set($("kind"), "");
  out.push(document.querySelector("#curves h4").textContent);
  const deg = document.querySelector("input[name=unit][value=deg]");
  deg.checked = true; deg.dispatchEvent(new Event("change"));
  out.push(document.querySelector("#curves h4").textContent);
  return out;
})()"""


def _real_names(listed: list[dict]) -> list[str]:
    chosen = []
    for kind, stride in REAL_STRIDE.items():
        rows = [r for r in listed if r["kind"] == kind and "error" not in r]
        chosen += [r["name"] for r in rows[::stride]]
    return chosen


def test_real_file(real_path, tmp_path):
    """The real file embedded: the list equals `motn list --json`, a fixed sample of every kind
    equals Sequence.sample(), and the 63-track A_WALK_L_02 draws its curves and preview."""
    browser_or_skip()
    listed = motn_list_json(real_path)
    names = _real_names(listed)
    assert {"keyframed", "sampled", "prop"} == {r["kind"] for r in listed if r["name"] in names}
    page = write_page(tmp_path / "real.html", real_path.read_bytes(), real_path.name)
    out = run_job(page, [{"op": "sequences"}, {"op": "sample", "names": names},
                         {"op": "select", "name": "A_WALK_L_02"}, {"op": "metrics"},
                         {"op": "eval", "expr": FILTERS}])
    assert out["console"] == [] and out["pageErrors"] == [], out
    rows, samples, selected, metrics, filtered = out["results"]
    # The search box and the kind filter count what motn list has; the unit toggle relabels.
    walks = sum("walk" in r["name"].lower() for r in listed)
    sampled = sum(r["kind"] == "sampled" for r in listed)
    assert filtered[0] == f"{walks} of {len(listed)} sequences"
    assert filtered[1] == f"{sampled} of {len(listed)} sequences"
    assert "(m, rad)" in filtered[2] and "(m, deg)" in filtered[3]
    check_list(rows, listed, real_path.name)
    assert check_samples(samples, expected_samples(real_path, names), real_path.name) > 300
    assert selected["row"]["tracks"] == 63 and selected["plots"] >= 4
    assert metrics["heap_used_mb"] < 200  # the viewer does not keep a parsed tree of the file
