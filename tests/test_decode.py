"""The numpy fast path (decode.py) and the lazy loader (loader.py), against the generated parser."""
from __future__ import annotations

import io
import struct

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai import MotnError, decode, filekeys, loader, spec

from motn_struct import keyframed_record, motn_file


# --- the real file -------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def real(real_bytes):
    return motn_kaitai.load(real_bytes)


def test_fast_path_equals_generated_parser_on_every_keyframed_record(real, real_bytes):
    """Field for field (bone, channel, axis, frames, flags, words) on all 1,300 keyframed
    records, orphans included; one pass of the generated parser."""
    root = spec.parse(real_bytes)
    ofs_data = root.header.ofs_data
    checked = 0
    for rec in real.records:
        if rec.kind != "keyframed":
            continue
        start = ofs_data + rec.data_ofs
        krec, end = spec.parse_record(root, start)
        table = decode.decode_keyframed(real_bytes, start)
        assert table.end == end
        tracks = loader.tracks_from_table(table, rec.rig)
        ktracks = [ch for cs in krec.body.block1.channel_sets[:-1] for ch in cs.channels]
        assert len(tracks) == len(ktracks) == krec.body.num_tracks
        for t, k in zip(tracks, ktracks):
            keys = k.keys
            assert (t.bone_id, t.channel, t.axis) == (k.bone_id, k.channel.name, k.axis.name)
            assert t.frames.tolist() == [key.frame for key in keys]
            assert t.flags.tolist() == [key.code for key in keys]
            assert t.words.tolist() == [w for key in keys for w in key.words]
            assert [t.key_words(j).tolist() for j in range(t.num_keys)] == [key.words for key in keys]
        checked += 1
    assert checked == 1300


def test_real_file_structure(real, real_bytes):
    assert len(real.sequences) == 1559
    assert len(real.records) == 1326 and len(real.orphans) == 7
    kinds = [r.kind for r in real.records]
    assert (kinds.count("keyframed"), kinds.count("sampled"), kinds.count("prop")) == (1300, 9, 17)
    assert all(o.kind == "keyframed" for o in real.orphans)
    # Entries share Record objects by offset: 1,559 names, 1,319 distinct records.
    assert len({id(s.record) for s in real.sequences}) == 1319
    assert len(real.trailer) == 32 and real.trailer.startswith(b"Fri Nov 12 16:10:23 1999\n")
    assert real.attributes_high == 0 and real.header_padding == bytes(12)
    assert real.name_padding == b"\0\0"
    # Extra blocks tile the region between the sequence table and the name table.
    ofs_table, ofs_names, ofs_data = struct.unpack_from("<3I", real_bytes)
    region = real_bytes[ofs_table + 8 * 1559:ofs_names]
    assert b"".join(real.extra_blocks) == region and len(real.extra_blocks) == 944
    assert len({id(s.extra) for s in real.sequences}) == 944


def test_real_records_tile_the_data_section(real, real_bytes):
    """Records in data-section order, with their extents, rebuild the data section exactly."""
    ofs_data = struct.unpack_from("<I", real_bytes, 8)[0]
    pieces = []
    pos = 0
    for rec in real.records:
        assert rec.data_ofs == pos
        if rec.raw is not None:
            piece = rec.raw
        else:
            end = decode.keyframed_extent(real_bytes, ofs_data + pos)
            piece = real_bytes[ofs_data + pos:end]
        pieces.append(piece)
        pos += len(piece)
    assert real_bytes[ofs_data:ofs_data + pos] + real.trailer == real_bytes[ofs_data:]
    # Each keyframed record's span (what a damaged one would keep as raw) ends at the next record.
    starts = [ofs_data + r.data_ofs for r in real.records] + [len(real_bytes) - 32]
    for rec, nxt in zip(real.records, starts[1:]):
        if rec.kind == "keyframed":
            assert rec.span == (ofs_data + rec.data_ofs, nxt)
    assert all(r.raw is None for r in real.records if r.kind == "keyframed")


def test_loading_and_one_sequence_decodes_nothing_else(real_path):
    f = motn_kaitai.load(real_path)
    assert not any(r.is_decoded for r in f.records)
    seq = f["A_WALK_L_02"]
    assert seq.frame_count == 37 and seq.kind == "keyframed" and seq.rig == 0
    assert len(seq.tracks) > 0
    decoded = [r for r in f.records if r.is_decoded]
    assert decoded == [seq.record]
    seq.sample()
    assert [r for r in f.records if r.is_decoded] == [seq.record]


def test_load_accepts_path_bytes_and_file(real_path, real_bytes):
    with open(real_path, "rb") as fh:
        from_file = motn_kaitai.load(fh)
    from_str = motn_kaitai.load(str(real_path))
    from_bytes = motn_kaitai.load(io.BytesIO(real_bytes).getvalue())
    assert from_file.names == from_str.names == from_bytes.names
    with pytest.raises(TypeError):
        motn_kaitai.load(12)


def test_kaitai_parser_option_gives_the_same_model(real_bytes):
    fast = motn_kaitai.load(real_bytes)
    slow = motn_kaitai.load(real_bytes, parser="kaitai")
    assert fast.names == slow.names
    assert [r.data_ofs for r in fast.records] == [r.data_ofs for r in slow.records]
    for name in ("A_WALK_L_02", "AKI_AKI_RUN_TURN180_L"):
        a, b = fast[name].tracks, slow[name].tracks
        assert len(a) == len(b)
        for x, y in zip(a, b):
            assert (x.bone_id, x.channel, x.axis) == (y.bone_id, y.channel, y.axis)
            for attr in ("frames", "flags", "words", "word_offsets", "values", "slope_in", "slope_out"):
                assert np.array_equal(getattr(x, attr), getattr(y, attr)), attr


def test_unknown_name_lists_close_matches(real):
    with pytest.raises(KeyError, match="A_WALK_L_02"):
        real["A_WALK_L_2"]


# --- struct-built files ----------------------------------------------------------------------------

def _good_record(frame_count: int = 10) -> bytes:
    return keyframed_record(
        frame_count, [(0, 0x1C0), (5, 0x38)],
        [([3, 5], [1, 2, 3, 0], [[0x3C00], [0x4000, 0x4200], [0x3800, 0xB800, 0x4400], []]),
         ([], [1, 1], [[0x0001], [0x8001]]), ([], [0, 0], [[], []]),
         ([4], [3, 2, 1], [[0x3400, 0x3500, 0x3800], [0x3000, 0xB800], [0x3C00]]),
         ([], [1, 1], [[0x3400], [0x3400]]), ([], [1, 1], [[0], [0]])])


def test_values_slopes_and_units():
    f = motn_kaitai.load(motn_file([("ONE", 0)], [_good_record()]))
    px, py, pz, rx, ry, rz = f["ONE"].tracks
    assert [t.bone_name for t in (px, rx)] == ["Root", "RightUpperLeg"]
    # code 1 = [value], code 2 = [slope, value], code 3 = [in, out, value], code 0 = nothing.
    assert px.values.tolist() == [1.0, 3.0, 4.0, 0.0]
    assert px.slope_in.tolist() == [0.0, 2.0, 0.5, 0.0]
    assert px.slope_out.tolist() == [0.0, 2.0, -0.5, 0.0]
    # binary16 subnormals decode exactly: 0x0001 = 2**-24.
    assert py.values.tolist() == [2.0 ** -24, -(2.0 ** -24)]
    # Rotations: binary16 revolutions -> radians; degrees and revolutions on request.
    assert rx.values.tolist() == [0.5 * 2 * np.pi, -0.5 * 2 * np.pi, 2 * np.pi]
    assert rx.slope_in.tolist() == [0.25 * 2 * np.pi, 0.125 * 2 * np.pi, 0.0]
    assert rx.slope_out.tolist() == [0.3125 * 2 * np.pi, 0.125 * 2 * np.pi, 0.0]
    assert rx.values_in("deg").tolist() == [180.0, -180.0, 360.0]
    assert rx.values_in("rev").tolist() == [0.5, -0.5, 1.0]
    assert ry.bone_name == "RightUpperLeg" and rx.frames.tolist() == [0, 4, 9]
    with pytest.raises(ValueError):
        rx.values_in("grad")
    with pytest.raises(ValueError):
        px.slopes_in("grad")  # checked on position tracks too


def _mutations():
    """(description, mutate(bytearray)) pairs that break one rule of motn.ksy each."""
    rec = _good_record()
    b2, b3, b4, b5 = struct.unpack_from("<4H", rec, 4)

    def setw(o, v):
        return lambda r: struct.pack_into("<H", r, o, v)

    def setb(o, v):
        return lambda r: r.__setitem__(o, v)

    return [
        ("block1 too long", setw(4, b2 + 2)),
        ("block2 offset below 14", setw(4, 12)),
        ("block3 offset below block2", setw(6, b2 - 1)),
        ("reserved channel bit", setw(12, 0x1C1)),
        ("block2 end", setw(6, b3 + 1)),
        ("block3 end", setw(8, b4 - 1)),
        ("frame above fc - 1", setb(b3, 10)),
        ("unused code bits", setb(b4 + 1, 0x01)),   # track 1 has 2 keys: low bits unused
        ("block4 end", setw(10, b5 + 2)),
        ("terminator missing", setw(12 + 4, 0x0A38)),
    ]


@pytest.mark.parametrize("what,mutate", _mutations(), ids=[m[0] for m in _mutations()])
def test_fast_path_rejects_what_the_spec_rejects(what, mutate):
    rec = bytearray(_good_record())
    mutate(rec)
    data = motn_file([("BAD", 0)], [bytes(rec)])
    root = spec.parse(data)
    ofs = root.entries[0].ofs_record
    with pytest.raises(Exception) as kinfo:
        spec.parse_record(root, ofs)
    kerr = spec.wrap_kaitai_error(kinfo.value)
    with pytest.raises(MotnError) as finfo:
        decode.decode_keyframed(data, ofs)
    ferr = finfo.value
    assert ferr.offset is not None and ofs <= ferr.offset <= len(data)
    assert ferr.field is not None
    if "ends early" in kerr.reason:  # the generated parser ran out of bytes inside block 1
        assert kerr.field == "channel_set.raw" and ferr.field == "channel_list.channel_sets"
    else:
        assert ferr.field == kerr.field


def test_damaged_record_raises_only_when_touched():
    good = _good_record()
    bad = bytearray(_good_record())
    b4 = struct.unpack_from("<H", bad, 8)[0]
    struct.pack_into("<H", bad, 8, b4 - 1)  # block 3 now overruns ofs_block4
    data = motn_file([("GOOD", 0), ("BAD", 1), ("BAD_ALIAS", 1), ("LAST", 2)], [good, bytes(bad), good])
    f = motn_kaitai.load(data)
    assert len(f["GOOD"].tracks) == 6
    with pytest.raises(MotnError) as info:
        f["BAD"].tracks
    err = info.value
    assert err.sequence == "BAD" and err.field == "keyframed_body.check_block3_end"
    # The offset is where block 3 really ends, one byte past the declared ofs_block4.
    assert err.offset == struct.unpack_from("<I", data, 8)[0] + len(good) + b4
    with pytest.raises(MotnError) as info:
        f["BAD_ALIAS"].sample()
    assert info.value.sequence == "BAD_ALIAS"
    # A damaged record keeps its bytes (to the next record start) so it can be written back.
    assert f["BAD"].record.raw == bytes(bad)
    assert f["GOOD"].record.raw is None
    assert len(f["LAST"].tracks) == 6 and len(f.records) == 3


def test_overlapping_and_out_of_file_records_are_damaged_not_fatal():
    a = _good_record()
    data = bytearray(motn_file([("A", 0), ("B", 1)], [a, a]))
    ofs_data = struct.unpack_from("<I", data, 8)[0]
    # B points 2 bytes into A: B is the damaged entry; A, intact, stays readable.
    struct.pack_into("<I", data, 0x28, 2)
    f = motn_kaitai.load(bytes(data))
    assert len(f["A"].tracks) == 6
    with pytest.raises(MotnError, match="middle") as info:
        f["B"].tracks
    assert info.value.offset == ofs_data + 2 and info.value.sequence == "B"
    assert f["B"].record not in f.records
    # A's blocks running past a record that checks as sound: A is the damaged one.
    b4 = struct.unpack_from("<H", data, ofs_data + 8)[0]
    struct.pack_into("<I", data, 0x28, len(a))
    data[ofs_data + b4] |= 0xC0  # key 0 of track 0 gets code 3: more block-5 words than A has
    f = motn_kaitai.load(bytes(data))
    assert len(f["B"].tracks) == 6
    with pytest.raises(MotnError, match="runs past") as info:
        f["A"].tracks
    assert info.value.offset == ofs_data and info.value.sequence == "A"
    assert f["A"].record.raw == bytes(data[ofs_data:ofs_data + len(a)])
    struct.pack_into("<I", data, 0x28, 10 ** 6)
    f = motn_kaitai.load(bytes(data))
    assert len(f["A"].tracks) == 6
    with pytest.raises(MotnError, match="past the end"):
        f["B"].tracks


def test_orphan_between_records_is_found():
    a, b = _good_record(10), _good_record(12)
    data = motn_file([("A", 0), ("C", 2)], [a, b, a])
    f = motn_kaitai.load(data)
    assert [r.data_ofs for r in f.records] == [0, len(a), len(a) + len(b)]
    (orphan,) = f.orphans
    assert orphan.frame_count == 12 and len(orphan.tracks) == 6
    assert f.trailer.startswith(b"Fri Nov 12")


def test_bad_tables_damage_only_their_entry():
    data = bytearray(motn_file([("ONE", 0), ("TWO", 0)], [_good_record()]))
    ptr = struct.unpack_from("<I", data, 4)[0]
    name_at = struct.unpack_from("<I", data, ptr)[0]
    data[name_at] = 0xE9  # not ASCII
    f = motn_kaitai.load(bytes(data))
    assert f.names == ["#0", "TWO"] and len(f["TWO"].tracks) > 0
    with pytest.raises(MotnError) as info:
        f[0].tracks
    assert info.value.field == "entry.name" and info.value.offset == name_at
    assert info.value.sequence == 0
    data = bytearray(motn_file([("ONE", 0), ("TWO", 0)], [_good_record()]))
    struct.pack_into("<I", data, 0x24, 4)  # extra offset inside the header
    f = motn_kaitai.load(bytes(data))
    assert len(f["TWO"].tracks) > 0
    with pytest.raises(MotnError) as info:
        f["ONE"].sample()
    assert info.value.field == "entry.ofs_extra" and info.value.offset == 0x24



def test_decode_many_equals_decode_keyframed(real_bytes):
    f = motn_kaitai.load(real_bytes)
    ofs_data = struct.unpack_from("<I", real_bytes, 8)[0]
    offsets = [ofs_data + r.data_ofs for r in f.records if r.kind == "keyframed"]
    many = filekeys.decode_many(real_bytes, offsets, with_values=True)
    for o, a in zip(offsets, many):
        b = decode.decode_keyframed(real_bytes, o)
        for name in ("bone", "slot", "key_offsets", "frames", "flags", "word_offsets", "words"):
            assert np.array_equal(getattr(a, name), getattr(b, name)), (hex(o), name)
        assert (a.end, a.frame_count) == (b.end, b.frame_count)
        assert np.array_equal(a.values(), b.values())
        assert all(np.array_equal(x, y) for x, y in zip(a.slopes(), b.slopes()))


@pytest.mark.parametrize("what,mutate", _mutations(), ids=[m[0] for m in _mutations()])
def test_decode_many_reports_the_same_errors(what, mutate):
    rec = bytearray(_good_record())
    mutate(rec)
    good = _good_record()
    data = motn_file([("A", 0), ("BAD", 1), ("C", 2)], [good, bytes(rec), good])
    root = spec.parse(data)
    offsets = [e.ofs_record for e in root.entries]
    a, bad, c = filekeys.decode_many(data, offsets)
    assert isinstance(a, decode.KeyTable) and isinstance(c, decode.KeyTable)
    assert isinstance(bad, MotnError)
    with pytest.raises(MotnError) as info:
        decode.decode_keyframed(data, offsets[1])
    assert (bad.field, bad.offset) == (info.value.field, info.value.offset)


def test_decode_all_then_sample_and_tracks(real_bytes):
    from motn_kaitai import evaluate
    lazy = motn_kaitai.load(real_bytes)
    batch = motn_kaitai.load(real_bytes)
    loader.decode_all(batch)
    assert all(r.is_decoded for r in batch.records if r.kind == "keyframed")
    assert not any(r.has_tracks for r in batch.records)
    for name in ("A_WALK_L_02", "AKI_DASU_MEMO_F"):
        assert np.array_equal(batch[name].sample(), lazy[name].sample())
        assert [t.words.tolist() for t in batch[name].tracks] == \
            [t.words.tolist() for t in lazy[name].tracks]
    recs = [r for r in batch.records if r.kind == "keyframed"]
    many = evaluate.sample_many(recs[:50])
    assert all(np.array_equal(x, evaluate.sample_record(r)) for x, r in zip(many, recs[:50]))


def test_bone_names(real):
    from motn_kaitai import bones
    walk = real["A_WALK_L_02"]
    named = {t.bone_id: t.bone_name for t in walk.tracks}
    assert named[0] == "Root" and named[29] == "LeftHandIKTarget"   # ShenmueDK: Right
    assert named[35] == "RightHandIKTarget"     # not 33, as ShenmueDK has it (tests/test_axes.py)
    assert bones.bone_name(33) is None and bones.bone_name(35, rig=0x10) is None
    # The right-hand IK target carries position channels like its mirror 29 does.
    assert {t.channel for t in walk.tracks if t.bone_id == 35} == {"pos"}


def _wide_counts_record(frame_count: int, bones, tracks) -> bytes:
    return keyframed_record(frame_count, bones, tracks, wide_counts=True)


@pytest.mark.parametrize("frame_count", [10, 300])
def test_wide_key_counts_match_the_generated_parser(frame_count):
    inner = [1, 2, 2, frame_count - 2]
    tracks = [(inner, [1, 2, 3, 1, 0, 1], [[1], [2, 3], [4, 5, 6], [7], [], [8]]),
              ([], [1, 1], [[9], [10]]), ([3], [2, 2, 2], [[11, 12], [13, 14], [15, 16]])]
    rec = _wide_counts_record(frame_count, [(0, 0x1C0)], tracks)
    data = motn_file([("WIDE", 0), ("NEXT", 1)], [rec, _good_record()])
    f = motn_kaitai.load(data)
    seq = f["WIDE"]
    assert seq.record.wide_key_counts and seq.frame_count == frame_count
    root = spec.parse(data)
    krec, _ = spec.parse_record(root, root.entries[0].ofs_record)
    ktracks = [ch for cs in krec.body.block1.channel_sets[:-1] for ch in cs.channels]
    for t, k in zip(seq.tracks, ktracks):
        assert t.frames.tolist() == [key.frame for key in k.keys]
        assert t.flags.tolist() == [key.code for key in k.keys]
        assert t.words.tolist() == [w for key in k.keys for w in key.words]
    assert seq.tracks[0].frames.tolist() == [0] + inner + [frame_count - 1]
    # decode_many takes such records on the one-by-one path, with the same result.
    table, _ = filekeys.decode_many(data, [e.ofs_record for e in root.entries])
    assert np.array_equal(table.words, seq.record.key_table.words)
    assert np.array_equal(table.frames, seq.record.key_table.frames)
    assert len(f["NEXT"].tracks) == 6


def test_decode_many_bounds_its_batch_on_overlapping_records(monkeypatch):
    """Many entries on the same bytes: the batch is split, results stay per record."""
    good = _good_record()
    data = motn_file([(f"S{i}", 0) for i in range(3)], [good])
    ofs = spec.parse(data).entries[0].ofs_record
    calls = []
    real_decode_file = filekeys.decode_file

    def counting(data, offsets):
        calls.append(len(offsets))
        return real_decode_file(data, offsets)

    monkeypatch.setattr(filekeys, "BATCH_MIN_WORK", 1)
    monkeypatch.setattr(filekeys, "decode_file", counting)
    many = filekeys.decode_many(data, [ofs] * 200)
    assert len(many) == 200 and all(isinstance(t, decode.KeyTable) for t in many)
    assert all(np.array_equal(t.words, many[0].words) for t in many)
    assert len(calls) > 2 and max(calls) < 200 and sum(calls) == 200  # smaller batches


def test_hinge_bones_bend_one_way(real):
    # The names of 7/14/28/34 rest on this: knees bend one way, elbows the other
    # (docs/SEMANTICS.md, "Bone names").
    seen: dict[str, list[float]] = {}
    for s in real.sequences:
        if s.kind == "sampled" and s.record.error is None:
            for t in s.tracks:
                if t.hinge:
                    seen.setdefault(t.bone_name, []).extend(t.values_in("deg").tolist())
    assert set(seen) == {"RightKnee", "LeftKnee", "RightElbow", "LeftElbow"}
    assert max(seen["RightKnee"] + seen["LeftKnee"]) < 0 < min(seen["RightElbow"] + seen["LeftElbow"])
