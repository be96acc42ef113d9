"""What a new user hits first: outputs that say what they did, arguments read
as documented, options checked up front, the API's conventions and the
packaging. One test (or more) per point of issue #14."""
from __future__ import annotations

import ast
import csv
import importlib
import io
import json
import math
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace
from unittest import mock

import numpy as np
import pytest

from motn_struct import motn_file
from cli_files import ROOT, assert_one_line_error, broken_record, idle_record, walk_record

import motn_kaitai
from motn_kaitai import MotnError, export, load, sample_path


def sample_kinds() -> dict[str, str]:
    """A sequence name of each kind in the bundled sample."""
    f = load(sample_path())
    return {kind: next(s.name for s in f.sequences if s.kind == kind)
            for kind in ("keyframed", "sampled", "prop")}


def badname_file(tmp_path: Path) -> Path:
    """A file whose entry 1 has a name pointer outside the name table."""
    import struct
    data = bytearray(motn_file([("WALK", 0), ("WALK_ALIAS", 0), ("IDLE", 1)],
                               [walk_record(), idle_record()]))
    ofs_names = struct.unpack_from("<I", data, 4)[0]
    struct.pack_into("<I", data, ofs_names + 4, len(data) + 100)
    path = tmp_path / "badname.motn"
    path.write_bytes(bytes(data))
    return path


def cli(*args, cwd: Path | None = None) -> SimpleNamespace:
    """Run ``motn ARGS`` in this process (fast; the subprocess tests of test_cli.py
    cover the real entry point): returncode, stdout (text and bytes) and stderr."""
    from motn_kaitai.cli import main
    out, err = io.TextIOWrapper(io.BytesIO(), encoding="utf-8"), io.StringIO()
    old_cwd = os.getcwd()
    try:
        if cwd is not None:
            os.chdir(cwd)
        with mock.patch.object(sys, "stdout", out), mock.patch.object(sys, "stderr", err):
            try:
                code = main([str(a) for a in args])
            except SystemExit as exc:  # argparse: --help, usage errors
                code = exc.code
            out.flush()
    finally:
        os.chdir(old_cwd)
    data = out.buffer.getvalue()
    return SimpleNamespace(returncode=code, stdout=data.decode("utf-8", "replace"),
                           stdout_bytes=data, stderr=err.getvalue())


def run_in(cwd: Path, *args, stdin=subprocess.DEVNULL, **kw) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    env.pop("MOTN_PROGRESS", None)
    return subprocess.run([sys.executable, "-m", "motn_kaitai", *map(str, args)], cwd=cwd,
                          env=env, stdin=stdin, capture_output=True, timeout=120, **kw)


# ----------------------------------------------------------------- 1. -o - is stdout

def test_dash_output_is_stdout_for_every_command(small, tmp_path):
    r = cli("rebuild", small, "-o", "-", cwd=tmp_path)
    assert r.returncode == 0 and r.stdout_bytes == small.read_bytes()
    assert "wrote" not in r.stderr
    r = cli("generate", "--seed", "5", "-o", "-", cwd=tmp_path)
    cli("generate", "--seed", "5", "-o", "g.motn", cwd=tmp_path)
    assert r.returncode == 0 and r.stdout_bytes == (tmp_path / "g.motn").read_bytes()
    for args in (("dump", small), ("sample", small, "WALK"), ("audit", small)):
        r = cli(*args, "-o", "-", cwd=tmp_path)
        plain = cli(*args, cwd=tmp_path)
        assert (r.returncode, r.stdout) == (plain.returncode, plain.stdout) and r.stdout
    pytest.importorskip("matplotlib")
    r = cli("plot", small, "WALK", "-o", "-", cwd=tmp_path)
    assert r.returncode == 0 and r.stdout_bytes.startswith(b"\x89PNG")
    assert not (tmp_path / "-").exists()


# ----------------------------------------------------------------- 2. nothing dropped silently

def test_csv_and_dashgl_say_what_they_leave_out():
    kinds = sample_kinds()
    f = load(sample_path())
    # The CSV holds every kind (sampled and prop records as one row per frame): nothing left out.
    r = cli("dump", "--format", "csv")
    assert r.returncode == 0 and r.stderr == ""
    with_rows = {s.name for s in f.sequences if s.tracks}  # GEN_NO_TRACKS has no keys to list
    assert {row["sequence"] for row in csv.DictReader(io.StringIO(r.stdout))} == with_rows
    assert {s.name for s in f.sequences if s.kind != "keyframed"} <= with_rows
    assert export.unrepresentable(f.sequences, "csv") == []
    # DashGL's layout has no per-frame kinds: it says what it leaves out.
    not_held = [s.name for s in f.sequences if s.kind != "keyframed"]
    r = cli("dump", kinds["prop"], "--dashgl")
    assert r.returncode == 1 and "prop record has no dashgl form" in r.stderr
    assert len(export.unrepresentable(f.sequences, "dashgl")) == len(not_held)
    # the JSON dump holds every kind: nothing to warn about
    r = cli("dump", kinds["prop"], kinds["sampled"])
    assert r.returncode == 0 and r.stderr == ""
    assert export.unrepresentable(f.sequences, "json") == []
    with pytest.raises(ValueError):
        export.unrepresentable(f.sequences, "xml")


# ----------------------------------------------------------------- 3. plot formats

@pytest.mark.parametrize("ext,magic", [("png", b"\x89PNG"), ("svg", b"<?xml"), ("pdf", b"%PDF")])
def test_plot_format_follows_the_extension(small, tmp_path, ext, magic):
    pytest.importorskip("matplotlib")
    out = tmp_path / f"walk.{ext.upper() if ext == 'pdf' else ext}"
    r = cli("plot", small, "WALK", "-o", out)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes().startswith(magic)
    if ext == "svg":
        assert b"<svg" in out.read_bytes()[:2000]


def test_plot_refuses_an_unknown_extension_before_work(small, tmp_path):
    for name in ("walk.jpg", "walk"):
        r = cli("plot", small, "NO_SUCH_SEQUENCE", "-o", tmp_path / name)
        assert_one_line_error(r, "image format", ".png, .svg, .pdf")
    assert list(tmp_path.iterdir()) == []


# ----------------------------------------------------------------- 4. rebuild says what it lost

def test_rebuild_of_a_damaged_table_keeps_it_or_says_what_was_lost(tmp_path, monkeypatch, capsys):
    from motn_kaitai import cli as cli_module, writer
    src = badname_file(tmp_path)
    out = tmp_path / "out.motn"
    r = cli("rebuild", src, "-o", out)  # the damaged name pointer is kept as it was
    assert r.returncode == 0 and "identical to the input" in r.stderr
    assert out.read_bytes() == src.read_bytes()
    # a writer that loses bytes (as the writer did for this file before it kept loaded bytes)
    real_to_bytes = writer.to_bytes
    monkeypatch.setattr(writer, "to_bytes", lambda m, **kw: real_to_bytes(m, **kw)[:-8])
    assert cli_module.main(["rebuild", str(src), "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert "damaged in the input: sequence #1" in err and "name pointer" in err
    size = len(src.read_bytes())
    assert f"the output differs from the input: {size - 8:,} bytes instead of {size:,}" in err
    assert "(in the input's trailer)" in err


# ----------------------------------------------------------------- 5. output checked before work

def test_corpus_into_an_unwritable_place_is_one_line(tmp_path):
    for target in (tmp_path / "missing" / "suite", Path("/proc/motn-suite")):
        r = cli("corpus", target)
        assert_one_line_error(r, f"cannot write {target}")
    assert not (tmp_path / "missing").exists()


def test_unwritable_output_fails_before_reading_the_input(tmp_path):
    garbage = tmp_path / "garbage.bin"
    garbage.write_bytes(b"not a motn file at all" * 10)
    if os.geteuid() == 0:
        target = Path("/proc/motn-test-output.json")  # no one can create files in /proc
    else:
        locked = tmp_path / "locked"
        locked.mkdir()
        locked.chmod(0o500)
        target = locked / "out.json"
    for args in (("dump", garbage), ("sample", garbage, "0"), ("audit", garbage),
                 ("rebuild", garbage), ("generate", "--seed", "1")):
        r = cli(*args, "-o", target)
        assert_one_line_error(r, f"cannot write {target}")  # not the garbage input's error


# ----------------------------------------------------------------- 6. audit: one entry point

def test_python_m_motn_kaitai_audit_is_the_motn_audit_command(small):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    for args in ((), (str(small),), (str(small), "--json")):
        a = subprocess.run([sys.executable, "-m", "motn_kaitai", "audit", *args], env=env,
                           capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=120)
        b = cli("audit", *args)
        assert (a.returncode, a.stdout, a.stderr) == (b.returncode, b.stdout, b.stderr)
    assert "sample.motn [bundled sample]" in cli("audit").stdout


@pytest.mark.parametrize("args", [("list",), ("info",), ("dump",), ("sample", "0"), ("audit",),
                                  ("audit", "--json"), ("generate", "--seed", "1", "-o", "-"),
                                  ("rebuild", str(sample_path()), "-o", "-"), ("--help",)])
def test_a_closed_pipe_is_not_a_traceback(args):
    read_end, write_end = os.pipe()
    os.close(read_end)  # the reader has gone (like `| head` after its lines)
    module = [] if args[0] == "-m" else ["-m", "motn_kaitai"]
    try:
        r = subprocess.run([sys.executable, *module, *args], stdout=write_end,
                           stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True,
                           env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120)
    finally:
        os.close(write_end)
    assert "Traceback" not in r.stderr and "BrokenPipe" not in r.stderr, r.stderr
    assert "Exception ignored" not in r.stderr, r.stderr
    assert r.returncode == 0


# ----------------------------------------------------------------- 7. FILE/SEQ

def test_a_file_name_without_its_suffix_is_pointed_at(tmp_path):
    (tmp_path / "motion.bin").write_bytes(Path(sample_path()).read_bytes())
    r = cli("info", "motion", cwd=tmp_path)
    assert_one_line_error(r, "no sequence named 'motion'", "did you mean the file motion.bin")
    r = cli("info", "missing.bin", cwd=tmp_path)
    assert_one_line_error(r, "cannot read missing.bin", "No such file")
    r = cli("info", "sub/missing", cwd=tmp_path)
    assert_one_line_error(r, "cannot read sub/missing", "No such file")


def test_piped_stdin_without_dash_is_refused(small, tmp_path):
    with open(small, "rb") as fh:
        r = run_in(tmp_path, "info", stdin=fh, text=True)
    assert_one_line_error(r, "stdin", "FILE -")
    with open(small, "rb") as fh:
        r = run_in(tmp_path, "info", "-", stdin=fh, text=True)
    assert r.returncode == 0 and "file            stdin (" in r.stdout
    assert "- reads stdin" in cli("info", "--help").stdout
    # an empty stdin (as from /dev/null or cron) is no reason to refuse
    assert run_in(tmp_path, "info").returncode == 0


def test_every_suggested_command_works_as_printed(tmp_path):
    kinds = sample_kinds()
    copy = tmp_path / "a copy.motn"  # a name that needs quoting
    copy.write_bytes(Path(sample_path()).read_bytes())
    cases = [("info", kinds["sampled"]), ("info", str(copy), kinds["prop"])]
    for args in cases:
        r = cli(*args, cwd=tmp_path)
        suggested = re.findall(r"`(motn [^`]+)`", r.stdout + r.stderr)
        assert suggested, (args, r.stdout, r.stderr)
        for command in suggested:
            words = shlex.split(command)
            assert words[0] == "motn"
            s = cli(*words[1:], cwd=tmp_path)
            assert s.returncode == 0, (command, s.stderr)


# ----------------------------------------------------------------- 8. names

def test_names_get_case_insensitive_hints_and_negative_indexes():
    assert_one_line_error(cli("info", "gen_codes"), "close matches: GEN_CODES")
    f = load(sample_path())
    with pytest.raises(KeyError, match="close matches: GEN_CODES"):
        f["gen_codes"]
    last = f.sequences[-1]
    assert cli("info", "-1").stdout.startswith(f"sequence #{last.index} {last.name}:")
    assert export.lookup(f, "-1") is last and export.lookup(f, -len(f)) is f.sequences[0]
    assert_one_line_error(cli("info", str(-len(f) - 1)), f"no sequence #{-len(f) - 1}")


# ----------------------------------------------------------------- 9. options checked up front

@pytest.mark.parametrize("args,needle", [
    (("plot", "0", "--dpi", "0"), "--dpi"), (("plot", "0", "--dpi", "-5"), "--dpi"),
    (("plot", "0", "--dpi", "100000"), "--dpi"), (("plot", "0", "--dpi", "x"), "--dpi"),
    (("dump", "--indent", "-3"), "--indent"), (("sample", "0", "--width", "3"), "--width"),
    (("sample", "0", "--bone", "500"), "--bone"), (("plot", "0", "--bone", "Tail"), "--bone"),
    (("generate", "--seed", "-1", "-o", "x.motn"), "--seed"),
    (("generate", "--seed", "1", "--sequences", "4095", "-o", "x.motn"), "--sequences"),
    (("generate", "--seed", "1", "--target-size", "5M", "-o", "x.motn"), "--target-size"),
    (("info", "0", "--unit", "grad"), "--unit"), (("sample", "0", "--axis", "w"), "--axis")])
def test_bad_option_values_are_usage_errors(args, needle, tmp_path):
    r = cli(*args, cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith("usage: motn ") and needle in r.stderr.splitlines()[-1]
    assert "internal error" not in r.stderr and "Traceback" not in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_plot_api_bounds_its_resolution(small, monkeypatch):
    from motn_kaitai import plot
    seq = load(small)["WALK"]
    for dpi in (0, -5, 100000, 2.5):
        with pytest.raises(ValueError, match="dpi"):
            plot.render(seq, "png", dpi=dpi)
    pytest.importorskip("matplotlib")
    monkeypatch.setattr(plot, "MAX_PIXELS", 10_000)  # a tiny budget: refused before drawing
    with pytest.raises(ValueError, match="pixels, more than 10,000: lower the dpi"):
        plot.render(seq, "png", dpi=100)
    r = cli("plot", small, "WALK", "-o", "-")
    assert_one_line_error(r, "lower the dpi")


# ----------------------------------------------------------------- 10. motn alone

def test_motn_alone_is_a_usage_error():
    r = cli()
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.startswith("usage: motn ") and "COMMAND" in r.stderr


# ----------------------------------------------------------------- 11. sample selection and units

def test_sample_selects_tracks_by_bone_channel_axis(small):
    rows = list(csv.reader(io.StringIO(cli("sample", small, "WALK", "--csv").stdout)))
    every = {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(rows[0])}
    for args in (("--bone", "Root"), ("--bone", "root"), ("--bone", "0")):
        r = cli("sample", small, "WALK", "--csv", *args)
        assert r.returncode == 0 and r.stdout == cli("sample", small, "WALK", "--csv").stdout
    r = cli("sample", small, "WALK", "--csv", "--channel", "rot")
    header = next(csv.reader(io.StringIO(r.stdout)))
    assert header == ["frame", "0:Root.rot.z (rad)"]
    r = cli("sample", small, "WALK", "--csv", "--channel", "rot", "--unit", "deg")
    sel = list(csv.reader(io.StringIO(r.stdout)))
    assert sel[0] == ["frame", "0:Root.rot.z (deg)"]
    assert [float(x[1]) for x in sel[1:]] == pytest.approx(
        [math.degrees(v) for v in every["0:Root.rot.z (rad)"]])
    r = cli("sample", small, "WALK", "--axis", "x", "--channel", "pos", "--unit", "rev")
    assert "rotations in revolutions" in r.stdout.splitlines()[0]
    assert_one_line_error(cli("sample", small, "WALK", "--bone", "9"), "no track matches",
                          "0:Root")


def test_sample_table_fits_its_width():
    for width in (60, 100, 200):
        lines = cli("sample", "GEN_CODES", "--width", str(width)).stdout.splitlines()
        assert max(map(len, lines[1:])) <= width
    wide = cli("sample", "GEN_CODES", "--width", "1000").stdout.splitlines()
    narrow = cli("sample", "GEN_CODES", "--width", "60").stdout.splitlines()
    assert "" not in wide and narrow.count("") >= 1
    # the same numbers either way
    numbers = sorted(w for line in narrow[1:] if line and not line.startswith("frame")
                     for w in line.split()[1:])
    assert numbers == sorted(w for line in wide[2:] for w in line.split()[1:])


def test_one_unit_option_on_info_sample_dump_and_plot(small, tmp_path):
    for command in ("info", "sample", "dump", "plot"):
        help_text = cli(command, "--help").stdout
        assert "--unit {rad,deg,rev}" in help_text and "default: rad" in help_text
    def walk_track(*extra):
        doc = json.loads(cli("dump", small, "WALK", *extra).stdout)
        return doc["records"][doc["sequences"][0]["record"]]["tracks"][1]
    rad, deg = walk_track(), walk_track("--unit", "deg")
    assert rad["channel"] == "rot"
    assert [k["value"] for k in deg["keyframes"]] == pytest.approx(
        [math.degrees(k["value"]) for k in rad["keyframes"]])
    rows = list(csv.DictReader(io.StringIO(cli("dump", small, "WALK", "--format", "csv",
                                                "--unit", "rev").stdout)))
    assert {r["unit"] for r in rows if r["channel"] == "rot"} == {"rev"}
    assert float(rows[-1]["value"]) == 0.25
    pytest.importorskip("matplotlib")
    assert cli("plot", small, "WALK", "--unit", "deg", "-o", tmp_path / "w.svg").returncode == 0


# ----------------------------------------------------------------- 12. --json, dump --grep

def test_list_and_info_json(small, damaged):
    rows = json.loads(cli("list", small, "--json").stdout)
    text = cli("list", small, "--no-header").stdout.splitlines()
    assert [r["name"] for r in rows] == [line.split()[1] for line in text]
    assert [(r["tracks"], r["keys"]) for r in rows] == [(2, 5), (2, 5), (1, 2)]
    r = cli("list", damaged, "--json")
    assert r.returncode == 1 and "check_block3_end" in json.loads(r.stdout)[1]["error"]
    info = json.loads(cli("info", small, "--json").stdout)
    assert (info["entries"], info["records"], info["tracks"], info["keys"]) == (3, 2, 3, 7)
    assert sum(reg["size"] for reg in info["regions"]) == info["size"] == small.stat().st_size
    seq = json.loads(cli("info", small, "WALK", "--json", "--unit", "deg").stdout)
    assert seq["shares_record_with"] == ["WALK_ALIAS"]
    rot = seq["tracks"][1]
    assert (rot["channel"], rot["min"], rot["max"], rot["unit"]) == ("rot", 0.0, 90.0, "deg")


def test_dump_grep_is_like_list_grep(small):
    names = [s["name"] for s in json.loads(cli("dump", small, "--grep", "^walk").stdout)["sequences"]]
    listed = [line.split()[1] for line in cli("list", small, "--grep", "^walk",
                                                "--no-header").stdout.splitlines()]
    assert names == listed == ["WALK", "WALK_ALIAS"]
    assert_one_line_error(cli("dump", small, "--grep", "nothing"), "no sequence name matches")
    assert_one_line_error(cli("dump", small, "--grep", "("), "bad regular expression")


# ----------------------------------------------------------------- 15. short reprs

def test_reprs_are_one_short_line(real_path):
    f = load(real_path)
    seq = f["A_WALK_L_02"]
    objects = [f, seq, seq.record, seq.tracks[0], seq.sample_table(), load(sample_path())]
    objects += [s.sampled or s.prop for s in f.sequences if s.kind != "keyframed"][:2]
    for obj in objects:
        text = repr(obj)
        assert "\n" not in text and len(text) < 160, text
    assert repr(f) == ("MotnFile(1559 sequences, 1319 records (+7 unreferenced): "
                       "keyframed 1293, prop 17, sampled 9)")


# ----------------------------------------------------------------- 16. what is damaged

def test_damaged_is_reliable_before_any_decoding(tmp_path):
    from motn_struct import motn_file as build
    path = tmp_path / "two-bad.motn"
    path.write_bytes(build([("WALK", 0), ("BAD", 1), ("BAD_ALIAS", 1), ("IDLE", 2), ("BAD2", 3)],
                           [walk_record(), broken_record(), idle_record(), broken_record()]))
    fresh = load(path)
    before = [(s.name, str(e)) for s, e in fresh.damaged()]
    assert [n for n, _ in before] == ["BAD", "BAD_ALIAS", "BAD2"]
    assert all("check_block3_end" in e for _, e in before)
    decoded = load(path)
    motn_kaitai.decode_all(decoded)
    assert [(s.name, str(e)) for s, e in decoded.damaged()] == before
    touched = []
    for s in load(path).sequences:
        try:
            s.tracks
        except MotnError:
            touched.append(s.name)
    assert touched == [n for n, _ in before]
    assert load(sample_path()).damaged() == []


def test_damaged_on_a_damaged_real_file(real_bytes):
    """The real file with every 25th keyframed record broken (in memory): damaged() finds
    each, the same whether or not decode_all ran first; Record.error alone does not."""
    import struct
    data = bytearray(real_bytes)
    loaded = load(real_bytes)
    ofs_data = struct.unpack_from("<I", data, 8)[0]
    broken = [r for r in loaded.records if r.kind == "keyframed"][::25]
    for r in broken:  # block 4 one byte early: check_block3_end fails
        at = ofs_data + r.data_ofs + 8
        struct.pack_into("<H", data, at, struct.unpack_from("<H", data, at)[0] - 1)
    fresh = load(bytes(data))
    known_at_load = sum(s.record.error is not None for s in fresh.sequences)
    found = [(s.name, str(e)) for s, e in fresh.damaged()]
    assert known_at_load < len(found)  # lazily decoded: Record.error alone misses most
    referenced = {s.record.data_ofs for s in loaded.sequences}
    assert {s.record.data_ofs for s, _ in fresh.damaged()} == \
        {r.data_ofs for r in broken if r.data_ofs in referenced}
    assert all("field keyframed_body." in e for _, e in found)  # check_block3_end, or the order rule
    after = load(bytes(data))
    motn_kaitai.decode_all(after)
    assert [(s.name, str(e)) for s, e in after.damaged()] == found


def test_damaged_entry_alone_is_found(tmp_path):
    f = load(badname_file(tmp_path))
    assert [(s.index, "name pointer" in str(e)) for s, e in f.damaged()] == [(1, True)]


# ----------------------------------------------------------------- 17. misuse is TypeError/ValueError

def test_api_misuse_raises_type_and_value_errors(small):
    from motn_kaitai import Record, plot, to_bytes
    from motn_kaitai.model import Track
    f = load(small)
    cases = [(lambda: Record("bogus", 1), ValueError), (lambda: to_bytes("x"), TypeError),
             (lambda: export.lookup(f, 1.5), TypeError), (lambda: f[None], TypeError),
             (lambda: f["WALK"].track(0, "scale", "x"), ValueError),
             (lambda: f["WALK"].track(0, "pos", "w"), ValueError),
             (lambda: f["WALK"].sample(unit="grad"), ValueError),
             (lambda: export.dump_dict(f, unit="grad"), ValueError),
             (lambda: load(small, parser="fast"), ValueError),
             (lambda: Track.from_values(0, "scale", "x", [0, 1], [0.0, 1.0]), ValueError)]
    sampled = load(sample_path())[sample_kinds()["sampled"]]
    cases += [(lambda: sampled.sample(unit="grad"), ValueError),
              (lambda: sampled.sample(code0="nope"), ValueError),
              (lambda: plot.render(sampled, "png", unit="grad"), ValueError),
              (lambda: plot.render(f["WALK"], "gif"), ValueError)]
    for call, expected in cases:
        with pytest.raises(expected) as info:
            call()
        assert not isinstance(info.value, MotnError), info.value


def _docstrings(only: Path | None = None) -> list[tuple[str, str]]:
    out = []
    for path in [only] if only else _package_files():
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
                doc = ast.get_docstring(node)
                if doc:
                    out.append((f"{path.relative_to(ROOT / 'motn_kaitai')}:{getattr(node, 'name', '<module>')}",
                                doc))
    return out


def _package_files() -> list[Path]:
    """The package's own modules, folders included (not the generated parser)."""
    return sorted(p for p in (ROOT / "motn_kaitai").rglob("*.py") if "_generated" not in p.parts)


def _module_of(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def test_docstrings_name_functions_that_exist():
    refs = set()
    for where, doc in _docstrings():
        for ref in re.findall(r"\bmotn_kaitai(?:\.[A-Za-z_][A-Za-z0-9_]*)+", doc):
            refs.add((where, ref.rstrip(".")))
    assert len(refs) > 5
    # packages that exist only once installed (pyproject's package-dir maps them)
    tool = (ROOT / "pyproject.toml").read_text()
    missing = []
    for where, ref in sorted(refs):
        if ref.startswith("motn_kaitai._") and f'"{ref}"' in tool:
            continue
        parts = ref.split(".")
        obj = None
        for i in range(len(parts), 0, -1):  # the longest importable module, then attributes
            try:
                obj = importlib.import_module(".".join(parts[:i]))
            except ImportError:
                continue
            for attr in parts[i:]:
                obj = getattr(obj, attr, None)
            break
        if obj is None:
            missing.append(f"{where}: {ref}")
    assert missing == []


def test_docstring_cross_references_resolve():
    """Every :func:/:meth:/:class:/:data:/:attr:/:mod: name in a docstring is found: in its
    module, in the package, or as a member of a class of its module."""
    role = re.compile(r":(?:func|meth|class|data|attr|mod):`~?([^`]+)`")
    package = importlib.import_module("motn_kaitai")
    missing, seen = [], 0
    for path in _package_files():
        if path.stem == "__main__":
            continue
        module = importlib.import_module(_module_of(path))
        for where, doc in _docstrings(path):
            for ref in role.findall(doc):
                seen += 1
                if not (_resolves(module, ref) or _resolves(package, ref) or any(
                        isinstance(v, type) and hasattr(v, ref.split(".")[-1])
                        for v in vars(module).values())
                        or (ref.startswith("motn_kaitai.") and _imports_as(ref))):
                    missing.append(f"{where}: {ref}")
    assert seen > 20
    assert missing == []


def _resolves(base, dotted: str) -> bool:
    obj = base
    for attr in dotted.split("."):
        obj = getattr(obj, attr, None)
        if obj is None:
            return False
    return True


def _imports_as(dotted: str) -> bool:
    parts = dotted.split(".")
    for i in range(len(parts), 0, -1):
        try:
            module = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        return _resolves(module, ".".join(parts[i:])) if parts[i:] else True
    return False


# ----------------------------------------------------------------- 18. track lookup and labels

def test_track_by_bone_name_channel_axis(real_path):
    seq = load(real_path)["A_WALK_L_02"]
    t = seq.track("RightFoot", "rot", "x")
    assert (t.bone_id, t.bone_name, t.channel, t.axis) == (9, "RightFoot", "rot", "x")
    assert seq.track(9, "rot", "x") is t and seq.track("rightfoot", "rot", "x") is t
    with pytest.raises(KeyError, match="no bone named"):
        seq.track("Tail", "rot", "x")


def test_sample_table_carries_labels(small):
    seq = load(small)["WALK"]
    table = seq.sample_table(unit="deg")
    assert table.labels == ["0:Root.pos.x", "0:Root.rot.z"]
    assert np.array_equal(table.values, seq.sample(unit="deg"))
    assert np.array_equal(table["0:Root.rot.z"], seq.sample(unit="deg")[1])
    assert table.tracks == seq.tracks and list(table.frames) == list(range(10))
    with pytest.raises(KeyError, match="0:Root.pos.x"):
        table["9:RightFoot.rot.x"]
    with pytest.raises(KeyError, match="no pos.y track"):
        seq.track("Root", "pos", "y")


# ----------------------------------------------------------------- 19. packaging

def test_licence_metadata_version_and_typing_marker():
    licence = (ROOT / "LICENSE").read_text()
    assert "MIT License" in licence and "CC0-1.0" in licence and "motn.ksy" in licence
    tomllib = pytest.importorskip("tomllib")
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert "MIT" in project["license"]["text"] and "CC0-1.0" in project["license"]["text"]
    assert project["authors"] and project["urls"]
    assert "License :: OSI Approved :: MIT License" in project["classifiers"]
    assert "version" not in project and "version" in project["dynamic"]
    import yaml
    meta = yaml.safe_load((ROOT / "motn.ksy").read_text())["meta"]
    assert meta["license"] == "CC0-1.0"
    assert (ROOT / "motn_kaitai" / "py.typed").is_file()
    from importlib.metadata import version
    assert version("motn-kaitai") == motn_kaitai.__version__


# ----------------------------------------------------------------- 20. docs stay inside the repo

def _doc_files() -> list[Path]:
    return [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def test_docs_refer_to_no_file_outside_the_repository():
    outside = re.compile(r"FORMAT-NOTES|SAMPLED-NOTES|\.\./shared/(?!corpus/motion\.bin)")
    texts = [(p.name, p.read_text()) for p in _doc_files()]
    texts += [(where, doc) for where, doc in _docstrings()]
    texts.append(("motn.ksy", (ROOT / "motn.ksy").read_text()))
    assert [(name, m.group()) for name, text in texts for m in outside.finditer(text)] == []
    for path in _doc_files():
        for target in re.findall(r"\]\(([^)#:]+)(?:#[^)]*)?\)", path.read_text()):
            assert (path.parent / target).exists(), f"{path.name} links to missing {target}"


def test_region_diagram_is_current_and_page_wide():
    diagram = ROOT / "docs" / "regions.svg"
    text = diagram.read_text()
    width = float(re.search(r'<svg[^>]*\bwidth="([0-9.]+)pt"', text).group(1))
    assert 300 <= width <= 800  # readable at page width, unlike the compiler's graph
    for label in ("header", "sequence table", "extra data", "name table", "data", "block 5"):
        assert label in text
    assert "regions.svg" in (ROOT / "README.md").read_text()
    if not shutil_which("dot"):
        pytest.skip("Graphviz's dot is not installed (.ci/run installs it)")
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "diagram"), "--check"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


def shutil_which(name: str) -> str | None:
    import shutil
    return shutil.which(name)


def test_cli_doc_names_every_option():
    """docs/CLI.md's table shows every command and option the parser has."""
    import argparse
    from motn_kaitai.cli import build_parser
    text = (ROOT / "docs" / "CLI.md").read_text()
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    missing = []
    for name, parser in sub.choices.items():
        if f"`motn {name}" not in text:
            missing.append(name)
        for action in parser._actions:
            spellings = [o for o in action.option_strings if o not in ("-h", "--help")]
            if spellings and not any(f"{o} " in text or f"{o}]" in text for o in spellings):
                missing.append(f"{name} {'/'.join(spellings)}")
    assert missing == []
