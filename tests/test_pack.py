"""`motn dump` -> `motn pack`: the version-2 dump layout, its JSON Schema, packing back to
bytes (byte-identical when unedited), the editing rules and the errors for bad dumps."""
from __future__ import annotations

import copy
import json
import os
import subprocess
import sys
from pathlib import Path

import jsonschema
import numpy as np
import pytest

from motn_kaitai import export, generate, load, sample_path, writer
from motn_kaitai.export import pack
from motn_kaitai.export.pack import DumpError
from motn_kaitai.export.schema import dump_schema

from dump_check import validate

ROOT = Path(__file__).resolve().parent.parent


def motn(*args, stdin: bytes | None = None) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    env.pop("MOTN_PROGRESS", None)
    return subprocess.run([sys.executable, "-m", "motn_kaitai", *map(str, args)], cwd=ROOT,
                          env=env, input=stdin, capture_output=True, timeout=300)


def one_line_error(r: subprocess.CompletedProcess, *needles: str) -> str:
    err = r.stderr.decode()
    assert r.returncode == 2, err
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("motn: error: "), err
    for needle in needles:
        assert needle in lines[0], lines[0]
    return lines[0]


def dump(model, **kw) -> dict:
    return export.dump_dict(model, **kw)


def first_keyframed(doc: dict) -> int:
    """Index in doc["records"] of the first keyframed record with a track of 3+ keys."""
    return next(k for k, r in enumerate(doc["records"]) if r.get("tracks")
                and len(r["tracks"][0]["keyframes"]) >= 3)


# ------------------------------------------------------------------------- the schema

def test_schema_is_draft_2020_12_and_motn_schema_prints_it(tmp_path):
    schema = dump_schema()
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(schema)
    r = motn("schema")
    assert r.returncode == 0 and json.loads(r.stdout) == schema
    out = tmp_path / "s.json"
    assert motn("schema", "-o", out).returncode == 0 and json.loads(out.read_text()) == schema


def test_schema_rejects_what_pack_rejects():
    doc = dump(load(sample_path()))
    validate(doc)
    k = first_keyframed(doc)
    for breaking in (lambda d: d.pop("records"),
                     lambda d: d["records"][k]["tracks"][0]["keyframes"][0].update(frame="0"),
                     lambda d: d["records"][k].update(kind="curve"),
                     lambda d: d.update(dump_format_version=1)):
        bad = copy.deepcopy(doc)
        breaking(bad)
        with pytest.raises(jsonschema.ValidationError):
            validate(bad)
        with pytest.raises(DumpError):
            pack.pack_dict(bad)


# ------------------------------------------------------------------------- unedited: byte-identical

@pytest.mark.parametrize("seed", [0, 1, 2, 7])
def test_generated_models_pack_to_what_the_writer_writes(seed):
    model = generate(seed)
    doc = json.loads(export.to_json(dump(model)))
    assert pack.pack_dict(doc) == writer.to_bytes(model)
    loaded = load(writer.to_bytes(model))
    assert pack.pack_dict(dump(loaded)) == writer.to_bytes(model)


def test_sample_dump_packs_to_the_sample_byte_for_byte(tmp_path):
    out_json, out_bin = tmp_path / "d.json", tmp_path / "back.motn"
    assert motn("dump", "-o", out_json).returncode == 0
    r = motn("pack", out_json, "-o", out_bin)
    assert r.returncode == 0, r.stderr
    assert out_bin.read_bytes() == Path(sample_path()).read_bytes()
    # -o - is stdout; - is stdin
    r = motn("pack", "-", "-o", "-", stdin=out_json.read_bytes())
    assert r.returncode == 0 and r.stdout == Path(sample_path()).read_bytes()


def test_real_file_dump_packs_byte_identical(real_path, tmp_path):
    out_json, out_bin = tmp_path / "real.json", tmp_path / "real.bin"
    assert motn("dump", real_path, "-o", out_json).returncode == 0
    doc = json.loads(out_json.read_text())
    validate(doc)
    # each shared record once: 1,559 entries, 1,326 records (7 orphans)
    assert len(doc["sequences"]) == 1559 and len(doc["records"]) == 1326
    assert sum(r["orphan"] for r in doc["records"]) == 7
    assert doc["source"]["size"] == 1826800 and doc["retail_conventions"] is True
    r = motn("pack", out_json, "-o", out_bin)
    assert r.returncode == 0, r.stderr
    assert out_bin.read_bytes() == real_path.read_bytes()


def test_a_selection_packs_to_a_valid_smaller_file():
    f = load(sample_path())
    names = [s.name for s in f.sequences if s.kind == "keyframed"][:3]
    doc = dump(f, names=names)
    assert doc["complete"] is False
    back = load(pack.pack_dict(doc))
    assert back.names == names
    for name in names:
        a, b = f[name].tracks, back[name].tracks
        assert [(t.bone_id, t.channel, t.axis) for t in a] == [(t.bone_id, t.channel, t.axis) for t in b]
        assert all(np.array_equal(x.words, y.words) and np.array_equal(x.frames, y.frames)
                   for x, y in zip(a, b))


# ------------------------------------------------------------------------- edits

def _track_values(data: bytes, name: str, t: int):
    tr = load(data)[name].tracks[t]
    return tr, tr.values, tr.slope_in, tr.slope_out


def test_edited_value_wins_and_is_re_encoded_everything_else_unchanged():
    f = load(sample_path())
    doc = dump(f)
    k = first_keyframed(doc)
    name = next(s["name"] for s in doc["sequences"] if s["record"] == doc["records"][k]["id"])
    key = doc["records"][k]["tracks"][0]["keyframes"][1]
    old_words = list(key["words"])
    key["value"] = 0.123456789
    data = pack.pack_dict(doc)
    tr = load(data)[name].tracks[0]
    scale = 2 * np.pi if tr.channel == "rot" else 1.0
    assert tr.values[1] == float(np.float16(0.123456789 / scale)) * scale  # binary16 precision
    assert list(tr.key_words(1)) != old_words
    # everything else is as before: the same bytes once this key's words are put back
    key["value"] = None
    key["words"] = old_words
    assert pack.pack_dict(doc) == writer.to_bytes(f)


def test_edited_slope_changes_the_code_only_when_it_must():
    model = load(sample_path())
    doc = dump(model)
    keys = [(k, t, j, key) for k, r in enumerate(doc["records"]) for t, tr in enumerate(r.get("tracks", []))
            for j, key in enumerate(tr["keyframes"])]
    k, t, j, key = next(x for x in keys if x[3]["flags"] == 2)
    key["slope_out"] = key["slope_in"] + 1.0  # code 2 stores one slope: becomes code 3
    rec = doc["records"][k]
    name = next(s["name"] for s in doc["sequences"] if s["record"] == rec["id"])
    back = load(pack.pack_dict(doc))[name].tracks[t]
    assert back.flags[j] == 3
    assert back.slope_out[j] == pytest.approx(key["slope_out"], rel=1e-3)
    assert back.slope_in[j] == key["slope_in"]
    # --strict refuses the same edit, naming the field
    with pytest.raises(DumpError) as info:
        pack.pack_dict(doc, strict=True)
    assert info.value.path == f"records[{k}].tracks[{t}].keyframes[{j}].slope_out"


def test_words_alone_are_written_when_decoded_fields_are_removed():
    f = load(sample_path())
    doc = dump(f)
    k = first_keyframed(doc)
    key = doc["records"][k]["tracks"][0]["keyframes"][0]
    for field in ("value", "slope_in", "slope_out"):
        key.pop(field)
    key["words"] = [0x3C00] * key["flags"]
    data = pack.pack_dict(doc, strict=True)
    rid = doc["records"][k]["id"]
    name = next(s["name"] for s in doc["sequences"] if s["record"] == rid)
    assert list(load(data)[name].tracks[0].key_words(0)) == [0x3C00] * key["flags"]


def test_structure_edits_pack_as_edited():
    f = load(sample_path())
    doc = dump(f)
    k = first_keyframed(doc)
    rec = doc["records"][k]
    users = {s["name"] for s in doc["sequences"] if s["record"] == rec["id"]}
    keys = rec["tracks"][0]["keyframes"]
    keys.insert(1, dict(keys[1]))  # an added key: a step at that frame
    removed_track = rec["tracks"].pop() if len(rec["tracks"]) > 1 else None
    doc["sequences"][0]["name"] = "RENAMED"
    gone = next(s for s in doc["sequences"][1:] if s["name"] not in users)
    doc["sequences"].remove(gone)
    doc["sequences"].append({"name": "NEW_ALIAS", "record": rec["id"], "extra": 0})
    back = load(pack.pack_dict(doc))
    assert back.names == [s["name"] for s in doc["sequences"]]
    assert gone["name"] not in back.names
    user = next(s["name"] for s in doc["sequences"] if s["record"] == rec["id"]
                and s["name"] != "NEW_ALIAS")
    assert back["NEW_ALIAS"].record is back[user].record
    tracks = back["NEW_ALIAS"].tracks
    assert tracks[0].num_keys == len(keys) and len(tracks) == len(rec["tracks"])
    if removed_track is not None:
        assert (removed_track["bone_id"], removed_track["channel"], removed_track["axis"]) not in \
            {(t.bone_id, t.channel, t.axis) for t in tracks}
    # the entries not touched decode as before
    for s in f.sequences[1:]:
        if s.name in back.names and s.name not in users and s.kind == "keyframed":
            assert [t.words.tolist() for t in back[s.name].tracks] == [t.words.tolist() for t in s.tracks]


# ------------------------------------------------------------------------- bad input

@pytest.fixture()
def sample_doc() -> dict:
    return dump(load(sample_path()))


def _edit_and_pack(tmp_path, doc, text=None):
    src, out = tmp_path / "d.json", tmp_path / "out.motn"
    src.write_text(text if text is not None else json.dumps(doc))
    r = motn("pack", src, "-o", out)
    assert not out.exists(), "a failed pack left an output file"
    return r


def test_malformed_json_is_one_error(tmp_path, sample_doc):
    r = _edit_and_pack(tmp_path, None, text=json.dumps(sample_doc)[:-10])
    one_line_error(r, "malformed JSON at line 1")
    r = _edit_and_pack(tmp_path, None, text='{"a": NaN}')
    one_line_error(r, "malformed JSON", "NaN")


def test_bad_values_name_their_json_path(tmp_path, sample_doc):
    k = first_keyframed(sample_doc)
    base = f"records[{k}].tracks[0].keyframes"
    cases = [
        (lambda d: d["records"][k]["tracks"][0]["keyframes"][1].update(frame=10 ** 4),
         f"{base}[1].frame"),
        (lambda d: d["records"][k]["tracks"][0]["keyframes"][1].update(value=1e9),
         f"{base}[1].value: value 1000000000.0 does not fit binary16"),
        (lambda d: d["records"][k]["tracks"][0]["keyframes"][1].update(flags="2"),
         f"{base}[1].flags: expected an integer, got string"),
        (lambda d: d["sequences"][3].update(record=99999), "sequences[3].record: no record has id 99999"),
        (lambda d: d["sequences"][2].update(extra=-1), "sequences[2].extra: -1 is outside"),
        (lambda d: d["records"][k]["tracks"][0].pop("keyframes"),
         f"records[{k}].tracks[0]: missing field 'keyframes'"),
        (lambda d: d["records"][k].update(kind="curve"), f"records[{k}].kind"),
    ]
    for edit, needle in cases:
        doc = copy.deepcopy(sample_doc)
        edit(doc)
        one_line_error(_edit_and_pack(tmp_path, doc), needle)


def test_frames_out_of_order(tmp_path, sample_doc):
    k = next(k for k, r in enumerate(sample_doc["records"]) if r.get("tracks")
             and len(r["tracks"][0]["keyframes"]) >= 4)
    keys = sample_doc["records"][k]["tracks"][0]["keyframes"]
    keys[1]["frame"], keys[2]["frame"] = keys[2]["frame"] + 0, keys[1]["frame"]
    if keys[1]["frame"] == keys[2]["frame"]:
        pytest.skip("the sample's keys 1 and 2 share a frame")
    r = _edit_and_pack(tmp_path, sample_doc)
    one_line_error(r, f"records[{k}].tracks[0].keyframes[2].frame", "must not decrease")


def test_damaged_file_dump_packs_byte_identical(tmp_path):
    from motn_struct import keyframed_record, motn_file
    import struct
    good = keyframed_record(10, [(0, 0x100)], [([4], [1, 1, 1], [[1], [2], [3]])])
    bad = bytearray(keyframed_record(10, [(0, 0x1C0)], [([4], [1, 1, 1], [[1], [2], [3]])] * 3))
    struct.pack_into("<H", bad, 8, struct.unpack_from("<H", bad, 8)[0] - 1)
    data = motn_file([("GOOD", 0), ("BAD", 1)], [good, bytes(bad)])
    doc = dump(load(data))
    assert "error" in doc["records"][1] and doc["records"][1]["raw"]
    assert pack.pack_dict(doc) == data


def test_a_bone_split_over_two_block1_words_packs_back_until_edited():
    """The model merges a bone's channels into one block-1 word; the dump keeps the record's
    bytes so an unedited pack is still byte-identical, and an edit re-lays it out."""
    from motn_struct import keyframed_record, motn_file
    split = keyframed_record(3, [(4, 0x100), (4, 0x08)],
                             [([], [1, 1], [[0x3C00], [0x4000]]), ([], [1, 1], [[0x3800], [0]])])
    data = motn_file([("SPLIT", 0)], [split])
    doc = dump(load(data), source=export.Source("split.motn", data))
    assert "raw" in doc["records"][0] and doc["records"][0]["tracks"]
    assert pack.pack_dict(doc) == data
    doc["records"][0]["tracks"][0]["keyframes"][1]["value"] = 3.0
    edited = load(pack.pack_dict(doc))
    assert len(edited.sequences[0].tracks) == 2 and edited.sequences[0].tracks[0].values[1] == 3.0
    assert edited.sequences[0].tracks[1].values.tolist() == [np.pi, 0.0]  # half a turn


def test_cli_strict_refuses_an_edited_value(tmp_path, sample_doc):
    k = first_keyframed(sample_doc)
    sample_doc["records"][k]["tracks"][0]["keyframes"][1]["value"] = 0.75
    src, out = tmp_path / "d.json", tmp_path / "out.motn"
    src.write_text(json.dumps(sample_doc))
    one_line_error(motn("pack", src, "--strict", "-o", out),
                   f"records[{k}].tracks[0].keyframes[1].value", "--strict")
    assert not out.exists()
    r = motn("pack", src, "-o", out)  # without --strict the edit wins
    assert r.returncode == 0 and "wrote" in r.stderr.decode()
    rid = sample_doc["records"][k]["id"]
    name = next(s["name"] for s in sample_doc["sequences"] if s["record"] == rid)
    track = load(out)[name].tracks[0]
    scale = 2 * np.pi if track.channel == "rot" else 1.0
    assert track.values[1] == float(np.float16(0.75 / scale)) * scale


def test_writer_rules_name_the_record_of_a_packed_dump(sample_doc):
    """Packed records reach the writer as key tables, not Track objects; a rule only the
    writer checks still names the record's JSON path, the track and the rule."""
    k = next(k for k, r in enumerate(sample_doc["records"]) if r.get("tracks")
             and len({t["bone_id"] for t in r["tracks"]}) >= 2)
    tracks = sample_doc["records"][k]["tracks"]
    descending = copy.deepcopy(sample_doc)
    descending["records"][k]["tracks"] = tracks[::-1]  # bones descend, channels run backwards
    with pytest.raises(DumpError) as caught:
        pack.pack_dict(descending)
    assert str(caught.value).startswith(f"records[{k}]: ") and "track 1 " in str(caught.value)
    assert "comes after a later channel" in str(caught.value) or \
        "bones must ascend" in str(caught.value)
    infinite = copy.deepcopy(sample_doc)
    keys = infinite["records"][k]["tracks"][0]["keyframes"]
    j = next(j for j, key in enumerate(keys) if key["words"])
    keys[j]["words"][-1] = 0x7C00
    keys[j].pop("value")  # the words decide
    with pytest.raises(DumpError, match=rf"^records\[{k}\]: .*track 0 .*key {j}: word 0x7c00 is "
                                        r"not a finite binary16"):
        pack.pack_dict(infinite)
    infinite["retail_conventions"] = False  # then any word the parser reads is written
    assert load(pack.pack_dict(infinite)).records[k].tracks[0].key_words(j)[-1] == 0x7C00


def test_model_from_dump_gives_the_loaded_tracks(sample_doc):
    """Packed keyframed records hold key tables; their tracks, made when asked for, are the
    loaded file's, key for key, and can be edited like any others."""
    from motn_kaitai.tracks import _same_tracks
    f = load(sample_path())
    model = pack.model_from_dump(sample_doc)
    pairs = [(a, b) for a, b in zip(f.records, model.records) if a.kind == "keyframed"
             and a.error is None]
    assert pairs and not any(b.has_tracks for _, b in pairs)
    for a, b in pairs:
        assert _same_tracks(b.tracks, a.tracks)
    rec = next(b for _, b in pairs if b.tracks and b.tracks[0].num_keys >= 3)
    rec.tracks[0].words = rec.tracks[0].words.copy()
    rec.tracks[0].words[-1] ^= 1  # an edit in the last word: the writer lays it out from tracks
    assert load(writer.to_bytes(model)).records[model.records.index(rec)].tracks[0].words[-1] \
        == rec.tracks[0].words[-1]


def test_a_version_2_dump_packs_to_the_same_bytes():
    """Version 2 labelled a sampled hinge bone's angle axis "x" (3 says "z", the axis it turns
    about); pack reads neither label, so an old dump still packs to the very same file."""
    doc = dump(load(sample_path()))
    hinges = [t for r in doc["records"] for t in r.get("frame_tracks", []) if t.get("hinge")]
    assert hinges and {t["axis"] for t in hinges} == {"z"}
    old = copy.deepcopy(doc)
    old["dump_format_version"] = 2
    for r in old["records"]:
        for t in r.get("frame_tracks", []):
            if t.get("hinge"):
                t["axis"] = "x"
    assert pack.pack_dict(old) == pack.pack_dict(doc) == Path(sample_path()).read_bytes()
    old["dump_format_version"] = 1
    with pytest.raises(DumpError, match="versions 2 to 3"):
        pack.pack_dict(old)
