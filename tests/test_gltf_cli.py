"""`motn export` and `motn schema --rig` as a user runs them (docs/EXPORT.md, docs/CLI.md):
good exports, and bad input (unknown SEQ, damaged records, bad rig files) as one line,
exit 2 and no output file."""
from __future__ import annotations

import json

import pytest

from cli_files import assert_one_line_error, motn
from gltf_files import RIG_FILE, read_gltf


def test_export_one_sequence_flat(real_path, tmp_path):
    out = tmp_path / "walk.glb"
    r = motn("export", real_path, "A_WALK_L_02", "-o", out)
    assert r.returncode == 0, r.stderr
    assert r.stderr.strip() == f"wrote {out} (1 animation, glb, flat)"
    doc, buffer = read_gltf(out)
    assert [a["name"] for a in doc["animations"]] == ["A_WALK_L_02"]
    assert doc["asset"]["extras"]["motn_export"] == "flat"


def test_export_with_the_bundled_rig_notes_unreachable_targets(real_path, tmp_path):
    out = tmp_path / "rig.gltf"
    r = motn("export", real_path, "A_WALK_L_02", "YKI_AKI_DAMEGE_HAN_TOP_K", "--rig", "human", "-o", out)
    assert r.returncode == 0, r.stderr
    notes = [line for line in r.stderr.splitlines() if line.startswith("motn: note: ")]
    assert notes and all("YKI_AKI_DAMEGE_HAN_TOP_K: IK target" in n for n in notes)
    doc, _ = read_gltf(out)
    assert doc["asset"]["extras"]["motn_export"] == "rig"
    assert len(doc["skins"][0]["joints"]) == len(json.loads(RIG_FILE.read_text())["bones"])


def test_format_from_the_suffix_or_refused(tmp_path):
    r = motn("export", "GEN_CODES", "-o", tmp_path / "codes.bin")
    assert_one_line_error(r, "--format gltf or glb")
    assert not (tmp_path / "codes.bin").exists()
    r = motn("export", "GEN_CODES", "-o", tmp_path / "codes.gltf")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "codes.gltf").read_bytes()[:1] == b"{"


def test_unknown_sequence(tmp_path):
    out = tmp_path / "x.glb"
    r = motn("export", "NO_SUCH_SEQ", "-o", out)
    assert_one_line_error(r, "NO_SUCH_SEQ")
    assert not out.exists()


def test_damaged_sequence_alone_is_refused(damaged, tmp_path):
    out = tmp_path / "x.glb"
    r = motn("export", damaged, "BAD", "-o", out)
    assert_one_line_error(r, "nothing to export: sequence 'BAD', field ", "offset 0x")
    assert not out.exists()


def test_damaged_sequence_is_left_out_with_a_warning(damaged, tmp_path):
    out = tmp_path / "x.glb"
    r = motn("export", damaged, "-o", out)
    assert r.returncode == 1, r.stderr
    assert "motn: warning: " in r.stderr and "'BAD'" in r.stderr
    doc, _ = read_gltf(out)
    assert [a["name"] for a in doc["animations"]] == ["WALK"]


def bad_rig(tmp_path, edit):
    rig = json.loads(RIG_FILE.read_text())
    edit(rig)
    path = tmp_path / "rig.json"
    path.write_text(json.dumps(rig))
    return path


@pytest.mark.parametrize("edit, needle", [
    (lambda r: r["bones"]["1"].update(parent=9), "bones.1.parent: the parents form a cycle"),
    (lambda r: r["bones"].pop("21"), "bones.21: missing; A_WALK_L_02 animates bone 21"),
    (lambda r: r["bones"]["0"]["translation"].__setitem__(2, float("nan")), "bones.0.translation[2]: nan is not a finite number"),
])
def test_bad_rig_is_one_line_and_no_file(real_path, tmp_path, edit, needle):
    rig = bad_rig(tmp_path, edit)
    out = tmp_path / "x.glb"
    out.write_bytes(b"old")
    r = motn("export", real_path, "A_WALK_L_02", "--rig", rig, "-o", out)
    assert_one_line_error(r, needle)
    assert out.read_bytes() == b"old"  # an earlier file stays as it was


def test_rig_for_other_rigs_leaves_them_out_with_a_note(tmp_path):
    out = tmp_path / "sample.glb"
    r = motn("export", "--rig", "human", "-o", out)  # the bundled sample: several rigs and a prop
    assert r.returncode in (0, 1), r.stderr
    assert "left out: not for the rig human (made for MOTN rigs 0, 1, 2, 3, 6, 8, 10, 12, 13)" in r.stderr
    doc, _ = read_gltf(out)
    assert doc["animations"]


def test_schema_rig():
    r = motn("schema", "--rig")
    assert r.returncode == 0
    schema = json.loads(r.stdout)
    assert schema["$id"].startswith("urn:motn-kaitai:rig-schema:")
    assert schema["properties"]["format"] == {"const": "motn-rig"}


def test_a_sequence_without_tracks_alone_is_refused(tmp_path):
    out = tmp_path / "x.glb"
    r = motn("export", "GEN_NO_TRACKS", "-o", out)
    assert_one_line_error(r, "nothing to export: GEN_NO_TRACKS: it has no tracks")
    assert not out.exists()
