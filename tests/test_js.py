"""JavaScript conformance: the parser the compiler generates for JavaScript reads what Python reads.

tools/dump.js walks the JavaScript parser generated from motn.ksy; its JSON is
compared field for field with dumps built on the Python side, on synthetic
files and on the real file. The debug build (what the Kaitai Web IDE runs) must
give every field a start and end position. docs/motn.svg, the spec as a
picture, must be rendered from the current spec, reproducibly.
"""
from __future__ import annotations

import contextlib
import gc
import hashlib
import json
import os
import random
import re
import shutil
import struct
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai import export, spec
from motn_kaitai.spec import Motn

from motn_struct import keyframed_record, motn_file

ROOT = Path(__file__).resolve().parent.parent
DUMP_JS = ROOT / "tools" / "dump.js"
KSC_JS = ROOT / "tools" / "ksc.js"
RUNTIME = ROOT / "tools" / "node_modules" / "kaitai-struct" / "KaitaiStream.js"
#: The sequence fields tools/dump.js prints besides tracks.
SEQUENCE_FIELDS = ("index", "name", "kind", "frame_count")
#: The ksy field an error message names ("field keyframed_body.check_block3_end").
ERROR_FIELD = re.compile(r"\bfield ([a-z_][a-z0-9_]*(?:\.[a-z0-9_]+)*)")


def _missing(message: str) -> None:
    if os.environ.get("CI"):
        pytest.fail(message + "; CI must run the JavaScript tests")
    pytest.skip(message)


@pytest.fixture(scope="session")
def node() -> str:
    """The node executable, with the npm tools installed (skip, or fail in CI, without them)."""
    exe = shutil.which("node")
    if exe is None:
        _missing("node is not installed")
    if not RUNTIME.is_file():
        _missing("tools/node_modules is missing (run: npm ci --prefix tools --no-audit --no-fund)")
    return exe


def run_dump(node: str, path: Path, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run([node, str(DUMP_JS), *extra, str(path)], capture_output=True, text=True,
                          timeout=300)


def js_dump(node: str, path: Path) -> dict[str, Any]:
    proc = run_dump(node, path)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


# ---- the Python side ---------------------------------------------------------------------------

def _per_frame(words) -> list[dict[str, Any]]:
    return [{"frame": i, "flags": 1, "words": [w & 0xFFFF]} for i, w in enumerate(words)]


def _spec_sampled_tracks(record) -> list[dict[str, Any]]:
    """A sampled record's columns as the generated parser resolves them (root, masked bones)."""
    frames = record.body.frames
    cols = [(0, "pos", a, lambda f, i=i: f.root_position[i]) for i, a in enumerate("xyz")]
    cols += [(0, "rot", a, lambda f, i=i: f.root_rotation[i]) for i, a in enumerate("xyz")]
    for slot in frames[0].bones if frames else []:
        if slot.mask.is_present:
            axes = "z" if slot.mask.is_hinge else "xyz"
            cols += [(slot.bone_id, "rot", a, lambda f, n=slot.bone_id, i=i: f.bones[n].angles[i])
                     for i, a in enumerate(axes)]
    return [{"bone_id": b, "channel": c, "axis": a, "keyframes": _per_frame([get(f) for f in frames])}
            for b, c, a, get in cols]


def _spec_prop_tracks(record) -> list[dict[str, Any]]:
    body = record.body
    ns = body.num_samples
    out = []
    for k, (node, arrays) in enumerate(zip(body.nodes, body.arrays)):
        chans = [("pos", [[node.position[i].position] * ns for i in range(3)])]
        chans.append(("rot", [list(arrays.angles[i].samples) if node.rotation[i].ofs_angles
                              else [node.rotation[i].angle] * ns for i in range(3)]))
        chans.append(("scale", [arrays.scales[i::3] if node.ofs_scales else [node.scale[i]] * ns
                                for i in range(3)]))
        for channel, per_axis in chans:
            for a, words in zip("xyz", per_axis):
                out.append({"bone_id": None, "node_index": k, "channel": channel, "axis": a,
                            "keyframes": _per_frame(words)})
    return out


def spec_reference(data: bytes) -> dict[str, Any]:
    """The structural dump from the Python parser generated from the same spec."""
    root = spec.parse(data)
    sequences = []
    by_record: dict[int, dict[str, Any]] = {}  # entries sharing a record share its (read-only) dump
    for entry in root.entries:
        seq: dict[str, Any] = {"index": entry.index, "name": entry.name}
        if entry.ofs_record in by_record:
            sequences.append({**seq, **by_record[entry.ofs_record]})
            continue
        try:
            record, _ = spec.parse_record(root, entry.ofs_record)
            tracks = []
            if record.kind == Motn.RecordKind.keyframed:
                for channel_set in record.body.block1.channel_sets[:-1]:
                    for ch in channel_set.channels:
                        tracks.append({
                            "bone_id": ch.bone_id, "channel": ch.channel.name, "axis": ch.axis.name,
                            "keyframes": [{"frame": k.frame, "flags": k.code, "words": list(k.words)}
                                          for k in ch.keys]})
            elif record.kind == Motn.RecordKind.sampled:
                tracks = _spec_sampled_tracks(record)
            else:
                tracks = _spec_prop_tracks(record)
            part = {"kind": record.kind.name, "frame_count": record.num_frames, "tracks": tracks}
        except Exception as exc:  # noqa: BLE001 - a damaged record is part of the dump
            part = {"kind": None, "frame_count": None, "error": str(spec.wrap_kaitai_error(exc))}
            if len(data) >= entry.ofs_record + 4:  # the record's frame and rig words
                frame_info, rig_info = struct.unpack_from("<2H", data, entry.ofs_record)
                part["kind"] = "prop" if rig_info == 0xFFFF else "sampled" if rig_info >> 15 else "keyframed"
                part["frame_count"] = frame_info & 0x7FFF
        by_record[entry.ofs_record] = part
        sequences.append({**seq, **part})
    return {"sequences": sequences}


def load_reference(data: bytes) -> dict[str, Any]:
    """The structural dump from ``motn_kaitai.load``: its tracks' frames, flags and words."""
    sequences = []
    for seq in motn_kaitai.load(data).sequences:
        item: dict[str, Any] = {"index": seq.index, "name": seq.name, "kind": seq.kind,
                                "frame_count": seq.frame_count}
        try:
            item["tracks"] = [
                {"bone_id": None if getattr(t, "node_index", None) is not None else int(t.bone_id),
                 "node_index": getattr(t, "node_index", None), "channel": t.channel, "axis": t.axis,
                 "keyframes": [{"frame": int(t.frames[j]), "flags": int(t.flags[j]),
                                "words": np.asarray(t.key_words(j)).tolist()}
                               for j in range(t.num_keys)]}
                for t in seq.tracks]
        except motn_kaitai.MotnError as exc:
            item["error"] = str(exc)
        sequences.append(item)
    return {"sequences": sequences}


def python_dump(data: bytes) -> dict[str, Any]:
    """What ``motn dump --format json`` prints, each entry's record resolved by its id
    (tools/dump.js prints one object per entry)."""
    with np.errstate(invalid="ignore", over="ignore"):  # random words may be NaN or infinite halves
        return per_entry(export.dump_dict(motn_kaitai.load(data)))


def per_entry(doc: dict[str, Any]) -> dict[str, Any]:
    """A version-2 dump as one object per entry, its record resolved by id (the shape
    tools/dump.js prints)."""
    records = {r["id"]: r for r in doc["records"]}
    sequences = []
    for entry in doc["sequences"]:
        rec = records[entry["record"]]
        item = {"index": entry["index"], "name": entry["name"], "kind": rec["kind"],
                "frame_count": rec["frame_count"]}
        error = entry.get("error", rec.get("error"))
        if error is not None:
            item["error"] = error
        else:
            # sampled and prop records hold their per-frame tracks under frame_tracks
            item["tracks"] = rec.get("tracks", rec.get("frame_tracks", []))
        sequences.append(item)
    return {"sequences": sequences}


def _project_tracks(tracks: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [{"bone_id": t["bone_id"], "node_index": t.get("node_index"), "channel": t["channel"],
             "axis": t["axis"],
             "keyframes": [{"frame": k["frame"], "flags": k["flags"], "words": k["words"]}
                           for k in t["keyframes"]]} for t in tracks]


def structural(dump: dict[str, Any]) -> list[dict[str, Any]]:
    """The fields both dumps share, in a form where equality is field-for-field equality."""
    out = []
    for seq in dump["sequences"]:
        if "error" in seq:
            # The runtimes word errors differently; the spec field they name must agree.
            if not (isinstance(seq["error"], str) and seq["error"] and "tracks" not in seq):
                raise AssertionError(f"malformed error sequence {seq}")
            field = ERROR_FIELD.search(seq["error"])
            out.append({**{k: seq[k] for k in SEQUENCE_FIELDS},
                        "error": field.group(1) if field else "(no field named)"})
        else:
            item = {k: seq[k] for k in SEQUENCE_FIELDS}
            item["tracks"] = _project_tracks(seq["tracks"])
            out.append(item)
    return out


def first_difference(a: Any, b: Any, where: str = "") -> str | None:
    """Where two JSON values first differ, or None; keeps failures readable on big dumps."""
    if isinstance(a, dict) and isinstance(b, dict):
        if a.keys() != b.keys():
            return f"{where}: keys {sorted(a)} != {sorted(b)}"
        for k in a:
            diff = first_difference(a[k], b[k], f"{where}.{k}")
            if diff:
                return diff
        return None
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return f"{where}: length {len(a)} != {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            diff = first_difference(x, y, f"{where}[{i}]")
            if diff:
                return diff
        return None
    if type(a) is not type(b) or a != b:
        return f"{where}: {a!r} != {b!r}"
    return None


def assert_same(js: dict[str, Any], py: dict[str, Any]) -> None:
    a, b = structural(js), structural(py)
    if a != b:
        diff = first_difference(a, b, "sequences")
        raise AssertionError(f"JavaScript and Python dumps differ at {diff}")


# ---- synthetic files ---------------------------------------------------------------------------

def random_keyframed(rng: random.Random) -> bytes:
    frame_count = rng.choice([2, 3, rng.randint(4, 255), rng.randint(256, 700)])
    bone_ids = sorted(rng.sample(range(128), rng.randint(1, 6)))
    bones = [(b, rng.randint(1, 63) << 3) for b in bone_ids]
    tracks = []
    for _, bits in bones:
        for _ in range(bin(bits).count("1")):
            inner = sorted(rng.randint(0, frame_count - 1) for _ in range(rng.randint(0, 9)))
            codes = [rng.randint(0, 3) for _ in range(len(inner) + 2)]
            words = [[rng.getrandbits(16) for _ in range(c)] for c in codes]
            tracks.append((inner, codes, words))
    return keyframed_record(frame_count, bones, tracks)


def _damage(rec: bytes, fn) -> bytes:
    rec = bytearray(rec)
    fn(rec, dict(zip(("ofs2", "ofs3", "ofs4", "ofs5"), struct.unpack_from("<4H", rec, 4))))
    return bytes(rec)


def _u2(rec: bytearray, at: int, value: int) -> None:
    struct.pack_into("<H", rec, at, value)


_THREE_TRACKS = keyframed_record(10, [(0, 0x1C0)], [([4], [1, 1, 1], [[1], [2], [3]])] * 3)
#: One damaged keyframed record per spec rule, with the field both parsers must name.
DAMAGED = {
    "keyframed_body.check_block3_end": _damage(_THREE_TRACKS, lambda r, o: _u2(r, 8, o["ofs4"] - 1)),
    "channel_list.check_block1_end": _damage(_THREE_TRACKS, lambda r, o: _u2(r, 4, o["ofs2"] + 2)),
    "keyframed_body.ofs_block2": _damage(_THREE_TRACKS, lambda r, o: _u2(r, 4, 12)),
    "channel_set.check_reserved_bits": _damage(_THREE_TRACKS, lambda r, o: r.__setitem__(12, r[12] | 1)),
    "track_codes.check_unused_bits": _damage(_THREE_TRACKS, lambda r, o: r.__setitem__(o["ofs4"], r[o["ofs4"]] | 1)),
    "track_frames.inner": keyframed_record(10, [(0, 0x08)], [([12], [1, 1, 1], [[1], [2], [3]])]),
}


def damaged_record() -> bytes:
    return DAMAGED["keyframed_body.check_block3_end"]


def struct_file(seed: int) -> bytes:
    """A file from tests/motn_struct.py (independent of the package's writer): random keyframed
    records, aliases, and one damaged record (a different rule broken per seed)."""
    rng = random.Random(seed)
    records = [random_keyframed(rng) for _ in range(12)] + [list(DAMAGED.values())[seed % len(DAMAGED)]]
    entries = [(f"SEQ_{i:02d}", i) for i in range(len(records))]
    entries += [(f"ALIAS_{i}", rng.randrange(len(records) - 1)) for i in range(4)]  # not the damaged one
    rng.shuffle(entries)
    return motn_file(entries, records)


@pytest.fixture(scope="module")
def synthetic_paths(tmp_path_factory) -> list[Path]:
    """The generated corpus (``motn_kaitai.generate``: every record kind and layout branch)
    and struct-built files with a damaged record."""
    out = tmp_path_factory.mktemp("synthetic")
    files = {f"generated-{seed}.bin": motn_kaitai.to_bytes(motn_kaitai.generate(seed)) for seed in range(4)}
    files.update({f"struct-{seed}.bin": struct_file(seed) for seed in range(len(DAMAGED))})
    paths = []
    for name, data in files.items():
        (out / name).write_bytes(data)
        paths.append(out / name)
    return paths


# ---- the tests ---------------------------------------------------------------------------------

@pytest.mark.parametrize("reference", [python_dump, load_reference, spec_reference])
def test_dump_matches_python_on_synthetic_files(node, synthetic_paths, reference):
    kinds: set[str] = set()
    fields: set[str] = set()
    for path in synthetic_paths:
        js = js_dump(node, path)
        assert_same(js, reference(path.read_bytes()))
        kinds |= {s["kind"] for s in js["sequences"]}
        fields |= {s["error"] for s in structural(js) if "error" in s}
    # The corpus exercises what it claims to: every kind, and each damaged record's rule.
    assert kinds == {"keyframed", "sampled", "prop"}
    assert fields == set(DAMAGED)


def test_dump_fields_of_a_known_record(node, tmp_path):
    """Values computed by hand from the builder's inputs, not by either parser."""
    rec = keyframed_record(300, [(3, 0x100 | 0x08)],
                           [([7, 256], [3, 0, 2, 1], [[1, 2, 3], [], [4, 5], [6]]),
                            ([], [1, 0], [[7], []])])
    path = tmp_path / "known.bin"
    path.write_bytes(motn_file([("KNOWN", 0), ("ALIAS", 0)], [rec]))
    js = js_dump(node, path)
    assert js == {"sequences": [
        {"index": 0, "name": "KNOWN", "kind": "keyframed", "frame_count": 300, "tracks": [
            {"bone_id": 3, "channel": "pos", "axis": "x", "keyframes": [
                {"frame": 0, "flags": 3, "words": [1, 2, 3]}, {"frame": 7, "flags": 0, "words": []},
                {"frame": 256, "flags": 2, "words": [4, 5]}, {"frame": 299, "flags": 1, "words": [6]}]},
            {"bone_id": 3, "channel": "rot", "axis": "z", "keyframes": [
                {"frame": 0, "flags": 1, "words": [7]}, {"frame": 299, "flags": 0, "words": []}]}]},
        {"index": 1, "name": "ALIAS", "kind": "keyframed", "frame_count": 300, "tracks": [
            {"bone_id": 3, "channel": "pos", "axis": "x", "keyframes": [
                {"frame": 0, "flags": 3, "words": [1, 2, 3]}, {"frame": 7, "flags": 0, "words": []},
                {"frame": 256, "flags": 2, "words": [4, 5]}, {"frame": 299, "flags": 1, "words": [6]}]},
            {"bone_id": 3, "channel": "rot", "axis": "z", "keyframes": [
                {"frame": 0, "flags": 1, "words": [7]}, {"frame": 299, "flags": 0, "words": []}]}]}]}


def test_damaged_record_gives_error_not_tracks(node, tmp_path):
    path = tmp_path / "damaged.bin"
    path.write_bytes(motn_file([("GOOD", 0), ("BAD", 1)],
                               [keyframed_record(2, [(0, 0x08)], [([], [1, 1], [[1], [2]])]),
                                damaged_record()]))
    good, bad = js_dump(node, path)["sequences"]
    assert good["kind"] == "keyframed" and len(good["tracks"]) == 1
    assert bad == {"index": 1, "name": "BAD", "kind": "keyframed", "frame_count": 10,
                   "error": bad["error"]}
    assert bad["error"].startswith("field keyframed_body.check_block3_end: ValidationNotEqualError")


def test_unreadable_file_exits_2_with_message(node, tmp_path):
    path = tmp_path / "short.bin"
    path.write_bytes(b"\x20\0\0\0")
    proc = run_dump(node, path)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.startswith("dump.js: error: ")


@contextlib.contextmanager
def no_gc():
    """The real file's dumps are millions of small dicts and lists, which hold no cycles;
    the cyclic collector would only rescan them over and over (it trebles the time)."""
    gc.disable()
    try:
        yield
    finally:
        gc.enable()


@pytest.fixture(scope="module")
def real_js_dump(node, real_path) -> dict[str, Any]:
    with no_gc():
        return js_dump(node, real_path)


@pytest.mark.parametrize("reference", [python_dump, spec_reference])
def test_dump_matches_python_on_real_file(real_js_dump, real_bytes, reference):
    with no_gc():
        assert_same(real_js_dump, reference(real_bytes))
    assert len(real_js_dump["sequences"]) == 1559
    assert not any("error" in s for s in real_js_dump["sequences"])


# ---- debug mode (the Web IDE's build) ----------------------------------------------------------

@pytest.fixture(scope="module")
def debug_parser(node, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("js-debug")
    proc = subprocess.run([node, str(KSC_JS), "--target", "javascript", "--debug", "--out", str(out)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert (out / "Motn.js").is_file()
    return out


def sample_file(tmp_path: Path) -> Path:
    """The sample file bundled with the package (tools/make-sample)."""
    return Path(motn_kaitai.sample_path())


def positions(node: str, parser: Path, path: Path) -> tuple[int, dict[str, Any]]:
    proc = run_dump(node, path, "--parser", str(parser), "--positions")
    assert proc.stdout, proc.stderr
    return proc.returncode, json.loads(proc.stdout)


def test_debug_build_gives_every_field_a_position(node, debug_parser, tmp_path):
    sample = sample_file(tmp_path)
    rc, report = positions(node, debug_parser, sample)
    assert report["problems"] == [] and rc == 0
    # The walk reached every type of the spec, and every key of every sequence (each entry
    # parses its own record object; other instances, such as the data-section walk, add more).
    classes = report["classes"]
    types = {"Motn", *("".join(w.title() for w in t.split("_")) for t in spec.ksy()["types"])}
    assert set(classes) == types, f"the sample does not show types {sorted(types - set(classes))}"
    dump = spec_reference(sample.read_bytes())
    n_keys = sum(len(t["keyframes"]) for s in dump["sequences"] for t in s.get("tracks", []))
    assert classes["Entry"] == len(dump["sequences"]) and classes["Record"] >= len(dump["sequences"])
    assert classes["Key"] >= n_keys > 0
    assert report["instances"] >= 2 + 2 * len(dump["sequences"])  # entries, ofs_names, name + record each


def test_debug_build_dump_equals_normal_build(node, debug_parser, tmp_path):
    sample = sample_file(tmp_path)
    proc = run_dump(node, sample, "--parser", str(debug_parser))
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout) == js_dump(node, sample)


def test_position_check_can_fail(node, debug_parser, tmp_path):
    sample = sample_file(tmp_path)
    # The normal build has no _debug map at all.
    rc, report = positions(node, ROOT / "generated" / "javascript", sample)
    assert rc == 1 and report["problems"] == ["the parser is not a debug build (no _debug map)"]
    # A debug build that forgets one end position is caught at that field.
    broken = tmp_path / "broken"
    broken.mkdir()
    text = (debug_parser / "Motn.js").read_text()
    line = "this._debug.frameInfo.end = this._io.pos;"
    assert text.count(line) == 1
    (broken / "Motn.js").write_text(text.replace(line, ""))
    rc, report = positions(node, broken, sample)
    assert rc == 1 and report["problems"]
    assert all(p.endswith(".frameInfo: no start/end position") for p in report["problems"])
    assert len(report["problems"]) == report["classes"]["Record"]  # once per record object


# ---- docs/motn.svg: the spec as a picture ------------------------------------------------------

DIAGRAM = ROOT / "docs" / "motn.svg"
STAMP = re.compile(r"<!-- Rendered from motn\.ksy by tools/regen: graphviz source sha256 ([0-9a-f]{64}) -->")


@pytest.fixture(scope="module")
def graphviz_source(node, tmp_path_factory) -> str:
    out = tmp_path_factory.mktemp("graphviz")
    proc = subprocess.run([node, str(KSC_JS), "--target", "graphviz", "--out", str(out)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    (dot_file,) = out.iterdir()
    return dot_file.read_text()


def test_committed_diagram_is_rendered_from_this_spec(graphviz_source):
    stamp = STAMP.search(DIAGRAM.read_text())
    assert stamp, "docs/motn.svg has no source stamp; run tools/regen"
    assert stamp.group(1) == hashlib.sha256(graphviz_source.encode()).hexdigest(), \
        "docs/motn.svg is stale; run tools/regen"


def test_diagram_shows_every_type_of_the_spec():
    svg = DIAGRAM.read_text()
    clusters = set(re.findall(r"<title>cluster__(\w+)</title>", svg))
    assert clusters == {"motn", *spec.ksy()["types"]}


def test_diagram_rendering_is_deterministic(node, tmp_path):
    if shutil.which("dot") is None:
        _missing("Graphviz dot is not installed (Debian: apt-get install graphviz)")
    renders = []
    for name in ("a.svg", "b.svg"):
        proc = subprocess.run([node, str(KSC_JS), "--diagram", str(tmp_path / name)],
                              capture_output=True, text=True, timeout=300)
        assert proc.returncode == 0, proc.stderr
        renders.append((tmp_path / name).read_bytes())
    assert renders[0] == renders[1]
    assert STAMP.search(renders[0].decode()).group(1) == STAMP.search(DIAGRAM.read_text()).group(1)


def test_regen_without_dot_says_so_and_keeps_the_diagram(node, tmp_path):
    # A PATH holding only node: generated/ can still be checked, the diagram is judged by its stamp.
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    (bin_dir / "node").symlink_to(node)
    env = {**os.environ, "PATH": str(bin_dir)}
    proc = subprocess.run([node, str(KSC_JS), "--diagram", str(tmp_path / "x.svg")],
                          capture_output=True, text=True, env=env, timeout=300)
    assert proc.returncode == 1 and "Graphviz `dot` is not installed" in proc.stderr
    assert not (tmp_path / "x.svg").exists()
    proc = subprocess.run([node, str(KSC_JS), "--check"], capture_output=True, text=True, env=env,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "docs/motn.svg are fresh" in proc.stdout
