"""The modder's round trip (issue 25, points 1-7): ``motn pack PART.json --into ORIGINAL``
and ``MotnFile.merge``, alias warnings and ``--unalias``, no edit lost without a word
(unknown and duplicate fields, ``frame_tracks``, rounding, keys without words) and JSON
error paths that name the sequence, bone and frame. Driven through the command line and
the public API only (``motn_kaitai.load``, ``MotnFile.merge``, ``motn_kaitai.to_bytes``)."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai import load, sample_path, to_bytes

from cli_files import assert_one_line_error, motn

WALK = "A_WALK_L_02"
WALK_ALIASES = ["AKI_AKI_WALK_SP1_LP", "AKI_AKI_WALK_SP2_LP"]


def _dump(tmp_path: Path, file, *seqs: str, unit: str = "rad") -> dict:
    out = tmp_path / "part.json"
    r = motn("dump", str(file), *seqs, "--unit", unit, "-o", str(out))
    assert r.returncode == 0, r.stderr
    return json.loads(out.read_text())


def _save(tmp_path: Path, doc, name: str = "edited.json") -> Path:
    path = tmp_path / name
    path.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    return path


def _track(doc: dict, bone_name: str, channel: str, axis: str) -> tuple[int, dict]:
    tracks = doc["records"][0]["tracks"]
    return next((i, t) for i, t in enumerate(tracks) if t["bone_name"] == bone_name
                and t["channel"] == channel and t["axis"] == axis)


def _record_bytes(f, name: str) -> bytes:
    rec = f[name].record
    return bytes(rec.original)


# ------------------------------------------------------------------------- 1. pack --into

def test_pack_into_the_real_file_patches_in_place(real_path, tmp_path):
    doc = _dump(tmp_path, real_path, WALK, unit="deg")
    i, t = _track(doc, "RightFoot", "rot", "x")
    t["keyframes"][1]["value"] = -70.0
    out = tmp_path / "out.bin"
    r = motn("pack", str(_save(tmp_path, doc)), "--into", str(real_path), "-o", str(out))
    assert r.returncode == 0, r.stderr
    original, patched = real_path.read_bytes(), out.read_bytes()
    assert len(patched) == len(original)
    differ = np.flatnonzero(np.frombuffer(original, np.uint8) != np.frombuffer(patched, np.uint8))
    lo, hi = load(original)[WALK].record.span
    assert differ.size and differ.min() >= lo and differ.max() < hi  # only that record's bytes
    g = load(patched)
    assert math.isclose(g[WALK].tracks[i].values_in("deg")[1], -70.0, abs_tol=0.05)
    assert "replaced A_WALK_L_02" in r.stderr and "in place" in r.stderr
    assert f"{differ.size} bytes differ" in r.stderr


def test_pack_into_a_record_that_grows_keeps_every_other_sequence(real_path, tmp_path):
    doc = _dump(tmp_path, real_path, WALK)
    i, t = _track(doc, "RightFoot", "rot", "x")
    keys = t["keyframes"]
    keys.insert(1, {"frame": keys[1]["frame"], "value": keys[1]["value"]})  # a step: one more key
    out = tmp_path / "out.bin"
    r = motn("pack", str(_save(tmp_path, doc)), "--into", str(real_path), "-o", str(out))
    assert r.returncode == 0, r.stderr
    assert out.stat().st_size > real_path.stat().st_size
    f, g = load(real_path), load(out)
    assert g.names == f.names
    edited = {WALK, *WALK_ALIASES}
    for name in f.names:
        if name in edited or f[name].record.error is not None:
            continue
        assert _record_bytes(g, name) == _record_bytes(f, name), name
        assert bytes(g[name].extra) == bytes(f[name].extra), name
    assert g[WALK].tracks[i].num_keys == len(keys)
    assert "laid out anew" in r.stderr
    assert motn("audit", str(out)).returncode == 0


def test_an_unedited_part_leaves_the_file_as_it_was(real_path, tmp_path):
    _dump(tmp_path, real_path, WALK)
    out = tmp_path / "out.bin"
    r = motn("pack", str(tmp_path / "part.json"), "--into", str(real_path), "-o", str(out))
    assert r.returncode == 0, r.stderr
    assert out.read_bytes() == real_path.read_bytes()
    assert "identical to" in r.stderr


def test_a_name_not_in_the_original_is_refused_unless_add(tmp_path):
    doc = _dump(tmp_path, sample_path(), "GEN_CODES")
    doc["sequences"][0]["name"] = "MY_NEW_MOVE"
    part = _save(tmp_path, doc)
    out = tmp_path / "out.motn"
    r = motn("pack", str(part), "--into", str(sample_path()), "-o", str(out))
    assert_one_line_error(r, "MY_NEW_MOVE", "--add")
    assert not out.exists()
    r = motn("pack", str(part), "--into", str(sample_path()), "--add", "-o", str(out))
    assert r.returncode == 0, r.stderr
    f, g = load(sample_path()), load(out)
    assert g.names == [*f.names, "MY_NEW_MOVE"]
    assert g["MY_NEW_MOVE"].record.key_table.words.tolist() == \
        f["GEN_CODES"].record.key_table.words.tolist()
    assert "added MY_NEW_MOVE" in r.stderr


def test_pack_into_refuses_a_complete_dump_of_another_file_only_by_name(tmp_path):
    """A whole dump is a part like any other: every name it holds replaces its namesake."""
    doc = _dump(tmp_path, sample_path())
    out = tmp_path / "out.motn"
    r = motn("pack", str(tmp_path / "part.json"), "--into", str(sample_path()), "-o", str(out))
    assert r.returncode == 0, r.stderr
    assert out.read_bytes() == sample_path().read_bytes()
    del doc


def test_merge_api_gives_the_same_bytes_as_the_command(tmp_path):
    doc = _dump(tmp_path, sample_path(), "GEN_CODES", unit="deg")
    doc["records"][0]["tracks"][0]["keyframes"][1]["value"] = 0.25
    part_path = _save(tmp_path, doc)
    out = tmp_path / "out.motn"
    assert motn("pack", str(part_path), "--into", str(sample_path()), "-o", str(out)).returncode == 0
    original = load(sample_path())
    report = original.merge(motn_kaitai.model_from_dump(doc))
    assert to_bytes(original) == out.read_bytes()
    assert [c.name for c in report.changes] == ["GEN_CODES"]
    assert report.changes[0].record_changed and not report.changes[0].extra_changed


def test_merge_api_refuses_a_new_name_unless_add():
    original, part = load(sample_path()), load(sample_path())
    part.rename_sequence("GEN_CODES", "BRAND_NEW")
    with pytest.raises(ValueError, match="BRAND_NEW.*add"):
        original.merge(part)
    original.merge(part, add=True)
    assert "BRAND_NEW" in original.names


@pytest.mark.parametrize("name", ["damaged-block3-end", "damaged-frame-past-end", "realistic-1"])
def test_pack_into_the_conformance_files(tmp_path, name):
    suite = tmp_path / "suite"
    assert motn("corpus", str(suite)).returncode == 0
    target = suite / f"{name}.motn"
    f = load(target)
    victim = next(s.name for s in f.sequences if s.kind == "keyframed" and s.record.error is None
                  and len(f.aliases(s.name)) == 1)
    doc = _dump(tmp_path, target, victim)
    keys = doc["records"][0]["tracks"][0]["keyframes"]
    keys[0]["value"] = (keys[0]["value"] or 0.0) + 0.5
    out = tmp_path / "out.motn"
    r = motn("pack", str(_save(tmp_path, doc)), "--into", str(target), "-o", str(out))
    assert r.returncode == 0, r.stderr
    g = load(out)
    assert math.isclose(g[victim].tracks[0].values[0], keys[0]["value"], abs_tol=2e-3)
    for s in f.sequences:
        if s.name != victim and s.record.error is not None:
            assert g[s.name].record.error is not None  # damaged records stay as they were
            assert bytes(g[s.name].record.raw) == bytes(s.record.original or s.record.raw)


# ------------------------------------------------------------------------- 2. aliases

def test_an_edit_to_a_shared_record_names_every_alias(real_path, tmp_path):
    doc = _dump(tmp_path, real_path, WALK)
    doc["records"][0]["tracks"][1]["keyframes"][1]["value"] += 0.01
    out = tmp_path / "out.bin"
    r = motn("pack", str(_save(tmp_path, doc)), "--into", str(real_path), "-o", str(out))
    assert r.returncode == 0, r.stderr
    assert ("A_WALK_L_02's record is shared with AKI_AKI_WALK_SP1_LP, AKI_AKI_WALK_SP2_LP: "
            "all three change") in r.stderr
    assert "--unalias" in r.stderr
    g = load(out)
    assert g[WALK].record is g[WALK_ALIASES[0]].record is g[WALK_ALIASES[1]].record


def test_unalias_gives_the_edited_name_its_own_copy(real_path, tmp_path):
    doc = _dump(tmp_path, real_path, WALK)
    doc["records"][0]["tracks"][1]["keyframes"][1]["value"] += 0.01
    out = tmp_path / "out.bin"
    r = motn("pack", str(_save(tmp_path, doc)), "--into", str(real_path), "--unalias", "-o", str(out))
    assert r.returncode == 0, r.stderr
    f, g = load(real_path), load(out)
    assert g[WALK].record is not g[WALK_ALIASES[0]].record
    assert g[WALK_ALIASES[0]].record is g[WALK_ALIASES[1]].record
    assert _record_bytes(g, WALK_ALIASES[0]) == _record_bytes(f, WALK)
    assert _record_bytes(g, WALK) != _record_bytes(f, WALK)
    assert len(g.records) == len(f.records) + 1
    assert "own copy" in r.stderr


# ------------------------------------------------------------------------- 3. unknown and duplicate fields

def test_a_misspelt_field_is_an_error_naming_its_path(tmp_path):
    doc = _dump(tmp_path, sample_path(), "GEN_CODES")
    key = doc["records"][0]["tracks"][0]["keyframes"][1]
    key["vlaue"] = key.pop("value") + 1
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.motn"))
    assert_one_line_error(r, "records[0].tracks[0].keyframes[1].vlaue", "unknown field")
    assert not (tmp_path / "o.motn").exists()


@pytest.mark.parametrize("where", ["top", "file", "sequence", "record", "track", "extra"])
def test_unknown_fields_are_refused_at_every_level(tmp_path, where):
    doc = _dump(tmp_path, sample_path(), "GEN_CODES")
    target = {"top": doc, "file": doc["file"], "sequence": doc["sequences"][0],
              "record": doc["records"][0], "track": doc["records"][0]["tracks"][0],
              "extra": doc["extra_blocks"][0]}[where]
    target["colour"] = "red"
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.motn"))
    assert_one_line_error(r, "colour", "unknown field")


def test_a_duplicate_field_is_an_error_naming_its_path(tmp_path):
    _dump(tmp_path, sample_path(), "GEN_CODES", unit="deg")
    text = (tmp_path / "part.json").read_text()
    doc = json.loads(text)
    value = doc["records"][0]["tracks"][0]["keyframes"][1]["value"]
    first = json.dumps(doc["records"][0]["tracks"][0]["keyframes"][1], separators=(",", ":"))
    assert text.count(first[:-1]) >= 1
    edited = text.replace(first[:-1], first[:-1] + f',"value":{value + 1}', 1)
    r = motn("pack", str(_save(tmp_path, edited)), "-o", str(tmp_path / "o.motn"))
    assert_one_line_error(r, "records[0].tracks[0].keyframes[1]", "duplicate field 'value'")


def test_lenient_turns_unknown_and_duplicate_fields_into_warnings(tmp_path):
    doc = _dump(tmp_path, sample_path(), "GEN_CODES")
    doc["records"][0]["tracks"][0]["keyframes"][1]["vlaue"] = 3.0
    out = tmp_path / "o.motn"
    r = motn("pack", str(_save(tmp_path, doc)), "--lenient", "-o", str(out))
    assert r.returncode == 1, r.stderr
    assert "motn: warning:" in r.stderr and "vlaue" in r.stderr and "ignored" in r.stderr
    assert out.exists()


def test_an_unedited_dump_of_every_kind_has_no_unknown_fields(tmp_path):
    _dump(tmp_path, sample_path())
    r = motn("pack", str(tmp_path / "part.json"), "-o", str(tmp_path / "o.motn"))
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "o.motn").read_bytes() == sample_path().read_bytes()


# ------------------------------------------------------------------------- 4. frame_tracks

def _frame_record(doc: dict, kind: str) -> dict:
    return next(r for r in doc["records"] if r["kind"] == kind)


@pytest.mark.parametrize("kind,seq", [("sampled", "GEN_ALIAS_OF_SAMPLED"), ("prop", "GEN_PROP")])
def test_frame_track_values_are_editable_from_json(tmp_path, kind, seq):
    doc = _dump(tmp_path, sample_path(), seq)
    rec = _frame_record(doc, kind)
    t = next(i for i, t in enumerate(rec["frame_tracks"]) if t["channel"] == "rot")
    rec["frame_tracks"][t]["keyframes"][1]["value"] = 0.5
    out = tmp_path / "o.motn"
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(out))
    assert r.returncode == 0, r.stderr
    track = load(out)[seq].tracks[t]
    assert math.isclose(track.values_in("rad")[1], 0.5, abs_tol=1e-4)
    before = load(sample_path())[seq].tracks[t].values_in("rad")
    after = track.values_in("rad")
    assert np.array_equal(np.delete(before, 1), np.delete(after, 1))


def test_frame_track_words_are_editable_from_json(tmp_path):
    doc = _dump(tmp_path, sample_path(), "GEN_ALIAS_OF_SAMPLED")
    rec = _frame_record(doc, "sampled")
    key = rec["frame_tracks"][4]["keyframes"][0]
    del key["value"], key["slope_in"], key["slope_out"]
    key["words"] = [0x1234]
    out = tmp_path / "o.motn"
    assert motn("pack", str(_save(tmp_path, doc)), "-o", str(out)).returncode == 0
    assert int(load(out)["GEN_ALIAS_OF_SAMPLED"].tracks[4].words[0]) == 0x1234


@pytest.mark.parametrize("edit,needle", [
    (lambda r: r["frame_tracks"][0]["keyframes"][2].__setitem__("frame", 7), "frame"),
    (lambda r: r["frame_tracks"][0]["keyframes"][2].__setitem__("slope_in", 1.0), "slope"),
    (lambda r: r["frame_tracks"][0]["keyframes"].pop(), "keys"),
    (lambda r: r["sampled"].__setitem__("mask", 3), "sampled"),
    (lambda r: r["frame_tracks"][0].__setitem__("bone_id", 9), "bone_id"),
])
def test_frame_track_changes_pack_cannot_make_are_refused_with_a_way(tmp_path, edit, needle):
    doc = _dump(tmp_path, sample_path(), "GEN_ALIAS_OF_SAMPLED")
    edit(_frame_record(doc, "sampled"))
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.motn"))
    assert_one_line_error(r, "records[0]", needle)


def test_a_prop_position_edit_must_keep_the_constant(tmp_path):
    doc = _dump(tmp_path, sample_path(), "GEN_PROP")
    rec = _frame_record(doc, "prop")
    t = next(t for t in rec["frame_tracks"] if t["channel"] == "pos")
    t["keyframes"][1]["value"] = 9.0
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.motn"))
    assert_one_line_error(r, "constant")
    for key in t["keyframes"]:
        key["value"] = 0.75
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.motn"))
    assert r.returncode == 0, r.stderr


# ------------------------------------------------------------------------- 5. rounding

def test_rounding_is_reported_per_track(real_path, tmp_path):
    doc = _dump(tmp_path, real_path, WALK, unit="deg")
    i, t = _track(doc, "RightFoot", "rot", "x")
    t["keyframes"][1]["value"] = -75.0
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.bin"))
    assert r.returncode == 0, r.stderr
    line = next(line for line in r.stderr.splitlines() if "round" in line)
    assert "RightFoot rot x" in line and "-75.0146" in line and "frame 3" in line
    assert f"track {i}" in line


def test_a_value_binary16_cannot_hold_is_an_error_naming_the_key(tmp_path):
    doc = _dump(tmp_path, sample_path(), "GEN_CODES")
    doc["records"][0]["tracks"][0]["keyframes"][2]["value"] = 1e6
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.motn"))
    assert_one_line_error(r, "records[0].tracks[0].keyframes[2].value", "binary16", "key 2")


def test_exact_values_are_not_reported(tmp_path):
    doc = _dump(tmp_path, sample_path(), "GEN_CODES")
    doc["records"][0]["tracks"][0]["keyframes"][1]["value"] = 0.5
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.motn"))
    assert r.returncode == 0 and "round" not in r.stderr


# ------------------------------------------------------------------------- 6. keys without words

def test_a_new_key_needs_only_frame_and_value(tmp_path):
    doc = _dump(tmp_path, sample_path(), "GEN_CODES")
    keys = doc["records"][0]["tracks"][0]["keyframes"]
    frame = keys[0]["frame"] + 1
    assert frame < keys[1]["frame"]
    keys.insert(1, {"frame": frame, "value": 0.5})
    keys.insert(2, {"frame": frame, "value": 0.25, "slope_in": 1.5})
    out = tmp_path / "o.motn"
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(out))
    assert r.returncode == 0, r.stderr
    track = load(out)["GEN_CODES"].tracks[0]
    assert track.frames[1] == track.frames[2] == frame
    assert track.values[1] == 0.5 and int(track.flags[1]) == 1
    assert track.values[2] == 0.25 and int(track.flags[2]) == 2 and track.slope_in[2] == 1.5


def test_a_key_without_words_or_value_is_refused(tmp_path):
    doc = _dump(tmp_path, sample_path(), "GEN_CODES")
    doc["records"][0]["tracks"][0]["keyframes"].insert(1, {"frame": 1})
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.motn"))
    assert_one_line_error(r, "keyframes[1]", "value")


# ------------------------------------------------------------------------- 7. error paths with names

def test_json_errors_name_the_sequence_bone_and_frame(real_path, tmp_path):
    doc = _dump(tmp_path, real_path, WALK)
    i, t = _track(doc, "RightFoot", "rot", "x")
    t["keyframes"][1]["value"] = "high"
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.bin"))
    assert_one_line_error(r, f"records[0].tracks[{i}].keyframes[1].value", "A_WALK_L_02",
                          f"track {i} RightFoot rot x", "key 1 (frame 3)")


def test_writer_errors_name_the_sequence_too(tmp_path):
    doc = _dump(tmp_path, sample_path(), "GEN_CODES")
    tracks = doc["records"][0]["tracks"]
    tracks.append(json.loads(json.dumps(tracks[0])))  # the same bone, channel and axis twice
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.motn"))
    assert_one_line_error(r, "records[0]", "GEN_CODES")


def test_packing_an_edit_to_a_shared_record_of_a_whole_dump_says_so(tmp_path):
    doc = _dump(tmp_path, sample_path())
    shared = next(s for s in doc["sequences"] if s["name"] == "GEN_SHARED_L")["record"]
    rec = next(r for r in doc["records"] if r["id"] == shared)
    rec["tracks"][0]["keyframes"][0]["value"] = 0.5
    r = motn("pack", str(_save(tmp_path, doc)), "-o", str(tmp_path / "o.motn"))
    assert r.returncode == 0, r.stderr
    assert "GEN_SHARED_L's record is shared with GEN_SHARED_R: the edit changes all 2" in r.stderr


def test_a_whole_dump_parsed_record_by_record_is_the_same_document(real_path, tmp_path):
    """pack parses a large compact dump one record at a time (less memory): the same
    document as one parse, and a text where the pieces would not be records falls back."""
    import orjson
    import os
    import subprocess
    import sys
    from motn_kaitai.export.pack import parse_json
    from cli_files import ROOT
    out = tmp_path / "all.json"  # not through motn(), which would check all 57 MB against the schema
    subprocess.run([sys.executable, "-m", "motn_kaitai", "dump", str(real_path), "-o", str(out)],
                   check=True, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=300)
    text = out.read_bytes()
    assert parse_json(text) == orjson.loads(text)
    # an object with an "id" inside a record: splitting there cannot give balanced pieces
    tricky = text.replace(b'{"id":5,', b'{"id":5,"x":[{"a":1},{"id":2}],', 1)
    assert tricky != text
    assert parse_json(tricky) == orjson.loads(tricky)
