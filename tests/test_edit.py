"""The editing API (tracks, keys, records, sequences, aliases), checked as it edits, and the
property that an edit made in a JSON dump and the same edit made through the API write the same
file (hypothesis: generate, dump, edit both ways, pack, load, compare)."""
from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from motn_kaitai import MotnFile, Sequence, export, generate, load, sample_path, writer
from motn_kaitai.export import pack
from motn_kaitai.authoring import keyframed_record, track_from_values


@pytest.fixture()
def sample():
    return load(sample_path())


def _shared(f: MotnFile) -> Sequence:
    return next(s for s in f.sequences if f.aliases(s) and s.kind == "keyframed")


# ------------------------------------------------------------------------- records and aliases

def test_assigning_a_record_to_an_alias_is_refused_with_the_choices(sample):
    seq = _shared(sample)
    new = keyframed_record(seq.frame_count, [track_from_values(0, "rot", "x", [0, seq.frame_count - 1],
                                                               [0.0, 1.0])])
    with pytest.raises(ValueError, match=r"shares its record with .* replace_record.* repoint"):
        seq.record = new
    with pytest.raises(TypeError):
        seq.record = "not a record"


def test_replace_record_changes_every_alias_in_place_without_growth(sample):
    seq = _shared(sample)
    users = [seq, *sample.aliases(seq)]
    old = seq.record
    where = next(i for i, r in enumerate(sample.records) if r is old)
    new = keyframed_record(seq.frame_count, [t for t in old.tracks])  # same tracks, new object
    size = len(writer.to_bytes(sample))
    sample.replace_record(seq, new)
    assert all(s.record is new for s in users) and sample.records[where] is new
    assert not any(r is old for r in sample.records)
    assert len(writer.to_bytes(sample)) == size  # not written twice, no orphan left behind


def test_assigning_an_unshared_record_replaces_it_in_place(sample):
    seq = next(s for s in sample.sequences if not sample.aliases(s) and s.kind == "keyframed")
    old = seq.record
    where = next(i for i, r in enumerate(sample.records) if r is old)
    copy = old.copy()
    seq.record = copy
    assert sample.records[where] is copy and len(sample.records) == len(load(sample_path()).records)
    assert writer.to_bytes(sample) == sample_path().read_bytes()


def test_unalias_and_alias(sample):
    seq = _shared(sample)
    other = sample.aliases(seq)[0]
    copy = sample.unalias(seq)
    assert seq.record is copy and other.record is not copy
    back = load(writer.to_bytes(sample))
    assert back[seq.name].record is not back[other.name].record
    assert [t.words.tolist() for t in back[seq.name].tracks] == \
        [t.words.tolist() for t in back[other.name].tracks]
    sample.alias(seq, other.name)
    assert seq.record is other.record and not any(r is copy for r in sample.records)
    assert writer.to_bytes(sample) == sample_path().read_bytes()
    lone = next(s for s in sample.sequences if not sample.aliases(s))
    with pytest.raises(ValueError, match="does not share"):
        sample.unalias(lone)


def test_sequences_add_remove_rename_are_checked(sample):
    rec = sample.sequences[0].record
    added = sample.add_sequence("NEW_ONE", rec, index=1)
    assert sample.names[1] == "NEW_ONE" and added.index == 1 and sample.sequences[2].index == 2
    with pytest.raises(ValueError, match="already a sequence named"):
        sample.add_sequence("NEW_ONE", rec)
    with pytest.raises(ValueError, match="ASCII"):
        sample.rename_sequence("NEW_ONE", "caf\u00e9")
    with pytest.raises(TypeError):
        sample.add_sequence("X", "record")
    with pytest.raises(KeyError, match="close matches"):
        sample.remove_sequence("NEW_ONEE")
    sample.rename_sequence(1, "RENAMED")
    back = load(writer.to_bytes(sample))
    assert back.names[1] == "RENAMED" and back["RENAMED"].record is back.sequences[0].record
    sample.remove_sequence("RENAMED")
    assert writer.to_bytes(sample) == sample_path().read_bytes()


def test_removing_the_last_user_drops_the_record(sample):
    seq = next(s for s in sample.sequences if not sample.aliases(s))
    rec = seq.record
    sample.remove_sequence(seq)
    assert not any(r is rec for r in sample.records)
    back = load(writer.to_bytes(sample))
    assert len(back.records) == len(sample.records) and seq.name not in back.names


# ------------------------------------------------------------------------- tracks and keys

def test_tracks_setter_checks_and_orders(sample):
    seq = next(s for s in sample.sequences if s.kind == "keyframed" and len(s.tracks) >= 2)
    rec, n = seq.record, seq.frame_count
    tracks = list(rec.tracks)
    rec.tracks = tracks[::-1]  # put back in file order
    assert [(t.bone_id, t.channel, t.axis) for t in rec.tracks] == \
        [(t.bone_id, t.channel, t.axis) for t in tracks]
    with pytest.raises(ValueError, match="same bone, channel and axis"):
        rec.tracks = [tracks[0], tracks[0]]
    free = next(b for b in range(127, -1, -1) if b not in {t.bone_id for t in tracks})
    short = track_from_values(free, "pos", "x", [0, n], [0.0, 1.0])
    with pytest.raises(ValueError, match=f"frame {n - 1}"):
        rec.add_track(short)
    with pytest.raises(TypeError):
        rec.tracks = [1, 2]
    prop = next(s.record for s in sample.sequences if s.kind == "prop")
    with pytest.raises(ValueError, match="prop record has no tracks"):
        prop.tracks = []


def test_key_edits_write_exactly(sample):
    seq = next(s for s in sample.sequences if s.kind == "keyframed" and s.tracks[0].num_keys >= 3)
    rec = seq.record
    t = rec.tracks[0]
    scale = 2 * np.pi if t.channel == "rot" else 1.0
    edited = t.with_key(1, value=0.3, slope_in=0.25, slope_out=-0.5)
    assert edited.flags[1] == 3
    rec.replace_track(0, edited)
    back = load(writer.to_bytes(sample))[seq.name].tracks[0]
    assert back.values[1] == float(np.float16(0.3 / scale)) * scale
    assert back.slope_out[1] == float(np.float16(-0.5 / scale)) * scale
    inserted = back.insert_key(1, int(back.frames[0]), value=1.5)
    assert inserted.num_keys == back.num_keys + 1 and inserted.flags[1] == 1
    assert inserted.remove_key(1).words.tolist() == back.words.tolist()
    with pytest.raises(IndexError):
        back.with_key(back.num_keys, value=0.0)
    with pytest.raises(ValueError, match="does not fit binary16"):
        back.with_key(1, value=1e9)


# ------------------------------------------------------------------------- JSON edits == API edits

def _base(name: str) -> bytes:
    if name == "sample":
        return sample_path().read_bytes()
    return writer.to_bytes(generate(int(name)))


BASES = {name: _base(name) for name in ("sample", "3", "11")}
DOCS = {name: json.dumps(export.dump_dict(load(data))) for name, data in BASES.items()}


class Both:
    """One file twice: as a dump document and as a model; each edit is made to both."""

    def __init__(self, name: str) -> None:
        self.doc = json.loads(DOCS[name])
        self.model = load(BASES[name])
        self.record_of = {r["id"]: rec for r, rec in zip(self.doc["records"], self.model.records)}
        self.expect_value: list[tuple[str, int, int, float]] = []

    def keyframed(self) -> list[dict]:
        return [r for r in self.doc["records"] if r.get("tracks") and "error" not in r
                and any(s["record"] == r["id"] for s in self.doc["sequences"])]


def _edit_track(both: Both, op: str, data, pick) -> None:
    records = both.keyframed()
    if not records:
        return
    r = records[pick(len(records))]
    rec = both.record_of[r["id"]]
    t = pick(len(r["tracks"]))
    keys = r["tracks"][t]["keyframes"]
    track = rec.tracks[t]
    if op == "value":
        j, v = pick(len(keys)), data.draw(st.floats(-3.0, 3.0))
        keys[j]["value"] = v
        rec.replace_track(t, track.with_key(j, value=v))
    elif op == "slope":
        j, v = pick(len(keys)), data.draw(st.floats(-20.0, 20.0))
        keys[j]["slope_out"] = v
        rec.replace_track(t, track.with_key(j, slope_out=v))
    elif op == "frame" and len(keys) > 2:
        j = 1 + pick(len(keys) - 2)
        f = data.draw(st.integers(keys[j - 1]["frame"], keys[j + 1]["frame"]))
        keys[j]["frame"] = f
        rec.replace_track(t, track.with_key(j, frame=f))
    elif op == "insert":
        j = 1 + pick(len(keys) - 1)
        f = data.draw(st.integers(keys[j - 1]["frame"], keys[j]["frame"]))
        v = data.draw(st.floats(-2.0, 2.0))
        keys.insert(j, {"frame": f, "flags": 1, "words": [], "value": v})
        rec.replace_track(t, track.insert_key(j, f, value=v))
    elif op == "delete" and len(keys) > 2:
        j = 1 + pick(len(keys) - 2)
        del keys[j]
        rec.replace_track(t, track.remove_key(j))
    elif op == "drop_track" and len(r["tracks"]) > 1:
        del r["tracks"][t]
        rec.remove_track(t)
    elif op == "add_track" and max(tr["bone_id"] for tr in r["tracks"]) < 127:
        bone = max(tr["bone_id"] for tr in r["tracks"]) + 1  # after the others: file order
        last = r["frame_count"] - 1
        v0, v1 = data.draw(st.floats(-2.0, 2.0)), data.draw(st.floats(-2.0, 2.0))
        r["tracks"].append({"bone_id": bone, "channel": "pos", "axis": "x", "keyframes": [
            {"frame": 0, "flags": 1, "words": [], "value": v0},
            {"frame": last, "flags": 1, "words": [], "value": v1}]})
        rec.add_track(track_from_values(bone, "pos", "x", [0, last], [v0, v1]))


TRACK_OPS = ("value", "slope", "frame", "insert", "delete", "drop_track", "add_track")


def _edit(both: Both, op: str, data) -> None:
    doc, model = both.doc, both.model
    pick = lambda n: data.draw(st.integers(0, n - 1))
    seqs = doc["sequences"]
    if op in TRACK_OPS:
        _edit_track(both, op, data, pick)
    elif op == "rename":
        i, name = pick(len(seqs)), f"EDITED_{data.draw(st.integers(0, 10 ** 6))}"
        if name not in model.names:
            seqs[i]["name"] = name
            model.rename_sequence(i, name)
    elif op == "remove" and len(seqs) > 1:
        i = pick(len(seqs))
        del seqs[i]
        model.remove_sequence(i)
    elif op == "repoint":
        i, j = pick(len(seqs)), pick(len(seqs))
        seqs[i]["record"] = seqs[j]["record"]
        model.repoint(i, j)
    elif op == "add":
        j, name = pick(len(seqs)), f"ADDED_{data.draw(st.integers(0, 10 ** 6))}"
        if name not in model.names:
            seqs.append({"name": name, "record": seqs[j]["record"], "extra": seqs[j]["extra"]})
            model.add_sequence(name, model.sequences[j].record, extra=model.sequences[j].extra)


OPS = ("value", "slope", "frame", "insert", "delete", "drop_track", "add_track", "rename", "remove",
       "repoint", "add")


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                 HealthCheck.function_scoped_fixture])
@given(base=st.sampled_from(sorted(BASES)), ops=st.lists(st.sampled_from(OPS), min_size=1,
                                                         max_size=5), data=st.data())
def test_json_edits_and_api_edits_write_the_same_file(base, ops, data):
    both = Both(base)
    for op in ops:
        _edit(both, op, data)
    expected = writer.to_bytes(both.model)
    got = pack.pack_dict(json.loads(json.dumps(both.doc)))
    assert got == expected
    back = load(got)
    assert back.names == [s["name"] for s in both.doc["sequences"]]
    # and what the JSON says is what the file holds, to binary16 precision
    records = {r["id"]: r for r in both.doc["records"]}
    for entry, seq in zip(both.doc["sequences"], back.sequences):
        r = records[entry["record"]]
        if "tracks" not in r or "error" in r:
            continue
        for t_json, t in zip(r["tracks"], seq.tracks):
            assert [k["frame"] for k in t_json["keyframes"]] == t.frames.tolist()
            scale = 2 * np.pi if t.channel == "rot" else 1.0
            given_values = [k.get("value") for k in t_json["keyframes"]]
            for v, got_v in zip(given_values, t.values):
                if v is not None:
                    assert got_v == float(np.float16(v / scale)) * scale or got_v == v
