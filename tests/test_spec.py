"""The generated Python parser of motn.ksy, on the real file and on struct-built files."""
from __future__ import annotations

import struct

import pytest

from motn_kaitai import MotnError, spec
from motn_kaitai.spec import Motn

from motn_struct import keyframed_record, motn_file

TRAILER_LEN = 32


def _walk_tracks(body):
    for channel_set in body.block1.channel_sets[:-1]:
        yield from channel_set.channels


@pytest.fixture(scope="module")
def real(real_bytes):
    return spec.parse(real_bytes)


def test_real_file_table_counts(real, real_bytes):
    assert real.header.len_file == len(real_bytes)
    assert real.header.num_entries == 1559
    assert real.header.attributes_high == 0
    names = [e.name for e in real.entries]
    assert len(names) == 1559 and len(set(names)) == 1559
    assert names[:2] == ["ERROR", "ERROR_1"]
    assert "A_WALK_L_02" in names
    assert len({e.ofs_record_rel for e in real.entries}) == 1319


def test_real_file_record_kinds_and_exact_consumption(real, real_bytes):
    first = {}
    for e in real.entries:
        first.setdefault(e.ofs_record, e)
    kinds = {}
    ends = {}
    for ofs in first:
        record, end = spec.parse_record(real, ofs)
        kinds[record.kind.name] = kinds.get(record.kind.name, 0) + 1
        if record.kind == Motn.RecordKind.keyframed:
            ends[ofs] = end
    assert kinds == {"keyframed": 1293, "sampled": 9, "prop": 17}

    # Block 5 of each keyframed record ends exactly where the next record starts:
    # a referenced one, or unreferenced keyframed ones that lead to it.
    starts = sorted(first) + [len(real_bytes) - TRAILER_LEN]
    next_start = dict(zip(starts, starts[1:]))
    direct = via_orphans = 0
    orphans = set()
    for ofs, end in ends.items():
        if end == next_start[ofs]:
            direct += 1
            continue
        via_orphans += 1
        while end != next_start[ofs]:
            assert end < next_start[ofs], f"record at 0x{ofs:x} overruns the next record"
            orphan, orphan_end = spec.parse_record(real, end)
            assert orphan.kind == Motn.RecordKind.keyframed
            orphans.add(end)
            end = orphan_end
    assert (direct, via_orphans, len(orphans)) == (1288, 5, 7)


def test_real_walk_record_shape(real):
    walk = next(e for e in real.entries if e.name == "A_WALK_L_02")
    rec = walk.record
    assert rec.num_frames == 37
    body = rec.body
    tracks = list(_walk_tracks(body))
    assert len(tracks) == body.num_tracks
    # Track order is bone by bone, then px py pz rx ry rz; bones ascend.
    bones = [t.bone_id for t in tracks]
    assert bones == sorted(bones)
    root_py = next(t for t in tracks if t.bone_id == 0 and t.channel == Motn.ChannelKind.pos
                   and t.axis == Motn.Axis.y)
    frames = [k.frame for k in root_py.keys]
    assert frames[0] == 0 and frames[-1] == 36
    assert frames == sorted(frames)
    for k in root_py.keys:
        assert len(k.words) == k.code
        if k.code:
            assert k.value_word == k.words[-1]


def test_struct_built_file_u1_frames():
    rec = keyframed_record(
        10, [(0, 0x1C0), (5, 0x38)],
        [([3, 5], [1, 2, 3, 0], [[0x3C00], [1, 2], [3, 4, 5], []]),
         ([], [1, 1], [[6], [7]]), ([], [0, 0], [[], []]),
         ([4], [3, 2, 1], [[8, 9, 10], [11, 12], [13]]), ([], [1, 1], [[14], [15]]),
         ([], [1, 1], [[16], [17]])])
    data = motn_file([("ONE", 0), ("ONE_ALIAS", 0)], [rec])
    m = spec.parse(data)
    assert [e.name for e in m.entries] == ["ONE", "ONE_ALIAS"]
    assert m.entries[0].ofs_record_rel == m.entries[1].ofs_record_rel == 0
    r = m.entries[0].record
    assert r.kind == Motn.RecordKind.keyframed and r.num_frames == 10
    b = r.body
    assert b.num_tracks == 6 and b.block1.num_bones == 2
    t0 = b.block1.channel_sets[0].channels[0]
    assert (t0.bone_id, t0.channel, t0.axis, t0.i_track) == (0, Motn.ChannelKind.pos, Motn.Axis.x, 0)
    assert [k.frame for k in t0.keys] == [0, 3, 5, 9]
    assert [k.code for k in t0.keys] == [1, 2, 3, 0]
    assert [k.words for k in t0.keys] == [[0x3C00], [1, 2], [3, 4, 5], []]
    k2 = t0.keys[2]
    assert (k2.slope_in_word, k2.slope_out_word, k2.value_word) == (3, 4, 5)
    k1 = t0.keys[1]
    assert (k1.slope_in_word, k1.slope_out_word, k1.value_word) == (1, 1, 2)
    assert t0.keys[3].value_word is None
    rx = b.block1.channel_sets[1].channels[0]
    assert (rx.bone_id, rx.channel, rx.axis, rx.i_track) == (5, Motn.ChannelKind.rot, Motn.Axis.x, 3)
    assert [k.frame for k in rx.keys] == [0, 4, 9]


def test_struct_built_file_u2_frames_with_alignment():
    # 3 tracks: block 2 has 3 bytes from an even offset, so u2 frames need one pad byte.
    rec = keyframed_record(300, [(1, 0x38)],
                           [([100, 299], [1, 1, 1, 1], [[1], [2], [3], [4]]),
                            ([256], [1, 1, 1], [[5], [6], [7]]),
                            ([], [1, 1], [[8], [9]])])
    ofs2, ofs3 = struct.unpack_from("<2H", rec, 4)
    assert ofs3 == ofs2 + 4  # 3 counts + the alignment byte
    m = spec.parse(motn_file([("LONG", 0)], [rec]))
    b = m.entries[0].record.body
    assert b.has_u2_frames and b.pad_block3 == 0
    assert [[k.frame for k in t.keys] for t in b.block1.channel_sets[0].channels] == \
        [[0, 100, 299, 299], [0, 256, 299], [0, 299]]


def _damaged_record_error(rec: bytes) -> MotnError:
    m = spec.parse(motn_file([("BAD", 0)], [rec]))
    with pytest.raises(Exception) as info:
        m.entries[0].record
    return spec.wrap_kaitai_error(info.value, sequence="BAD")


def test_block1_terminator_off_block2_offset_fails_named():
    rec = bytearray(keyframed_record(10, [(0, 0x1C0)], [([], [1, 1], [[1], [2]])] * 3))
    struct.pack_into("<H", rec, 4, struct.unpack_from("<H", rec, 4)[0] + 2)  # ofs_block2 too far
    err = _damaged_record_error(bytes(rec))
    assert err.sequence == "BAD"
    assert err.field == "channel_list.check_block1_end"
    assert "terminator" in err.reason


def test_block_overrun_fails_named():
    rec = bytearray(keyframed_record(10, [(0, 0x1C0)], [([4], [1, 1, 1], [[1], [2], [3]])] * 3))
    ofs4 = struct.unpack_from("<H", rec, 8)[0]
    struct.pack_into("<H", rec, 8, ofs4 - 1)  # block 3 now overruns ofs_block4
    err = _damaged_record_error(bytes(rec))
    assert err.field == "keyframed_body.check_block3_end"


def test_file_length_is_validated():
    data = motn_file([("ONE", 0)], [keyframed_record(2, [(0, 0x08)], [([], [1, 1], [[1], [2]])])])
    with pytest.raises(MotnError) as info:
        spec.parse(data + b"\0")
    assert info.value.field == "file_header.len_file"
