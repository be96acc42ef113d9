"""The ``motn`` command line, driven as a user would: ``python -m motn_kaitai ...``
in a subprocess, on small files built here with tests/motn_struct.py, on the
bundled sample and on the real motion.bin."""
from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import os
import pty
import struct
import subprocess
import sys
from pathlib import Path

import pytest

from cli_files import (H05, H1, H2, HM1, ROOT, assert_one_line_error,
                       idle_record, motn, walk_record)
from motn_struct import motn_file

COMMANDS = ("list", "info", "dump", "schema", "export", "sample", "plot", "generate", "rebuild", "audit")

# ------------------------------------------------------------------------- help

@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_has_help_with_an_example(command):
    r = motn(command, "--help")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith(f"usage: motn {command}")
    examples = r.stdout.split("examples:\n", 1)[1]
    assert f"motn {command}" in examples


def test_top_level_help_lists_every_command():
    r = motn("--help")
    assert r.returncode == 0
    for command in COMMANDS:
        assert f"    {command} " in r.stdout


# ------------------------------------------------------------------------- list / info

def test_list_one_line_per_entry(small):
    r = motn("list", small)
    assert r.returncode == 0, r.stderr
    header, *rows = r.stdout.splitlines()
    assert header.split() == ["#", "name", "kind", "rig", "frames", "tracks", "keys", "record"]
    cells = [row.split() for row in rows]
    assert [c[1] for c in cells] == ["WALK", "WALK_ALIAS", "IDLE"]
    assert cells[0][:7] == ["0", "WALK", "keyframed", "0", "10", "2", "5"]
    assert cells[1][4:] == cells[0][4:]  # the alias shares the record
    assert cells[2][:7] == ["2", "IDLE", "keyframed", "0", "5", "1", "2"]
    assert cells[0][7] == "data+0x000000"
    assert cells[2][7] == f"data+0x{len(walk_record()):06x}"
    assert r.stderr == ""


def test_list_grep_is_a_case_insensitive_regex(small):
    r = motn("list", small, "--grep", "^walk", "--no-header")
    assert [line.split()[1] for line in r.stdout.splitlines()] == ["WALK", "WALK_ALIAS"]
    r = motn("list", small, "--grep", "NOPE")
    assert r.returncode == 1 and r.stdout == ""  # as grep (tests/test_answers.py)
    assert_one_line_error(motn("list", small, "--grep", "("), "bad regular expression")


def test_info_summary_regions_tile_the_file(small):
    r = motn("info", small)
    assert r.returncode == 0, r.stderr
    out = r.stdout
    assert "entries         3" in out
    assert "2 distinct referenced" in out
    assert "keyframed 2" in out
    assert "tracks          3 (7 keys)" in out
    regions = [line.split() for line in out.split("regions", 1)[1].splitlines()[1:]]
    offsets = [int(r_[-3], 16) for r_ in regions]
    sizes = [int(r_[-2].replace(",", "")) for r_ in regions]
    assert offsets[0] == 0
    assert all(o + s == nxt for o, s, nxt in zip(offsets, sizes, offsets[1:]))
    assert offsets[-1] + sizes[-1] == small.stat().st_size
    assert sizes[-1] == 32  # the build stamp


def test_info_sequence_shows_units_and_names(small):
    r = motn("info", small, "WALK")
    assert r.returncode == 0, r.stderr
    assert "sequence #0 WALK: keyframed, rig 0, 10 frames" in r.stdout
    assert "shares its record with WALK_ALIAS" in r.stdout
    pos = next(line for line in r.stdout.splitlines() if " pos " in line)
    assert pos.split()[-4:] == ["-1.000", "..", "2.000", "m"]
    rot = next(line for line in r.stdout.splitlines() if " rot " in line)
    assert rot.split()[-4:] == ["0.000", "..", "1.571", "rad"]  # a quarter turn, default unit
    for unit, quarter in (("deg", "90.000"), ("rev", "0.250"), ("rad", "1.571")):
        r = motn("info", small, "WALK", "--unit", unit)
        rot = next(line for line in r.stdout.splitlines() if " rot " in line)
        assert rot.split()[-2:] == [quarter, unit]
    # by table index too
    assert motn("info", small, "2").stdout.startswith("sequence #2 IDLE")


def test_unknown_sequence_suggests_close_names(small):
    r = motn("info", small, "WALC")
    assert_one_line_error(r, "WALC", "WALK")
    assert_one_line_error(motn("info", small, "7"), "no sequence #7")


# ------------------------------------------------------------------------- dump

KEY_FIELDS = {"frame", "flags", "words", "value", "slope_in", "slope_out"}


def test_dump_json_layout_and_values(small):
    r = motn("dump", small)
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert list(doc)[:2] == ["format", "dump_format_version"]
    assert (doc["format"], doc["dump_format_version"], doc["frame_rate"]) == ("motn-dump", 3, 30)
    data = small.read_bytes()
    assert doc["source"] == {"file": "small.motn", "size": len(data),
                             "sha256": hashlib.sha256(data).hexdigest()}
    assert doc["tool"]["name"] == "motn-kaitai" and doc["units"]["rotation"] == "rad"
    assert doc["complete"] is True
    seqs = doc["sequences"]
    assert [s["name"] for s in seqs] == ["WALK", "WALK_ALIAS", "IDLE"]
    assert [s["record"] for s in seqs] == [0, 0, 1]  # the alias shares record 0
    records = doc["records"]
    assert [r["id"] for r in records] == [0, 1]
    for s in seqs:
        assert set(s) == {"index", "name", "record", "extra"}
    for rec in records:
        assert set(rec) == {"id", "kind", "frame_count", "rig_info", "data_ofs", "orphan",
                            "wide_key_counts", "tracks"}
        for t in rec["tracks"]:
            assert set(t) == {"bone_id", "bone_name", "channel", "axis", "keyframes"}
            for k in t["keyframes"]:
                assert set(k) == KEY_FIELDS
    walk = records[0]
    assert (seqs[0]["index"], walk["kind"], walk["rig_info"], walk["frame_count"],
            walk["data_ofs"], walk["orphan"]) == (0, "keyframed", 0, 10, 0, False)
    px, rz = walk["tracks"]
    assert (px["bone_id"], px["channel"], px["axis"]) == (0, "pos", "x")
    assert isinstance(px["bone_name"], str) and px["bone_name"]
    assert [k["frame"] for k in px["keyframes"]] == [0, 4, 9]
    assert [k["flags"] for k in px["keyframes"]] == [1, 2, 3]
    assert [k["words"] for k in px["keyframes"]] == [[H1], [H05, H2], [0, 0, HM1]]
    assert [k["value"] for k in px["keyframes"]] == [1.0, 2.0, -1.0]
    assert [k["slope_in"] for k in px["keyframes"]] == [0.0, 0.5, 0.0]
    assert [k["slope_out"] for k in px["keyframes"]] == [0.0, 0.5, 0.0]
    assert (rz["channel"], rz["axis"]) == ("rot", "z")
    assert rz["keyframes"][1]["value"] == pytest.approx(math.pi / 2)  # 0.25 turn in radians
    idle = records[seqs[2]["record"]]
    idle_key0 = idle["tracks"][0]["keyframes"][0]
    assert idle_key0 == {"frame": 0, "flags": 0, "words": [], "value": 0.0,
                         "slope_in": 0.0, "slope_out": 0.0}
    assert idle["tracks"][0]["keyframes"][1]["value"] == pytest.approx(math.pi / 4)
    assert idle["data_ofs"] == len(walk_record())


def test_dump_selected_sequences_in_order(small):
    doc = json.loads(motn("dump", small, "IDLE", "0").stdout)
    assert [s["name"] for s in doc["sequences"]] == ["IDLE", "WALK"]
    assert doc["complete"] is False
    # only the records the selection uses, in data-section order
    assert [r["frame_count"] for r in doc["records"]] == [10, 5]
    assert [doc["records"][s["record"]]["frame_count"] for s in doc["sequences"]] == [5, 10]


def test_dump_damaged_sequence_gets_error_others_written(damaged, tmp_path):
    out = tmp_path / "d.json"
    r = motn("dump", damaged, "-o", out)
    assert r.returncode == 1
    doc = json.loads(out.read_text())
    walk, bad = (doc["records"][s["record"]] for s in doc["sequences"])
    assert "tracks" in walk and "error" not in walk
    assert "tracks" not in bad and bad["raw"]  # written back as its bytes
    assert "check_block3_end" in bad["error"]
    warnings = r.stderr.splitlines()
    assert warnings and all(w.startswith("motn: warning: ") for w in warnings)
    assert any("check_block3_end" in w for w in warnings)


def test_dump_csv_one_row_per_key(small):
    r = motn("dump", small, "--format", "csv")
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    assert list(rows[0]) == ["sequence_index", "sequence", "bone_id", "bone_name", "channel",
                             "axis", "key", "frame", "flags", "words", "value", "slope_in",
                             "slope_out", "unit", "node_index"]
    assert [row["unit"] for row in rows[:5]] == ["m"] * 3 + ["rad"] * 2
    assert len(rows) == 5 + 5 + 2  # WALK, its alias, IDLE
    second = rows[1]
    assert (second["sequence"], second["channel"], second["axis"], second["frame"],
            second["flags"], second["words"]) == ("WALK", "pos", "x", "4", "2", "3800 4000")
    assert float(second["value"]) == 2.0 and float(second["slope_out"]) == 0.5


def test_dump_csv_leaves_damaged_out(damaged):
    r = motn("dump", damaged, "--format", "csv")
    assert r.returncode == 1
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    assert {row["sequence"] for row in rows} == {"WALK"}
    assert "BAD" in r.stderr


def test_dump_dashgl_layout(small):
    r = motn("dump", small, "WALK", "IDLE", "--dashgl")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert list(doc) == ["WALK", "IDLE"]
    px, rz = doc["WALK"]
    assert set(px) == {"boneId", "type", "axis", "frames"}
    assert (px["boneId"], px["type"], px["axis"]) == (0, "pos", "x")
    assert px["frames"] == [{"frame": 0, "easing": [], "value": 1.0},
                            {"frame": 4, "easing": [0.5], "value": 2.0},
                            {"frame": 9, "easing": [0.0, 0.0], "value": -1.0}]
    assert rz["frames"][1]["value"] == pytest.approx(math.pi / 2)
    assert doc["IDLE"][0]["frames"][0] == {"frame": 0, "easing": [], "value": 0.0}


def test_dump_dashgl_rejects_csv(small):
    assert_one_line_error(motn("dump", small, "--dashgl", "--format", "csv"), "--dashgl")


# ------------------------------------------------------------------------- sample / plot

def test_sample_csv_hits_the_keys(small):
    r = motn("sample", small, "WALK", "--csv")
    assert r.returncode == 0, r.stderr
    rows = list(csv.reader(io.StringIO(r.stdout)))
    header, body = rows[0], rows[1:]
    assert header[0] == "frame" and len(header) == 3
    assert header[1].startswith("0:") and header[1].endswith(".pos.x (m)")
    assert header[2].endswith(".rot.z (rad)")
    assert [int(row[0]) for row in body] == list(range(10))
    px = [float(row[1]) for row in body]
    assert px[0] == pytest.approx(1.0) and px[4] == pytest.approx(2.0)
    assert px[9] == pytest.approx(-1.0)
    assert float(body[9][2]) == pytest.approx(math.pi / 2)


def test_sample_table_on_bundled_sample():
    r = motn("sample", "0")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith("# ") and "radians" in lines[0]
    assert lines[1].split()[0] == "frame"
    n_frames = int(lines[0].split(": ", 1)[1].split()[0])
    n_blocks = lines.count("") + 1  # column blocks that fit the width, each with a header
    assert len(lines) == 1 + n_blocks * (1 + n_frames)
    assert max(map(len, lines[1:])) <= 100


def test_sample_needs_a_sequence(small):
    assert_one_line_error(motn("sample", small), "sequence")


def test_plot_png(small, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "walk.png"
    r = motn("plot", small, "WALK", "-o", out)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    r = motn("plot", small, "WALK", "--bone", "3", "-o", out)
    assert_one_line_error(r, "no track matches the selection", "0:Root")  # the words of `motn sample`


def test_plot_without_matplotlib_is_a_clear_error(small, tmp_path):
    fake = tmp_path / "fake"
    (fake / "matplotlib").mkdir(parents=True)
    (fake / "matplotlib" / "__init__.py").write_text("raise ImportError('hidden for the test')\n")
    r = motn("plot", small, "WALK", "-o", tmp_path / "x.png",
             env={"PYTHONPATH": f"{fake}{os.pathsep}{ROOT}"})
    assert_one_line_error(r, "matplotlib", "pip install")
    assert not (tmp_path / "x.png").exists()


# ------------------------------------------------------------------------- bad input, output

def test_garbage_file_is_one_line_exit_2(tmp_path):
    junk = tmp_path / "junk.bin"
    junk.write_bytes(bytes(range(256)) * 3)
    for command in ("list", "info", "dump"):
        assert_one_line_error(motn(command, junk), "junk.bin")


def test_truncated_file_is_one_line_exit_2(small, tmp_path):
    cut = tmp_path / "cut.bin"
    data = small.read_bytes()
    for size in (0, 10, 40, len(data) // 2, len(data) - 1):
        cut.write_bytes(data[:size])
        assert_one_line_error(motn("list", cut), "cut.bin")


def test_missing_file_and_directory(tmp_path):
    assert_one_line_error(motn("list", tmp_path / "nope.bin"), "No such file")
    assert_one_line_error(motn("list", tmp_path), "directory")


def test_output_into_missing_directory_is_an_error(small, tmp_path):
    out = tmp_path / "no" / "such" / "dir" / "out.json"
    r = motn("dump", small, "-o", out)
    assert_one_line_error(r, "does not exist")
    assert not (tmp_path / "no").exists()
    assert_one_line_error(motn("generate", "--seed", "1", "-o", out), "does not exist")
    assert_one_line_error(motn("plot", small, "WALK", "-o", out.with_suffix(".png")),
                          "does not exist")


def test_failed_run_leaves_existing_output_intact(small, tmp_path):
    out = tmp_path / "keep.json"
    out.write_text("old")
    assert_one_line_error(motn("dump", small, "NOPE", "-o", out))
    assert out.read_text() == "old"
    assert motn("dump", small, "IDLE", "-o", out).returncode == 0
    assert json.loads(out.read_text())["sequences"][0]["name"] == "IDLE"
    assert [p.name for p in tmp_path.iterdir()] == ["keep.json"]  # no temp files left



def test_csv_to_a_file_is_what_stdout_gets(small, tmp_path):
    """The file is written piece by piece as the rows are made, stdout all at once."""
    out = tmp_path / "all.csv"
    assert motn("dump", small, "--format", "csv", "-o", out).returncode == 0
    assert out.read_text() == motn("dump", small, "--format", "csv").stdout
    assert [p.name for p in tmp_path.iterdir()] == ["all.csv"]


@pytest.mark.parametrize("failure", [RuntimeError, KeyboardInterrupt])
def test_csv_dump_failing_midway_leaves_existing_output_intact(small, tmp_path, monkeypatch,
                                                               capsys, failure):
    """Streaming CSV fails after the temporary file got rows: it is removed, the old output
    stays, and stdout gets nothing."""
    from motn_kaitai import cli as cli_module
    from motn_kaitai.export import csv_text
    made = []
    real = csv_text._csv_text

    def second_record_fails(record, unit="rad"):
        if made:
            raise failure("boom")
        made.append(record)
        return real(record, unit)
    monkeypatch.setattr(csv_text, "_csv_text", second_record_fails)
    out = tmp_path / "keep.csv"
    out.write_text("old")
    assert cli_module.main(["dump", str(small), "--format", "csv", "-o", str(out)]) in (2, 130)
    assert made and out.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["keep.csv"]  # no temp file left
    made.clear()
    capsys.readouterr()
    assert cli_module.main(["dump", str(small), "--format", "csv"]) in (2, 130)
    assert capsys.readouterr().out == ""

# ------------------------------------------------------------------------- progress

def test_no_progress_bar_when_piped(small, tmp_path):
    r = motn("dump", small, "-o", tmp_path / "all.json")
    assert r.returncode == 0 and r.stderr == ""
    r = motn("list", small)
    assert r.returncode == 0 and r.stderr == ""


def test_output_through_a_symlink_replaces_its_target(small, tmp_path):
    real = tmp_path / "real.json"
    real.write_text("old")
    link = tmp_path / "link.json"
    link.symlink_to(real)
    assert motn("dump", small, "IDLE", "-o", link).returncode == 0
    assert link.is_symlink()
    assert json.loads(real.read_text())["sequences"][0]["name"] == "IDLE"


def test_output_to_a_fifo_is_written_not_replaced(small, tmp_path):
    import threading
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_bytes()))
    reader.start()
    r = motn("dump", small, "IDLE", "-o", fifo)
    reader.join(timeout=60)
    assert r.returncode == 0, r.stderr
    assert fifo.is_fifo()  # still the FIFO: renaming over it would have replaced the node
    assert json.loads(got[0])["sequences"][0]["name"] == "IDLE"


def test_progress_bar_on_a_terminal(small):
    master, slave = pty.openpty()
    try:
        r = motn("list", small, stderr=slave)
        os.close(slave)
        slave = None
        seen = b""
        while True:
            try:
                chunk = os.read(master, 4096)
            except OSError:
                break
            if not chunk:
                break
            seen += chunk
    finally:
        if slave is not None:
            os.close(slave)
        os.close(master)
    assert r.returncode == 0
    text = seen.decode()
    assert "list [" in text and "3/3" in text and "\r" in text
    assert r.stdout.count("\n") == 4  # the listing itself is untouched


# ------------------------------------------------------------------------- generate, rebuild, audit

def test_generate_rebuild_roundtrip(tmp_path):
    gen = tmp_path / "gen.motn"
    r = motn("generate", "--seed", "7", "-o", gen)
    assert r.returncode == 0, r.stderr
    again = tmp_path / "again.motn"
    assert motn("generate", "--seed", "7", "-o", again).returncode == 0
    assert gen.read_bytes() == again.read_bytes()
    listed = motn("list", gen, "--no-header")
    assert listed.returncode == 0 and listed.stdout.strip()
    rebuilt = tmp_path / "rebuilt.motn"
    r = motn("rebuild", gen, "-o", rebuilt)
    assert r.returncode == 0, r.stderr
    assert rebuilt.read_bytes() == gen.read_bytes()
    assert "identical" in r.stderr


def test_rebuild_malformed_input(tmp_path):
    junk = tmp_path / "junk.bin"
    junk.write_bytes(b"\xff" * 64)
    assert_one_line_error(motn("rebuild", junk, "-o", tmp_path / "out.bin"))
    assert not (tmp_path / "out.bin").exists()


def test_audit_exit_status(tmp_path):
    gen = tmp_path / "gen.motn"
    assert motn("generate", "--seed", "3", "-o", gen).returncode == 0
    r = motn("audit", gen)
    assert r.returncode == 0, r.stdout + r.stderr
    report = json.loads(motn("audit", gen, "--json").stdout)
    assert isinstance(report, dict) and report
    bad = bytearray(gen.read_bytes())
    struct.pack_into("<I", bad, 0x10, len(bad) + 4)  # len_file no longer matches
    junk = tmp_path / "junk.bin"
    junk.write_bytes(bytes(bad))
    r = motn("audit", junk)
    assert r.returncode != 0


# ------------------------------------------------------------------------- no FILE: the bundled sample

def test_commands_default_to_the_bundled_sample():
    from motn_kaitai import load, sample_path
    expected = load(sample_path()).names
    r = motn("list", "--no-header")
    assert r.returncode == 0, r.stderr
    assert [line.split()[1] for line in r.stdout.splitlines()] == expected
    assert motn("info").returncode == 0
    doc = json.loads(motn("dump", expected[0]).stdout)
    assert doc["sequences"][0]["name"] == expected[0]
    assert doc["source"]["file"] == sample_path().name
    assert motn("audit").returncode == 0


# ------------------------------------------------------------------------- the real file

def test_real_file_list_and_info(real_path):
    r = motn("list", real_path, "--no-header")
    assert r.returncode == 0, r.stderr
    rows = [line.split() for line in r.stdout.splitlines()]
    assert len(rows) == 1559
    assert [row[1] for row in rows[:2]] == ["ERROR", "ERROR_1"]
    assert sum(1 for row in rows if row[2] == "keyframed") >= 1293
    r = motn("info", real_path)
    assert r.returncode == 0, r.stderr
    assert "entries         1,559" in r.stdout and "1,319 distinct referenced" in r.stdout
    assert "tracks          78,669" in r.stdout
    assert "per-frame       1,656 tracks" in r.stdout  # sampled 6 x 16 + 3 x 49, prop 157 nodes x 9


def test_real_file_walk(real_path, tmp_path):
    r = motn("info", real_path, "A_WALK_L_02")
    assert r.returncode == 0, r.stderr
    assert "A_WALK_L_02: keyframed, rig 0" in r.stdout
    out = tmp_path / "walk.json"
    assert motn("dump", real_path, "A_WALK_L_02", "-o", out).returncode == 0
    doc = json.loads(out.read_text())
    seq = doc["records"][doc["sequences"][0]["record"]]
    tracks = seq["tracks"]
    for t in tracks:
        keys = t["keyframes"]
        assert keys[0]["frame"] == 0 and keys[-1]["frame"] == seq["frame_count"] - 1
        assert all(len(k["words"]) == k["flags"] for k in keys)
    dashgl = json.loads(motn("dump", real_path, "A_WALK_L_02", "--dashgl").stdout)
    assert len(dashgl["A_WALK_L_02"]) == len(tracks)
    r = motn("sample", real_path, "A_WALK_L_02", "--csv")
    assert r.returncode == 0
    assert len(r.stdout.splitlines()) == 1 + seq["frame_count"]


# ------------------------------------------------------------------------- damaged files, other commands

def test_list_and_info_warn_on_damaged_sequences(damaged):
    r = motn("list", damaged, "--no-header")
    assert r.returncode == 1
    rows = [line.split() for line in r.stdout.splitlines()]
    assert [row[1] for row in rows] == ["WALK", "BAD"]
    assert rows[0][5] == "2" and rows[1][5] == "error"
    assert r.stderr.startswith("motn: warning: ") and "BAD" in r.stderr
    r = motn("info", damaged)
    assert r.returncode == 1 and "entries         2" in r.stdout
    assert "tracks          2 (5 keys) in the readable records" in r.stdout
    assert "damaged         1 sequence (warnings below)" in r.stdout
    assert "check_block3_end" in r.stderr


def test_single_sequence_commands_on_a_damaged_sequence(damaged, tmp_path):
    assert_one_line_error(motn("sample", damaged, "BAD"), "BAD", "check_block3_end")
    assert motn("sample", damaged, "WALK").returncode == 0
    r = motn("info", damaged, "BAD")
    assert r.returncode == 1 and "check_block3_end" in r.stderr


def test_dump_indent_is_the_same_document(small):
    compact = motn("dump", small).stdout
    pretty = motn("dump", small, "--indent", "2").stdout
    assert compact.count("\n") == 1 and pretty.count("\n") > 10
    assert json.loads(pretty) == json.loads(compact)
    # each keyframe stays on one line
    assert any(line.strip().startswith('{"frame": 4, "flags": 2,') for line in pretty.splitlines())


def test_dump_json_fields_are_documented(small):
    """Every field `motn dump` writes appears in docs/DUMP-JSON.md's tables."""
    doc_text = (ROOT / "docs" / "DUMP-JSON.md").read_text()
    documented = {line.split("`")[1] for line in doc_text.splitlines() if line.startswith("| `")}
    doc = json.loads(motn("dump", small).stdout)
    rec = doc["records"][0]
    written = (set(doc) | set(doc["source"]) | set(doc["units"]) | set(doc["file"])
               | set(doc["sequences"][0]) | set(doc["extra_blocks"][0]) | set(rec)
               | set(rec["tracks"][0]) | set(rec["tracks"][0]["keyframes"][0]) | {"error", "raw"})
    assert written <= documented, written - documented


def test_export_api_in_process(small):
    from motn_kaitai import load
    from motn_kaitai.export import dump_dict
    f = load(small)
    doc = dump_dict(f, names=["IDLE"])
    assert [s["name"] for s in doc["sequences"]] == ["IDLE"]
    assert doc["records"][doc["sequences"][0]["record"]]["tracks"][0]["bone_id"] == 5
    assert list(dump_dict(f, names=[2, "WALK"], dashgl=True)) == ["IDLE", "WALK"]
    with pytest.raises(KeyError, match="WALK"):
        dump_dict(f, names=["WALKK"])


def test_dump_sampled_and_prop_records_of_the_sample():
    from motn_kaitai import load, sample_path
    f = load(sample_path())
    wanted = [s.name for s in f.sequences if s.kind in ("sampled", "prop")]
    assert {f[n].kind for n in wanted} == {"sampled", "prop"}
    doc = json.loads(motn("dump", *wanted).stdout)
    for entry in doc["sequences"]:
        model = f[entry["name"]]
        seq = doc["records"][entry["record"]]
        assert bytes.fromhex(seq["raw"]) == bytes(model.record.raw)  # what pack reads
        view = seq[seq["kind"]]
        assert view["kind"] == seq["kind"] and view["frame_count"] == seq["frame_count"]
        fc = seq["frame_count"]
        seq["tracks"] = seq["frame_tracks"]
        assert len(seq["tracks"]) == len(model.tracks) > 0
        for t, row in zip(seq["tracks"], model.sample()):
            assert [k["frame"] for k in t["keyframes"]][:fc] == list(range(fc))
            assert all(k["flags"] == 1 and len(k["words"]) == 1 and k["slope_in"] == 0
                       for k in t["keyframes"])
            assert [k["value"] for k in t["keyframes"]][:fc] == pytest.approx(row.tolist())
        if seq["kind"] == "sampled":
            assert {t["encoding"] for t in seq["tracks"]} == {"binary16", "angle16"}
        else:
            assert all(t["bone_id"] is None and isinstance(t["node_index"], int)
                       for t in seq["tracks"])
    events = [b["events"] for b in doc["extra_blocks"]]
    assert all(isinstance(e, list) for e in events)


# ------------------------------------------------------------------------- the README's tour is real output

REAL_IN_README = "../shared/corpus/motion.bin"


def _readme_sessions() -> list[tuple[str, str]]:
    """(command, expected output) for each ``$ motn ...`` in the README's console blocks."""
    text = (ROOT / "README.md").read_text()
    sessions = []
    for block in text.split("```console\n")[1:]:
        body = block.split("```", 1)[0]
        for chunk in ("\n" + body).split("\n$ ")[1:]:
            command, _, output = chunk.partition("\n")
            sessions.append((command, output.rstrip("\n")))
    return sessions


def test_readme_tour_has_sessions():
    commands = [c for c, _ in _readme_sessions()]
    assert len(commands) >= 6
    assert {c.split()[1] for c in commands} >= {"info", "list", "dump", "sample"}


@pytest.fixture(scope="module")
def tour_dir(tmp_path_factory) -> Path:
    """One directory for the whole tour, as tools/readme-tour runs it: a command may read
    what an earlier one wrote (`motn pack sample.json` after `motn dump -o sample.json`)."""
    return tmp_path_factory.mktemp("tour")


@pytest.mark.parametrize("command,expected", _readme_sessions(),
                         ids=[c for c, _ in _readme_sessions()])
def test_readme_tour_output_is_current(command, expected, tour_dir, request):
    """Each command pasted in the README prints what the README shows (in README order)."""
    tmp_path = tour_dir
    args, _, pipe = command.partition(" | ")
    words = args.split()
    assert words[0] == "motn"
    words = [w.strip("'") for w in words[1:]]
    real = None
    if REAL_IN_README in words:
        real = str(request.getfixturevalue("real_path"))
        words = [real if w == REAL_IN_README else w for w in words]
    if words[0] == "plot":
        pytest.importorskip("matplotlib")
    full_env = {**os.environ, "PYTHONPATH": str(ROOT)}
    full_env.pop("MOTN_PROGRESS", None)
    r = subprocess.run([sys.executable, "-m", "motn_kaitai", *words], cwd=tmp_path, env=full_env,
                       stdin=subprocess.DEVNULL,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    out = r.stdout + r.stderr
    if pipe:
        head, n = pipe.split()
        assert head == "head"
        out = "\n".join(out.splitlines()[:int(n.lstrip("-"))])
    if real:
        out = out.replace(real, REAL_IN_README)
    assert out.rstrip("\n") == expected, "README.md is stale: run tools/readme-tour"


def test_stdin_input_and_non_regular_files(small):
    full_env = {**os.environ, "PYTHONPATH": str(ROOT)}
    with open(small, "rb") as fh:
        r = subprocess.run([sys.executable, "-m", "motn_kaitai", "list", "-", "--no-header"],
                           cwd=ROOT, env=full_env, stdin=fh, capture_output=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert [line.split()[1] for line in r.stdout.decode().splitlines()] == \
        ["WALK", "WALK_ALIAS", "IDLE"]
    # a device is refused before anything is read from it
    assert_one_line_error(motn("list", "/dev/zero"), "not a regular file")


def test_damaged_entry_sharing_a_good_record(tmp_path):
    """An entry whose name pointer is broken is damaged on its own, even though its
    record (shared with a good entry) decodes."""
    data = bytearray(motn_file([("WALK", 0), ("WALK_ALIAS", 0), ("IDLE", 1)],
                               [walk_record(), idle_record()]))
    ofs_names = struct.unpack_from("<I", data, 4)[0]
    struct.pack_into("<I", data, ofs_names + 4, len(data) + 100)  # entry 1's name pointer
    path = tmp_path / "badname.motn"
    path.write_bytes(bytes(data))
    r = motn("dump", path)
    assert r.returncode == 1
    doc = json.loads(r.stdout)
    seqs = doc["sequences"]
    assert "error" not in seqs[0] and "error" not in seqs[2]
    assert "name pointer" in seqs[1]["error"]
    assert seqs[1]["record"] == seqs[0]["record"]  # the record itself is sound
    assert "tracks" in doc["records"][seqs[1]["record"]]
    assert "name pointer" in r.stderr
    r = motn("list", path, "--no-header")
    assert r.returncode == 1
    assert [line.split()[5] for line in r.stdout.splitlines()] == ["2", "error", "1"]


def test_sample_and_plot_draw_sampled_and_prop_records(tmp_path):
    from motn_kaitai import load, sample_path
    f = load(sample_path())
    sampled = next(s for s in f.sequences if s.kind == "sampled")
    r = motn("sample", sampled.name, "--csv")
    assert r.returncode == 0, r.stderr
    rows = list(csv.reader(io.StringIO(r.stdout)))
    assert len(rows) == 1 + sampled.frame_count and len(rows[0]) == 1 + len(sampled.tracks)
    assert float(rows[1][2]) == pytest.approx(sampled.sample()[1, 0], abs=1e-5)  # root py, metres
    prop = next(s for s in f.sequences if s.kind == "prop")
    header = next(csv.reader(io.StringIO(motn("sample", prop.name, "--csv").stdout)))
    assert header[1].startswith("node0.pos.x")
    pytest.importorskip("matplotlib")
    for seq in (sampled, prop):
        out = tmp_path / f"{seq.name}.png"
        r = motn("plot", seq.name, "-o", out)
        assert r.returncode == 0, r.stderr
        assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    out = tmp_path / "x.png"
    empty = next(s.name for s in f.sequences if s.kind == "keyframed" and not s.tracks)
    assert_one_line_error(motn("plot", empty, "-o", out), "no tracks to plot")
    assert not out.exists()


def test_readme_python_api_runs(tmp_path):
    text = (ROOT / "README.md").read_text()
    code = text.split("## The Python API in ten lines", 1)[1].split("```python\n", 1)[1]
    code = code.split("```", 1)[0]
    assert len([line for line in code.splitlines() if line.strip()]) <= 10
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                       env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120)
    assert r.returncode == 0, r.stderr
    from motn_kaitai import sample_path
    assert (tmp_path / "copy.motn").read_bytes() == Path(sample_path()).read_bytes()
    assert "rot" in r.stdout or "pos" in r.stdout


def test_json_dump_failing_midway_leaves_existing_output_intact(small, tmp_path, monkeypatch):
    """The compact JSON is written record by record through the temporary file too."""
    from motn_kaitai import cli as cli_module, export
    real = export.json_chunks

    def fails_after_the_head(doc):
        chunks = real(doc)
        yield next(chunks)
        raise RuntimeError("boom")
    monkeypatch.setattr(export, "json_chunks", fails_after_the_head)
    out = tmp_path / "keep.json"
    out.write_text("old")
    assert cli_module.main(["dump", str(small), "-o", str(out)]) == 2
    assert out.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["keep.json"]
    monkeypatch.setattr(export, "json_chunks", real)
    assert cli_module.main(["dump", str(small), "-o", str(out)]) == 0
    assert out.read_bytes() == motn("dump", small).stdout.encode()
