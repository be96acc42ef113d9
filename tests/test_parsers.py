"""Parsers in other languages, proven: the spec-level dump (docs/CONFORMANCE.md) that the
Python, JavaScript, Java and Go parsers generated from motn.ksy print (`tools/parse LANG FILE`)
equals the conformance suite's expected one on every file, fails the damaged entries at the
field the manifest names, and on the real file is the same in all four and agrees with the
library (motn_kaitai.load, the numpy path). The suite's checker (check.py) is tested too.

A language whose toolchain is missing is skipped, and fails under CI=true.
"""
from __future__ import annotations

import gc
import hashlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

import motn_kaitai
from motn_kaitai.cli import main
from motn_kaitai.layout import HINGE_AXIS
from motn_kaitai.spec_dump import spec_dump_text

from test_js import assert_same, load_reference

ROOT = Path(__file__).resolve().parent.parent
PARSE = ROOT / "tools" / "parse"
sys.path.insert(0, str(ROOT / "tools" / "parsers"))
import build  # noqa: E402

TOOLCHAINS = {"python": None, "javascript": "node", "java": "mvn", "go": "go"}


def _missing(message: str) -> None:
    if os.environ.get("CI"):
        pytest.fail(message + "; CI must run the cross-language tests")
    pytest.skip(message)


@pytest.fixture(scope="session", params=build.LANGUAGES)
def lang(request) -> str:
    """Each language whose driver builds here (skip, or fail in CI, where one cannot)."""
    name = request.param
    tool = TOOLCHAINS[name]
    if tool and shutil.which(tool) is None:
        _missing(f"{tool} is not installed: the {name} driver cannot be built")
    if name == "javascript" and not (ROOT / "tools" / "node_modules" / "kaitai-struct").is_dir():
        _missing("tools/node_modules is missing (run: npm ci --prefix tools --no-audit --no-fund)")
    try:
        build.driver(name)
    except build.BuildError as exc:
        pytest.fail(f"the {name} driver does not build: {exc}")
    return name


def parse(lang: str, path: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(PARSE), lang, str(path)], capture_output=True,
                          text=True, timeout=600)


def dump(lang: str, path: Path) -> str:
    proc = parse(lang, path)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout


def lines(text: str) -> list[dict[str, Any]]:
    return [json.loads(line) for line in text.splitlines()]


@pytest.fixture(scope="session")
def suite(tmp_path_factory) -> tuple[Path, dict]:
    """The conformance suite as `motn corpus` writes it."""
    root = tmp_path_factory.mktemp("parsers") / "suite"
    assert main(["corpus", str(root)]) == 0
    return root, json.loads((root / "manifest.json").read_text())


# ---- the suite ---------------------------------------------------------------------------

def test_suite_ships_the_spec_dump_and_its_checker(suite):
    root, manifest = suite
    for f in manifest["files"]:
        text = (root / f["spec_dump"]).read_text()
        assert f["spec_dump_sha256"] == hashlib.sha256(text.encode()).hexdigest()
        assert text == spec_dump_text((root / f["file"]).read_bytes())
        head, *entries = lines(text)
        assert head["format"] == "motn-spec-dump" and len(entries) == f["sequences"]
    assert (root / "check.py").is_file()
    readme = (root / "README.md").read_text()
    assert "python3 check.py" in readme and "spec.jsonl" in readme


def test_every_language_prints_the_expected_dump_of_every_file(lang, suite):
    root, manifest = suite
    kinds, errors = set(), {}
    for f in manifest["files"]:
        got = dump(lang, root / f["file"])
        want = (root / f["spec_dump"]).read_text()
        if got != want:  # name the first differing entry and field
            from motn_kaitai.synth.checker import compare_dumps
            _, report = compare_dumps(got, want, f["damaged_sequences"])
            raise AssertionError(f"{lang} on {f['file']}:\n" + "\n".join(report))
        for entry in lines(got)[1:]:
            kinds.add(entry["record"]["kind"])
            if "error" in entry["record"]:
                errors[(f["file"], entry["name"])] = entry["record"]["error"]
    # The suite exercises what it claims: every kind, and only the damaged entries fail, each
    # at the field the manifest names: so every language fails the same entries at the same
    # field (the test runs once per language).
    assert kinds == {"keyframed", "sampled", "prop"}
    assert errors == {(f["file"], name): field for f in manifest["files"]
                      for name, field in f["damaged_sequences"].items()}
    assert len(set(errors.values())) == len(errors) >= 6  # one spec rule per damaged file


# ---- the checker -------------------------------------------------------------------------

def run_checker(root: Path, *command: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(root / "check.py"), *command], capture_output=True,
                          text=True, timeout=900)


def test_checker_passes_a_conforming_parser(suite):
    root, manifest = suite
    proc = run_checker(root, sys.executable, str(PARSE), "python")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    n = len(manifest["files"])
    assert proc.stdout.rstrip().endswith(f"{n} passed, 0 failed")
    assert "damaged, fails at keyframed_body.check_block3_end as it must" in proc.stdout


def test_checker_names_the_entry_and_field_that_differ(suite, tmp_path):
    root, _ = suite
    # A parser that gets one key word wrong in entry 3 of every file, and one that crashes.
    wrong = tmp_path / "wrong.py"
    wrong.write_text(
        "import json, subprocess, sys\n"
        f"out = subprocess.run([sys.executable, {str(PARSE)!r}, 'python', sys.argv[1]],\n"
        "                     capture_output=True, text=True).stdout.splitlines()\n"
        "e = json.loads(out[4])\n"
        "for t in e['record'].get('tracks', []):\n"
        "    k = next((k for k in t['keyframes'] if k['words']), None)\n"
        "    if k: k['words'][-1] ^= 1; break\n"
        "out[4] = json.dumps(e)\n"
        "print('\\n'.join(out))\n")
    proc = run_checker(root, "--only", "coverage-0", sys.executable, str(wrong))
    assert proc.returncode == 1
    assert "FAIL coverage-0.motn: 1 of" in proc.stdout
    assert "entry 3 " in proc.stdout and ".keyframes[" in proc.stdout and "words[" in proc.stdout
    proc = run_checker(root, "--only", "damaged-block3", sys.executable, "-c", "import sys; sys.exit(3)")
    assert proc.returncode == 1 and "exit status 3" in proc.stdout and "printed nothing" in proc.stdout


# ---- the real file -----------------------------------------------------------------------

@pytest.fixture(scope="module")
def real_dumps(real_path) -> dict[str, str]:
    out = {}
    for name in build.LANGUAGES:
        tool = TOOLCHAINS[name]
        if tool and shutil.which(tool) is None:
            _missing(f"{tool} is not installed")
        out[name] = dump(name, real_path)
    return out


def test_real_file_dumps_are_the_same_in_every_language(real_dumps, real_bytes):
    digests = {lang: hashlib.sha256(text.encode()).hexdigest() for lang, text in real_dumps.items()}
    assert len(set(digests.values())) == 1, digests
    head, *entries = lines(real_dumps["python"])
    assert head["size"] == len(real_bytes) and len(entries) == head["num_entries"] == 1559
    assert not any("error" in e["record"] or "error" in e["extra"] for e in entries)


def tracks_of(record: dict[str, Any]) -> list[dict[str, Any]]:
    """A spec-dump record's tracks in the library's shape: keyframed tracks as they are,
    sampled and prop fields as per-frame tracks (one code-1 key per frame), as tools/dump.js
    and the library's frame_tracks give them."""
    def per_frame(words):
        return [{"frame": i, "flags": 1, "words": [w & 0xFFFF]} for i, w in enumerate(words)]
    if record["kind"] == "keyframed":
        return record["tracks"]
    out = []
    if record["kind"] == "sampled":
        frames = record["frames"]
        for ch, key in (("pos", "root_position"), ("rot", "root_rotation")):
            for i, axis in enumerate("xyz"):
                out.append({"bone_id": 0, "channel": ch, "axis": axis,
                            "keyframes": per_frame([f[key][i] for f in frames])})
        for j, bone in enumerate(frames[0]["bones"] if frames else []):
            # a hinge bone's one angle turns about layout.HINGE_AXIS (docs/SEMANTICS.md)
            axes = "xyz" if len(bone["angles"]) == 3 else HINGE_AXIS
            for i, axis in enumerate(axes):
                out.append({"bone_id": bone["bone_id"], "channel": "rot", "axis": axis,
                            "keyframes": per_frame([f["bones"][j]["angles"][i] for f in frames])})
        return out
    n = record["frame_count"] + 1
    for k, node in enumerate(record["nodes"]):
        chans = [("pos", [[p["position"]] * n for p in node["position"]]),
                 ("rot", [a if a is not None else [r["angle"]] * n
                          for a, r in zip(node["angles"], node["rotation"])]),
                 ("scale", [node["scales"][i::3] if node["scales"] is not None else [node["scale"][i]] * n
                            for i in range(3)])]
        for ch, per_axis in chans:
            for axis, words in zip("xyz", per_axis):
                out.append({"bone_id": None, "node_index": k, "channel": ch, "axis": axis,
                            "keyframes": per_frame(words)})
    return out


def test_real_file_dump_agrees_with_the_library(real_dumps, real_bytes):
    entries = lines(real_dumps["go"])[1:]
    ours = {"sequences": [{"index": e["index"], "name": e["name"], "kind": e["record"]["kind"],
                           "frame_count": e["record"]["frame_count"],
                           "tracks": tracks_of(e["record"])} for e in entries]}
    gc.disable()  # millions of small acyclic objects (see tests/test_js.py no_gc)
    try:
        assert_same(ours, load_reference(real_bytes))
    finally:
        gc.enable()
    motn = motn_kaitai.load(real_bytes)
    for e, seq in zip(entries, motn.sequences):
        block = seq.extra_data
        x = e["extra"]
        assert (x["flags"], x["unknown_04"], x["unknown_08"]) == \
            (block.flags, block.unknown_04, block.unknown_08), seq.name
        if block.tail is None and block.events is not None:
            assert [(v["frame"], v["event_type"], v["param"], bytes.fromhex(v["arg"]))
                    for v in x["events"][:-1]] == \
                [(v.frame, v.event_type, v.param, v.arg) for v in block.events], seq.name
        assert (x["tail"] is None) == (block.tail is None), seq.name


def test_unreadable_file_exits_2(lang, tmp_path):
    proc = parse(lang, tmp_path / "missing.bin")
    assert proc.returncode == 2 and proc.stdout == "" and "missing.bin" in proc.stderr


def test_a_file_the_header_rejects_gives_the_header_line_with_its_error(lang, tmp_path):
    path = tmp_path / "short.bin"
    path.write_bytes(bytes(range(40)))  # ofs_sequence_table 0x03020100: past the end
    assert lines(dump(lang, path)) == [{"format": "motn-spec-dump", "version": 1, "size": 40,
                                        "error": "file_header.ofs_sequence_table"}]


# ---- motn.ksy as a writer (tools/spec-rebuild) -------------------------------------------

SPEC_REBUILD = ROOT / "tools" / "spec-rebuild"


@pytest.fixture(scope="session", params=build.REBUILD_LANGUAGES)
def rw_lang(request) -> str:
    """Each language with read-write code (the JVM compiler is needed for both)."""
    if shutil.which("mvn") is None or shutil.which("java") is None:
        _missing("Maven and Java are needed for the JVM compiler's read-write code")
    try:
        build.rebuild_driver(request.param)
    except build.BuildError as exc:
        pytest.fail(f"the {request.param} read-write code does not build: {exc}")
    return request.param


def spec_rebuild(lang: str, path: Path, out: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SPEC_REBUILD), lang, str(path), str(out)],
                          capture_output=True, text=True, timeout=900)


def test_spec_rebuilds_the_sample_and_every_valid_suite_file(rw_lang, suite, tmp_path):
    root, manifest = suite
    paths = [Path(motn_kaitai.sample_path())] + [root / f["file"] for f in manifest["files"]
                                                 if not f["damaged_sequences"]]
    for path in paths:
        out = tmp_path / "out.bin"
        proc = spec_rebuild(rw_lang, path, out)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        assert "identical to" in proc.stdout and out.read_bytes() == path.read_bytes()


def test_spec_rebuild_rejects_a_damaged_file_at_its_field(rw_lang, suite, tmp_path):
    """The read-write code reads with the same checks: a damaged file never becomes an
    object tree to write (docs/CONFORMANCE.md), and nothing is written."""
    root, manifest = suite
    f = next(f for f in manifest["files"] if f["file"] == "damaged-block3-end.motn")
    out = tmp_path / "out.bin"
    proc = spec_rebuild(rw_lang, root / f["file"], out)
    assert proc.returncode == 1 and "/types/keyframed_body/seq/9" in proc.stderr
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_spec_rebuild_says_where_the_output_differs(tmp_path):
    import importlib.machinery
    import importlib.util
    loader = importlib.machinery.SourceFileLoader("spec_rebuild_tool", str(SPEC_REBUILD))
    module_spec = importlib.util.spec_from_loader(loader.name, loader)
    assert module_spec is not None
    tool = importlib.util.module_from_spec(module_spec)
    loader.exec_module(tool)
    assert tool.first_difference(b"abc", b"abc") is None
    assert tool.first_difference(b"abd", b"abc") == 2 and tool.first_difference(b"ab", b"abc") == 2


def test_spec_rebuilds_the_real_file(rw_lang, real_path, tmp_path):
    out = tmp_path / "rebuilt.bin"
    proc = spec_rebuild(rw_lang, real_path, out)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert hashlib.sha256(out.read_bytes()).digest() == hashlib.sha256(real_path.read_bytes()).digest()


# ---- the JVM and npm builds of compiler 0.11 ---------------------------------------------

def test_jvm_and_npm_compilers_generate_the_same_code(tmp_path):
    """Python and JavaScript from the JVM compiler equal generated/ (the npm compiler's);
    Java is the same too; Go differs by the package clause alone, which the npm build
    cannot write (it has no --go-package)."""
    if shutil.which("mvn") is None or shutil.which("node") is None:
        _missing("Maven and node are needed to run both compilers")
    for lang, committed in (("python", ROOT / "generated" / "python" / "motn.py"),
                            ("javascript", ROOT / "generated" / "javascript" / "Motn.js")):
        build.ksc_jvm("-t", lang, "-d", str(tmp_path / lang))
        (made,) = [p for p in (tmp_path / lang).rglob("*") if p.is_file()]
        assert made.read_text() == committed.read_text(), lang
    for lang, name in (("java", "Motn.java"), ("go", "motn.go")):
        npm_dir = tmp_path / f"npm-{lang}"
        subprocess.run(["node", str(ROOT / "tools" / "ksc.js"), "--target", lang, "--out", str(npm_dir)],
                       check=True, capture_output=True)
        build.ksc_jvm("-t", lang, *(["--go-package", "motn"] if lang == "go" else []),
                      "-d", str(tmp_path / lang))
        jvm = next((tmp_path / lang).rglob(name)).read_text()
        npm = (npm_dir / name).read_text()
        if lang == "go":
            assert jvm.replace("\npackage motn\n\n", "\n", 1) == npm and "\npackage " not in npm
        else:
            assert jvm == npm
