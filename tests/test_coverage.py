"""Every byte explained: extra data, sampled and prop records, orphans, trailer, and the audit."""
from __future__ import annotations

import math
import struct
from collections import Counter

import numpy as np
import pytest

from motn_kaitai import MotnError, spec
from motn_kaitai.audit import audit
from motn_kaitai.cli import main as cli_main
from motn_kaitai.kinds import (ANGLE_TO_RADIANS, decode_kind, decode_prop, decode_sampled, encode_kind,
                               sampled_columns)
from motn_kaitai.model import frame_tracks
from motn_kaitai.spec import Motn

from motn_struct import keyframed_record, motn_file

TRAILER = 32
END_BLOCK = b"\0" * 12 + b"\0\0\0\0"  # block header + the end command (opcode 0)


# ---- struct-built pieces (laid out from docs/FORMAT.md, independent of the spec) ----

def half(x: float) -> int:
    return struct.unpack("<H", struct.pack("<e", x))[0]


def sampled_record(frames: list[list[int]], rig: int = 0, mask: int = 0) -> bytes:
    """frames: per frame, its first u16 words (root position, root angles, then the masked
    bones'); each frame is padded with zero words to the length the 48-bit mask selects."""
    n = len(sampled_columns(mask))
    head = struct.pack("<HHHIHH", len(frames), 0x8000 | rig, 2 * n, mask & 0xFFFFFFFF, mask >> 32, 0)
    return head + b"".join(struct.pack(f"<{n}H", *f, *[0] * (n - len(f))) for f in frames)


def prop_record(frame_count: int, nodes: list[dict]) -> bytes:
    """nodes: dicts with 'scales' (list of (x, y, z) or None), 'angles' (3 lists or None),
    'angle' (3 ints), 'pos' (3 floats)."""
    n = frame_count + 1
    ofs = 12 + 32 * len(nodes)
    records, arrays = b"", b""
    for node in nodes:
        ofs_scales = 0
        if node.get("scales") is not None:
            ofs_scales = ofs
            arrays += b"".join(struct.pack("<3e", *s) for s in node["scales"])
            ofs += 6 * n
        rec = struct.pack("<H3H", ofs_scales, *(half(1.0),) * 3)
        for axis in range(3):
            samples = node["angles"][axis]
            ofs_angles = 0
            if samples is not None:
                ofs_angles = ofs
                arrays += struct.pack(f"<{n}h", *samples)
                ofs += 2 * n
            rec += struct.pack("<Hh", ofs_angles, node["angle"][axis])
        rec += b"".join(struct.pack("<HH", 0, half(p)) for p in node["pos"])
        assert len(rec) == 32
        records += rec
    return struct.pack("<6H", frame_count, 0xFFFF, half(1.0), 0, len(nodes), 0) + records + arrays


def extra_block(commands: list[bytes], events: list[tuple[int, int, int, bytes]] | None,
                tail: bytes = b"") -> bytes:
    """Header, commands, then either the end word or the event-list word, events and the zero word."""
    out = struct.pack("<3I", 0x121, 0, 0) + b"".join(commands)
    if events is None:
        return out + b"\0\0\0\0"
    out += b"\x08\0\0\0" + b"".join(struct.pack("<HBB", f, t, p) + arg for f, t, p, arg in events)
    return out + tail + (b"" if tail else b"\0\0\0\0")


def simple_keyframed(frame_count: int = 10, value: int = 0x3C00) -> bytes:
    return keyframed_record(frame_count, [(0, 0x1C0)],
                            [([4], [1, 2, 1], [[value], [1, value], [value]])] * 3)


# ---- the real file ----

@pytest.fixture(scope="module")
def real(real_bytes):
    return spec.parse(real_bytes)


@pytest.fixture(scope="module")
def real_report(real_bytes):
    return audit(real_bytes)


def test_real_file_audit_explains_every_byte(real_report, real_bytes):
    r = real_report
    assert r.ok, r.format()
    assert r.unexplained == [] and r.conflicts == [] and r.damaged == []
    assert r.explained_bytes == len(real_bytes) and r.coverage == 1.0
    assert sum(r.by_structure.values()) == len(real_bytes)
    assert r.items["keyframed records"] == 1300
    assert r.items["sampled records"] == 9 and r.items["prop records"] == 17
    assert r.by_structure["header"] + r.by_structure["header padding"] == 0x20
    assert r.by_structure["trailer"] == TRAILER
    assert r.by_structure["name padding"] == 2
    assert "100.00 % explained" in r.format()
    d = r.to_dict()
    assert d["ok"] and d["unexplained_bytes"] == 0 and len(d["orphan_records"]) == 7


def test_real_file_orphans_are_the_unreferenced_records(real, real_report):
    referenced = {e.ofs_record_rel for e in real.entries}
    base = real.header.ofs_data
    orphans = real_report.orphan_records
    assert len(orphans) == 7 and not set(orphans) & referenced
    # docs/FORMAT.md gives them as absolute offsets.
    assert [base + o for o in orphans] == [0x32AF0, 0x33FB2, 0xB0426, 0xC2A7C, 0xC2CE6, 0xC2E8E, 0xE46D4]
    # The spec's own data-section walk finds the same chain.
    walked = [r.ofs_record - base for r in real.data_section.records]
    assert len(walked) == 1326
    assert set(walked) == referenced | set(orphans)
    assert real.data_section.trailer.text == "Fri Nov 12 16:10:23 1999\n"


def test_real_file_extra_region_tiles_and_blocks_parse(real, real_report):
    blocks = real.extra_data.blocks
    starts = [b.ofs_block for b in blocks]
    assert starts[0] == real.ofs_extra_region
    assert set(starts) == {e.ofs_extra for e in real.entries}  # every block referenced
    assert all(a.ofs_end == b.ofs_block for a, b in zip(blocks, blocks[1:]))
    assert blocks[-1].ofs_end == real.header.ofs_name_table
    ends = Counter("end" if b.commands[-1].is_end else "events" for b in blocks)
    assert ends == {"end": 111, "events": 833}
    complete = sum(b.is_complete for b in blocks)
    assert (len(blocks), complete) == (944, 939)
    assert (real_report.extra_complete, real_report.extra_with_tail) == (939, 5)
    for b in blocks:
        if b.is_complete and b.commands[-1].is_event_list:
            assert b.events[-1].is_terminator and b.events[-1].ofs_end == b.ofs_end


def _spec_event_sizes() -> dict[int, int]:
    """The argument size motn.ksy gives each event type (types it does not know left out)."""
    from io import BytesIO
    from kaitaistruct import KaitaiStream
    sizes = {}
    for t in range(256):
        event = Motn.ExtraEvent(0, KaitaiStream(BytesIO(bytes([1, 0, t, 0]) + bytes(12))), None, None)
        if event.is_known_type:
            sizes[t] = event.len_arg
    return sizes


def test_real_every_known_event_size_is_backed_by_a_complete_block(real):
    sizes = _spec_event_sizes()
    seen_complete, seen_tail = set(), set()
    for b in real.extra_data.blocks:
        if b.commands[-1].is_event_list:
            types = {e.event_type for e in b.events if not e.is_terminator}
            (seen_complete if b.is_complete else seen_tail).update(types)
            if not b.is_complete:
                assert b.events[-1].event_type not in sizes
    # Each size the spec states occurs in a block whose events end exactly at its end.
    assert set(sizes) == seen_complete
    assert len(sizes) == 25 and set(sizes.values()) == {0, 4, 8, 12}


def test_real_walk_events_look_like_footsteps(real):
    walk = next(e for e in real.entries if e.name == "A_WALK_L_02")
    block = walk.extra
    assert block.ofs_block == 0x31D4 and block.is_complete
    events = [(e.frame, e.event_type, e.param, e.arg) for e in block.events[:-1]]
    assert events == [(0, 4, 5, b"\0\0\0\x01"), (18, 4, 5, b"\x01\0\0\x01")]


def _next_record_starts(records, file_len: int) -> dict[int, int]:
    """Each record's offset mapped to where the next one (or the trailer) starts."""
    starts = [r.ofs_record for r in records] + [file_len - TRAILER]
    return dict(zip(starts, starts[1:]))


def test_real_sampled_records_size_formula(real, real_bytes):
    records = real.data_section.records
    nxt = _next_record_starts(records, len(real_bytes))
    sampled = [r for r in records if r.kind == Motn.RecordKind.sampled]
    assert len(sampled) == 9
    for r in sampled:
        fc, rig, stride = struct.unpack_from("<3H", real_bytes, r.ofs_record)
        raw = real_bytes[r.ofs_record:nxt[r.ofs_record]]
        assert len(raw) == 0x0E + (fc & 0x7FFF) * stride
        view = decode_sampled(raw)
        assert view.len_record == len(raw) and view.words.shape == (fc, stride // 2)
        # The mask's bones select exactly the frame's words (hinges 7/14/28/34 one word each).
        assert 2 * len(view.columns) == stride == 2 * r.body.num_words
        assert view.bone_ids in ([31, 32, 34, 36], [1, 5, 7, 9, 12, 14, 16, 18, 21, 25, 26, 28, 30,
                                                    31, 32, 34, 36])
        assert 0.9 < float(np.median(view.root_position[:, 1])) < 1.3  # hip height in metres
        # The generated parser resolves the same columns: its per-bone angles are our words.
        frame = r.body.frames[-1]
        got = [w for b in frame.bones if b.mask.is_present for w in b.angles]
        assert got == view.words[-1, 6:].view(np.int16).tolist()
        assert list(frame.root_rotation) == view.words[-1, 3:6].view(np.int16).tolist()
        assert encode_kind(view) == raw
        # As int16 angles the columns are smooth (median step under 1 degree per frame).
        step = np.abs((np.diff(view.values("deg")[3:], axis=1) + 180) % 360 - 180)
        assert float(np.median(step)) < 1.0


def test_real_prop_records_size_formula(real, real_bytes):
    records = real.data_section.records
    nxt = _next_record_starts(records, len(real_bytes))
    props = [r for r in records if r.kind == Motn.RecordKind.prop]
    assert len(props) == 17
    steps: list[float] = []
    for r in props:
        a = r.ofs_record
        fc = struct.unpack_from("<H", real_bytes, a)[0]
        num_nodes = struct.unpack_from("<H", real_bytes, a + 8)[0]
        size = 12 + 32 * num_nodes
        for k in range(num_nodes):
            node = struct.unpack_from("<16H", real_bytes, a + 12 + 32 * k)
            size += (6 if node[0] else 0) * (fc + 1) + sum(2 * (fc + 1) for i in (4, 6, 8) if node[i])
        assert nxt[a] - a == size
        view = decode_prop(real_bytes[a:nxt[a]])
        assert view.len_record == size and len(view.nodes) == num_nodes
        for node in view.nodes:
            rot = node.rotations
            assert rot.shape == (fc + 1, 3) and np.all(np.abs(rot) <= math.pi + 1e-9)
            for samples in node.angle_arrays:
                if samples is not None:
                    steps.extend(np.abs(np.angle(np.exp(1j * np.diff(samples)))))
    # As 16-bit angles the arrays are smooth: a few degrees per frame, across wrap-around.
    moving = np.degrees([s for s in steps if s > 0])
    assert len(moving) > 1000
    assert float(np.median(moving)) < 2 and float(np.max(moving)) < 90


# ---- struct-built files ----

def test_sampled_record_decodes_struct_built():
    # Bones 5 (three angles) and 7 (a hinge: one angle): 6 + 3 + 1 words per frame.
    mask = (1 << 5) | (1 << 7)
    frames = [[half(0.5), half(1.25), half(-2.0), 0x4000, 0, 0xC000, 1, 2, 3, 0x2000],
              [half(0.0), half(1.0), half(3.0), 0, 0, 0, 4, 5, 6, 0xE000]]
    raw = sampled_record(frames, rig=0xD, mask=mask)
    v = decode_sampled(raw, frame_count=2)
    assert (v.frame_count, v.rig, v.len_frame, v.mask, v.bone_ids) == (2, 0xD, 20, mask, [5, 7])
    assert [(c.bone_id, c.channel, c.axis, c.hinge) for c in v.columns][5:] == [
        (0, "rot", "z", False), (5, "rot", "x", False), (5, "rot", "y", False), (5, "rot", "z", False),
        (7, "rot", "z", True)]
    assert v.root_position.tolist() == [[0.5, 1.25, -2.0], [0.0, 1.0, 3.0]]
    deg = v.values("deg")
    assert deg[3:6, 0].tolist() == [90.0, 0.0, -90.0] and deg[9].tolist() == [45.0, -45.0]
    assert deg[6:9, 1].tolist() == pytest.approx([a * 360 / 65536 for a in (4, 5, 6)])
    assert v.values("rev")[9].tolist() == [0.125, -0.125]
    tracks = frame_tracks(v)
    assert len(tracks) == 10 and tracks[9].hinge and tracks[9].bone_id == 7
    assert tracks[6].values_in("deg").tolist() == pytest.approx([1 * 360 / 65536, 4 * 360 / 65536])
    assert tracks[0].encoding == "binary16" and tracks[0].values.tolist() == [0.5, 0.0]
    assert encode_kind(v) == raw
    v.set_values(9, [math.pi / 2, -math.pi])  # radians in, 16-bit turns out
    assert v.words[:, 9].tolist() == [0x4000, 0x8000]
    assert decode_sampled(encode_kind(v)).values("deg")[9].tolist() == [90.0, -180.0]
    assert decode_kind(raw).len_frame == 20
    with pytest.raises(MotnError):
        decode_sampled(raw, frame_count=3)
    with pytest.raises(MotnError) as info:
        decode_sampled(raw[:-1], base=0x100)  # one byte short
    assert info.value.field == "sampled_body.frames" and info.value.offset == 0x100 + len(raw) - 1
    bad = bytearray(raw)
    struct.pack_into("<H", bad, 4, 18)  # len_frame no longer matches the mask's 10 words
    with pytest.raises(MotnError) as info:
        decode_sampled(bytes(bad), base=0x200)
    assert info.value.field == "sampled_body.check_len_frame" and info.value.offset == 0x204
    data = _file([bytes(bad)])
    with pytest.raises(Exception) as caught:  # the generated parser rejects it at the same field
        spec.parse_record(spec.parse(data), struct.unpack_from("<I", data, 8)[0])
    assert spec.wrap_kaitai_error(caught.value).field == "sampled_body.check_len_frame"


def test_prop_record_decodes_struct_built():
    fc = 3
    ys = [0, 0x4000, -0x8000, 0x2000]  # 0, 90, -180, 45 degrees
    raw = prop_record(fc, [
        {"scales": [(1.0, 1.0, 1.0), (1.5, 1.0, 0.5), (2.0, 1.0, 1.0), (1.0, 1.0, 1.0)],
         "angles": [None, ys, None], "angle": [0x4000, 0, -0x8000], "pos": [0.25, 1.5, -3.0]},
        {"scales": None, "angles": [[1, 2, 3, 4], [5, 6, 7, 8], [0, 0, 0, 0]], "angle": [0, 0, 0],
         "pos": [0.0, 0.0, 0.0]},
    ])
    v = decode_prop(raw, frame_count=fc)
    assert v.len_record == len(raw) and len(v.nodes) == 2
    n0, n1 = v.nodes
    assert n0.scales.tolist()[1] == [1.5, 1.0, 0.5]
    assert n0.angle.tolist() == pytest.approx([math.pi / 2, 0.0, -math.pi])
    assert n0.angle_arrays[0] is None and n0.angle_arrays[2] is None
    assert n0.angle_arrays[1].tolist() == pytest.approx([0.0, math.pi / 2, -math.pi, math.pi / 4])
    assert n0.rotations[:, 0].tolist() == pytest.approx([math.pi / 2] * 4)  # constant where no array
    assert n0.position.tolist() == [0.25, 1.5, -3.0]
    assert n1.scales is None
    still = decode_prop(prop_record(fc, [{"scales": None, "angles": [None] * 3, "angle": [0x4000, 0, 0],
                                          "pos": [0, 0, 0]}])).nodes[0]
    assert still.rotations.shape == (fc + 1, 3) and still.rotations[:, 0].tolist() == [math.pi / 2] * 4
    d = v.to_dict()
    assert d["kind"] == "prop" and d["nodes"][0]["animated_axes"] == ["y"]
    assert d["nodes"][0]["has_scale_array"] and not d["nodes"][1]["has_scale_array"]
    # Tracks: per node pos, rot, scale x/y/z, one key per sample (frames 0..fc).
    tracks = frame_tracks(v)
    assert len(tracks) == 18 and {t.node_index for t in tracks} == {0, 1}
    assert all(t.bone_id == -1 and t.bone_name is None and t.num_keys == fc + 1 for t in tracks)
    assert [(t.channel, t.axis) for t in tracks[:9]] == [(c, a) for c in ("pos", "rot", "scale")
                                                          for a in "xyz"]
    assert tracks[1].values.tolist() == [1.5] * 4 and tracks[1].constant
    assert tracks[4].values_in("deg").tolist() == pytest.approx([0.0, 90.0, -180.0, 45.0])
    assert tracks[3].values.tolist() == pytest.approx([math.pi / 2] * 4) and tracks[3].constant
    assert tracks[6].values.tolist() == [1.0, 1.5, 2.0, 1.0] and not tracks[6].constant
    assert v.values("deg").shape == (18, fc + 1)
    assert encode_kind(v) == raw
    # Changing data: an angle array appears where the node had a constant, and is written.
    v.set_values(1, "rot", "z", [0.0, 0.5, 1.0, 0.5], unit="rev")
    v.set_values(1, "scale", "y", [1.0, 2.0, 3.0, 4.0])
    v.set_values(0, "pos", "x", 0.75)
    w = decode_prop(encode_kind(v))
    # 16-bit turns wrap: half a turn reads back as -180 degrees, a whole turn as 0.
    assert w.nodes[1].angle_arrays[2].tolist() == pytest.approx([0.0, -math.pi, 0.0, -math.pi])
    assert w.nodes[1].scales[:, 1].tolist() == [1.0, 2.0, 3.0, 4.0] and w.nodes[1].scales[0, 0] == 1.0
    assert w.nodes[0].position.tolist() == [0.75, 1.5, -3.0]
    with pytest.raises(MotnError, match="position"):
        v.set_values(0, "pos", "y", [0.0, 1.0, 0.0, 0.0])
    assert n1.rotations[:, 1].tolist() == pytest.approx([a * ANGLE_TO_RADIANS for a in (5, 6, 7, 8)])
    assert decode_kind(simple_keyframed()) is None


def test_prop_array_offset_mismatch_is_rejected_by_name():
    raw = bytearray(prop_record(1, [{"scales": None, "angles": [[1, 2], None, None], "angle": [0, 0, 0],
                                     "pos": [0, 0, 0]}]))
    struct.pack_into("<H", raw, 12 + 8, struct.unpack_from("<H", raw, 12 + 8)[0] + 2)  # x angles offset
    with pytest.raises(MotnError) as info:
        decode_prop(bytes(raw))
    assert info.value.field == "prop_angle_array.check_start"


def _file(records, entries=None, extra=END_BLOCK):
    entries = entries or [(f"R{i}", i) for i in range(len(records))]
    return motn_file(entries, records, extra=extra)


def test_struct_built_file_audit_is_complete():
    records = [simple_keyframed(), sampled_record([[1, 2, 3, 4]] * 3),
               prop_record(2, [{"scales": None, "angles": [[1, 2, 3], None, None], "angle": [0, 0, 0],
                                "pos": [0, 0, 0]}])]
    data = _file(records)
    r = audit(data)
    assert r.ok, r.format()
    assert r.by_structure["keyframed records"] + r.by_structure.get("alignment bytes", 0) == len(records[0])
    assert r.by_structure["sampled records"] == len(records[1])
    assert r.by_structure["prop records"] == len(records[2])
    assert r.by_structure["sequence table"] == 8 * 3
    assert r.by_structure["extra: block headers"] == 12 and r.by_structure["extra: commands"] == 4
    assert r.by_structure["trailer"] == TRAILER and r.orphan_records == []
    assert r.trailer_text == "Fri Nov 12 16:10:23 1999\n"


def test_orphan_record_is_found_and_listed():
    records = [simple_keyframed(), simple_keyframed(12, 0x4000), simple_keyframed(8)]
    data = _file(records, entries=[("A", 0), ("C", 2)])
    r = audit(data)
    assert r.ok, r.format()
    assert r.orphan_records == [len(records[0])]
    assert r.items["keyframed records"] == 3
    root = spec.parse(data)
    assert len(root.data_section.records) == 3


def test_damaged_record_is_reported_and_the_rest_still_reads():
    good = simple_keyframed()
    # Block 1 shortened by one word (the terminator) while the header offsets are kept.
    ofs2 = struct.unpack_from("<H", good, 4)[0]
    bad = good[:ofs2 - 2] + good[ofs2:]
    records = [bad, simple_keyframed(12), sampled_record([[1, 2, 3]] * 2)]
    data = _file(records)
    r = audit(data)
    assert not r.ok
    assert len(r.damaged) == 1
    dmg = r.damaged[0]
    base = struct.unpack_from("<I", data, 8)[0]
    assert (dmg.start, dmg.end) == (base, base + len(bad))
    assert dmg.structure == "record"
    # The reason names the sequence, the record and the failing check.
    assert "'R0'" in dmg.reason and f"0x{base:x}" in dmg.reason and "check_" in dmg.reason
    assert [(s, e) for s, e, _ in r.unexplained] == [(base, base + len(bad))]
    # Everything else is still attributed.
    assert r.items["keyframed records"] == 1 and r.items["sampled records"] == 1
    assert r.explained_bytes == len(data) - len(bad)
    assert "DAMAGED record" in r.format()


def test_unknown_event_type_becomes_an_opaque_tail():
    known = extra_block([b"\x14\x06\0\0"], [(0, 4, 5, b"\0\0\0\1"), (3, 0x0D, 1, b"")])
    unknown = extra_block([], [(2, 4, 5, b"\1\0\0\1"), (5, 0x99, 0, b"")], tail=b"\xAA" * 6 + b"\0" * 6)
    data = motn_file([("A", 0), ("B", 0)], [simple_keyframed()], extra=known + unknown)
    # motn_file points every entry at the first block; point B at the second.
    data = bytearray(data)
    struct.pack_into("<I", data, 0x20 + 8 + 4, 0x20 + 16 + len(known))
    data = bytes(data)
    root = spec.parse(data)
    a, b = (e.extra for e in root.entries)
    assert a.is_complete and [c.opcode for c in a.commands] == [0x14, 8]
    assert [(e.frame, e.event_type) for e in a.events] == [(0, 4), (3, 0x0D), (0, 0)]
    assert not b.is_complete and b.events[-1].event_type == 0x99
    assert len(b.tail) == 12 and b.ofs_end == root.header.ofs_name_table
    r = audit(data)
    assert r.ok, r.format()
    assert (r.extra_complete, r.extra_with_tail) == (1, 1)
    assert r.by_structure["extra: opaque tails"] == 12
    assert r.tail_types == {"event type 0x99": 1}


def test_garbage_and_nonzero_padding_are_unexplained():
    data = bytearray(_file([simple_keyframed()]))
    ofs_data = struct.unpack_from("<I", data, 8)[0]
    names_end = data.rindex(b"R0\0") + 3
    if names_end < ofs_data:
        data[names_end] = 0x55
    data[0x15] = 1  # header padding
    r = audit(bytes(data))
    assert not r.ok
    whys = [w for _, _, w in r.unexplained]
    assert any("header padding" in w for w in whys)
    assert any("name padding" in w for w in whys) == (names_end < ofs_data)


def test_overlapping_records_are_conflicts():
    # A sampled record whose only frame is itself a valid 14-byte sampled record (0 frames);
    # a second entry points at that frame, so its bytes are claimed twice, inconsistently.
    inner = sampled_record([[1, 2, 3]])[:0x0E]
    inner = struct.pack("<H", 0) + inner[2:]
    outer = struct.pack("<HHHIHH", 1, 0x8000, len(inner), 1 << 7, 0, 0) + inner  # hinge 7: 7 words
    data = bytearray(_file([outer], entries=[("OUTER", 0), ("INNER", 0)]))
    struct.pack_into("<I", data, 0x20 + 8, 0x0E)  # INNER -> the frame
    r = audit(bytes(data))
    assert not r.ok and len(r.conflicts) == 1
    s, e, first, second = r.conflicts[0]
    base = struct.unpack_from("<I", data, 8)[0]
    assert (s, e) == (base + 0x0E, base + 0x1C)
    assert "OUTER" not in first and "sampled records" in first and "sampled records" in second


def test_bad_header_is_reported_not_raised():
    data = bytearray(_file([simple_keyframed()]))
    struct.pack_into("<I", data, 0x10, len(data) + 4)  # wrong len_file
    r = audit(bytes(data))
    assert not r.ok and r.damaged and r.unexplained_bytes == len(data)
    assert "len_file" in r.damaged[0].reason


def audit_main(argv: list[str]) -> int:
    """``motn audit ARGS`` in process (``python -m motn_kaitai audit`` runs the same)."""
    return cli_main(["audit", *argv])


def test_main_exit_codes(tmp_path, capsys):
    good = tmp_path / "good.bin"
    good.write_bytes(_file([simple_keyframed()]))
    assert audit_main([str(good)]) == 0
    assert "100.00 % explained" in capsys.readouterr().out
    bad = tmp_path / "bad.bin"
    bad.write_bytes(bytes(_file([simple_keyframed()]))[:-1])
    assert audit_main([str(bad)]) == 1
    assert audit_main([str(tmp_path / "missing.bin")]) == 2
    assert "motn: error:" in capsys.readouterr().err


def test_loaded_sequences_expose_decoded_kinds(real_path):
    from motn_kaitai import load
    f = load(real_path)
    props = [s for s in f if s.kind == "prop"]
    sampled = [s for s in f if s.kind == "sampled"]
    assert props and sampled
    for s in props:
        assert s.sampled is None
        assert s.prop.len_record == len(s.record.raw)  # the record's bytes end where it ends
        assert s.prop.frame_count == s.frame_count
    for s in sampled:
        assert s.prop is None and s.sampled.len_record == len(s.record.raw)
    assert f["A_WALK_L_02"].prop is None and f["A_WALK_L_02"].sampled is None


def test_damaged_prop_record_raises_naming_the_sequence():
    from motn_kaitai import load
    raw = bytearray(prop_record(1, [{"scales": None, "angles": [[1, 2], None, None], "angle": [0, 0, 0],
                                     "pos": [0, 0, 0]}]))
    struct.pack_into("<H", raw, 12 + 28, 6)  # a position array offset: layout unknown
    f = load(_file([bytes(raw)], entries=[("PROP", 0)]))
    with pytest.raises(MotnError) as info:
        f["PROP"].prop
    assert info.value.sequence == "PROP"
    assert info.value.field == "prop_node_arrays.check_position_array"


def test_audit_reports_every_truncation_without_raising():
    data = _file([simple_keyframed(), sampled_record([[1, 2, 3]] * 2)])
    assert not audit(b"").ok
    for n in range(1, len(data)):
        r = audit(data[:n])
        assert not r.ok and r.explained_bytes < n
        assert r.unexplained or r.conflicts or r.damaged
    assert audit(data).ok


def test_non_ascii_name_is_unexplained():
    data = bytearray(_file([simple_keyframed()], entries=[("NAME", 0)]))
    data[data.index(b"NAME")] = 0xC9
    r = audit(bytes(data))
    assert not r.ok and any("not ASCII" in why for _, _, why in r.unexplained)
