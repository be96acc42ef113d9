"""Sampled and prop records as tracks, extra-data events, and writing changes to them."""
from __future__ import annotations

import csv
import io
import json
import math
import struct

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai import MotnError, export, writer
from motn_kaitai.extra import ExtraEvent, decode_extra, encode_extra
from motn_kaitai.kinds import decode_sampled, encode_sampled

from motn_struct import keyframed_record, motn_file
from test_coverage import sampled_record


def _walk() -> bytes:
    return keyframed_record(10, [(0, 0x20)], [([], [1, 1], [[0x3C00], [0x4000]])])


def _block(events: list[tuple[int, int, int, bytes]], commands: bytes = b"") -> bytes:
    out = struct.pack("<3I", 0x121, 0, 0) + commands + b"\x08\0\0\0"
    for frame, etype, param, arg in events:
        out += struct.pack("<HBB", frame, etype, param) + arg
    return out + bytes(4)


# ---- the real file -------------------------------------------------------------------------

def test_every_real_sequence_samples_and_exports(real_path):
    f = motn_kaitai.load(real_path)
    counts = {"keyframed": 0, "sampled": 0, "prop": 0}
    for seq in f.sequences:
        x = seq.sample(unit="deg")
        assert x.shape == (len(seq.tracks), seq.frame_count)
        assert np.isfinite(x).all()
        counts[seq.kind] += 1
    assert counts == {"keyframed": 1531, "sampled": 9, "prop": 19}
    # The CSV has rows for the per-frame kinds too (the keyframed rows are tested elsewhere).
    per_frame = [s for s in f.sequences if s.kind != "keyframed"]
    rows = list(csv.DictReader(io.StringIO(export.to_csv(per_frame))))
    assert len({r["sequence_index"] for r in rows}) == 28
    assert len(rows) == sum(t.num_keys for s in per_frame for t in s.tracks)
    props = [r for r in rows if r["node_index"]]
    assert props and all(r["bone_id"] == "" for r in props)
    assert {r["bone_id"] for r in rows if not r["node_index"]} >= {"0", "7", "31", "36"}
    doc = export.dump_dict(f)
    assert len(doc["sequences"]) == 1559 and not export.damaged(doc)
    records = {r["id"]: r for r in doc["records"]}
    assert all(records[s["record"]].get("tracks") or records[s["record"]]["frame_tracks"] for s in doc["sequences"])
    blocks = {b["id"]: b for b in doc["extra_blocks"]}
    assert all(b["events"] is not None for b in doc["extra_blocks"])
    walk = next(s for s in doc["sequences"] if s["name"] == "A_WALK_L_02")
    assert [(e["frame"], e["type"], e["param"]) for e in blocks[walk["extra"]]["events"]] == [
        (0, 4, 5), (18, 4, 5)]


def test_sampled_values_match_the_keyframed_twin(real_path):
    # AKI_AKI_YS45_R_ST (sampled) holds the pose its keyframed twin ..._NEW_ST ends in:
    # the left shoulder (31) and hand (36) agree to within half a degree.
    f = motn_kaitai.load(real_path)
    s, k = f["AKI_AKI_YS45_R_ST"], f["AKI_AKI_YS45_R_NEW_ST"]
    x = s.sample(unit="deg").mean(axis=1)
    kx = k.sample(unit="deg")[:, -1]
    twin = {(t.bone_id, t.axis): kx[i] for i, t in enumerate(k.tracks) if t.channel == "rot"}
    for i, t in enumerate(s.tracks):
        if t.bone_id in (31, 36):
            assert abs(x[i] - twin[(t.bone_id, t.axis)]) < 0.5, t
    hinge = [t for t in s.tracks if t.hinge]
    assert [(t.bone_id, t.axis) for t in hinge] == [(34, "z")]


def test_real_file_rebuilds_exactly_after_every_kind_is_decoded(real_path, real_bytes):
    f = motn_kaitai.load(real_path)
    for seq in f.sequences:
        seq.tracks, seq.events  # decodes sampled and prop views, which the writer then encodes
    assert writer.to_bytes(f) == real_bytes
    assert all(encode_extra(decode_extra(b)) == b for b in f.extra_blocks)
    assert sum(decode_extra(b).tail is not None for b in f.extra_blocks) == 5


def test_changes_to_sampled_prop_and_extra_data_are_written(real_path, real_bytes):
    f = motn_kaitai.load(real_path)
    s = f["EXB_YKI_AKI_STANDBY2"]
    col = next(j for j, c in enumerate(s.sampled.columns) if c.bone_id == 28)
    knee = np.radians(np.linspace(30, 90, s.frame_count))
    s.sampled.set_values(col, knee)
    p = f["TMN_BENM2"]
    sway = np.sin(np.linspace(0, 2 * math.pi, p.prop.num_samples)) * 0.25
    p.prop.set_values(3, "rot", "x", sway)
    w = f["A_WALK_L_02"]
    block = w.extra_data
    block.events.append(ExtraEvent(30, 4, 5, b"\x00\x00\x00\x01"))
    w.set_extra(block)
    g = motn_kaitai.load(writer.to_bytes(f))
    got = g["EXB_YKI_AKI_STANDBY2"].sample()[col]
    assert np.abs(got - knee).max() <= math.pi / 65536  # within half a 16-bit step
    want = np.rint(np.degrees(sway) * 65536 / 360) * 360 / 65536
    assert g["TMN_BENM2"].prop.nodes[3].angle_arrays[0] == pytest.approx(np.radians(want))
    assert [(e.frame, e.event_type) for e in g["A_WALK_L_02"].events] == [(0, 4), (18, 4), (30, 4)]
    # The mirrored entry that shared the walk's old block keeps it.
    old = motn_kaitai.load(real_bytes)
    sharers = [q.name for q in old.sequences if q.extra is old["A_WALK_L_02"].extra and q.name != "A_WALK_L_02"]
    for name in sharers:
        assert g[name].extra == old[name].extra
    # Everything not changed is exactly as before.
    changed = {"EXB_YKI_AKI_STANDBY2", "TMN_BENM2", "A_WALK_L_02"}
    shared = {q.name for q in old.sequences if q.record is old["EXB_YKI_AKI_STANDBY2"].record
              or q.record is old["TMN_BENM2"].record}
    for a, b in zip(old.sequences, g.sequences):
        if a.name not in changed | shared:
            assert a.extra == b.extra or a.name in sharers
            if a.kind != "keyframed":
                assert bytes(a.record.raw) == bytes(b.record.raw), a.name


# ---- struct-built files --------------------------------------------------------------------

def test_sampled_tracks_and_sample_in_units():
    frames = [[0x3C00, 0x3C00, 0, 0x4000, 0, 0, 0x1000, 0, 0]]
    raw = sampled_record(frames * 4, mask=1 << 5)
    f = motn_kaitai.load(motn_file([("S", 0)], [raw]))
    seq = f["S"]
    assert [t.bone_name for t in seq.tracks][:1] == ["Root"] and seq.tracks[6].bone_name == "RightUpperLeg"
    assert seq.sample(unit="deg")[[3, 6], 0].tolist() == [90.0, 22.5]
    assert seq.sample(unit="rev")[3, 0] == 0.25 and seq.sample()[3, 0] == pytest.approx(math.pi / 2)
    assert seq.sample()[:3, 0].tolist() == [1.0, 1.0, 0.0]  # metres
    with pytest.raises(ValueError, match="unit"):
        seq.sample(unit="grad")
    with pytest.raises(ValueError, match="code0"):
        seq.sample(code0="nope")


def test_nonfinite_words_become_null_in_json_and_empty_in_csv():
    frames = [[0x7E00, 0x7C00, 0, 0, 0, 0]] * 2  # NaN and +inf root positions
    f = motn_kaitai.load(motn_file([("S", 0)], [sampled_record(frames)]))
    doc = export.dump_dict(f)
    text = export.to_json(doc)
    keys = json.loads(text)["records"][0]["frame_tracks"][0]["keyframes"]
    assert keys[0]["value"] is None and keys[0]["words"] == [0x7E00]
    rows = list(csv.DictReader(io.StringIO(export.to_csv(f.sequences))))
    assert rows[0]["value"] == "" and rows[2]["value"] == "" and rows[4]["value"] == "0.0"


def test_damaged_sampled_record_names_sequence_offset_and_field():
    raw = bytearray(sampled_record([[0, 0, 0, 0, 0, 0]] * 2, mask=1 << 7))
    struct.pack_into("<I", raw, 6, 1 << 9)  # mask now selects 9 words; len_frame says 7
    data = motn_file([("OK", 0), ("BAD", 1)], [_walk(), bytes(raw)], extra=_block([]))
    f = motn_kaitai.load(data)
    assert f["OK"].sample().shape == (1, 10)
    with pytest.raises(MotnError) as info:
        f["BAD"].tracks
    base = struct.unpack_from("<I", data, 8)[0] + len(_walk())
    assert (info.value.sequence, info.value.field, info.value.offset) == (
        "BAD", "sampled_body.check_len_frame", base + 4)
    with pytest.raises(MotnError):
        f["BAD"].sample()
    assert export.damaged(export.dump_dict(f)) and writer.to_bytes(f) == data


def test_sampled_encode_checks_shapes():
    v = decode_sampled(sampled_record([[1, 2, 3, 4, 5, 6]] * 2))
    assert encode_sampled(v) == sampled_record([[1, 2, 3, 4, 5, 6]] * 2)
    v.mask = 1 << 1  # now 9 words a frame, but the words array has 6 columns
    with pytest.raises(MotnError, match="words must be"):
        encode_sampled(v)


def test_extra_block_events_decode_and_encode():
    blk = _block([(0, 4, 5, b"\xab\x76\x27\x00"), (12, 0x10, 8, b""), (20, 0x0A, 0, bytes(12))],
                 commands=b"\x14\x06\x00\x00" + b"\x01\x00\xff\xff")
    x = decode_extra(blk)
    assert x.flags == 0x121 and x.is_complete
    assert [c.opcode for c in x.commands] == [0x14, 0x01, 0x08]
    assert [(e.frame, e.event_type, e.param) for e in x.events] == [(0, 4, 5), (12, 0x10, 8), (20, 10, 0)]
    assert x.events[0].args == [0x76AB, 0x27] and x.events[1].args == []
    assert x.to_dict()["events"][0] == {"frame": 0, "type": 4, "param": 5, "args": [0x76AB, 0x27]}
    assert encode_extra(x) == blk
    # An event type of unknown size: the rest is an opaque tail, written back as it is.
    odd = _block([(3, 4, 5, bytes(4)), (5, 0x19, 0, b"\x01\x02\x03\x04")])
    y = decode_extra(odd)
    assert len(y.events) == 1 and y.tail == odd[12 + 4 + 8:] and encode_extra(y) == odd
    # Header only (no end command before the next block): kept as is.
    z = decode_extra(bytes(12))
    assert z.commands == [] and z.tail == b"" and encode_extra(z) == bytes(12)


def test_damaged_extra_block_names_offset_and_field():
    blk = _block([(0, 0x0A, 0, bytes(12))])[:-8]  # the 12-byte argument cut short
    with pytest.raises(MotnError) as info:
        decode_extra(blk, base=0x3000)
    assert info.value.field == "extra_event.arg" and info.value.offset == 0x3000 + 16
    with pytest.raises(MotnError) as info:
        decode_extra(b"\x01\x02", base=0x40)
    assert info.value.field == "extra_block.flags" and info.value.offset == 0x40
    data = motn_file([("W", 0)], [_walk()], extra=blk)
    f = motn_kaitai.load(data)
    assert f["W"].sample().shape == (1, 10)  # the record is fine
    with pytest.raises(MotnError) as info:
        f["W"].events
    assert info.value.sequence == "W" and info.value.field == "extra_event.arg"
    assert export.dump_dict(f)["extra_blocks"][0]["events"] is None


def test_events_can_be_replaced_and_are_checked():
    f = motn_kaitai.load(motn_file([("W", 0), ("V", 0)], [_walk()], extra=_block([(2, 4, 5, bytes(4))])))
    block = f["W"].extra_data
    block.events = [ExtraEvent(1, 0x2D, 3), ExtraEvent(9, 4, 5, b"\x01\x00\x00\x01")]
    f["W"].set_extra(block)
    g = motn_kaitai.load(writer.to_bytes(f))
    assert [(e.frame, e.event_type, e.args) for e in g["W"].events] == [(1, 0x2D, []), (9, 4, [1, 0x100])]
    assert [e.frame for e in g["V"].events] == [2]  # the other entry keeps the old block
    with pytest.raises(MotnError, match="argument"):
        f["W"].set_extra(type(block)(commands=block.commands, events=[ExtraEvent(0, 4, 5, b"")]))
    with pytest.raises(MotnError, match="terminator"):
        f["W"].set_extra(type(block)(commands=block.commands, events=[ExtraEvent(0, 0, 0, bytes(8))]))
