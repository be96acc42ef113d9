"""The writer: layout against the struct builder and the generated parser, validation, atomicity,
authoring in real units, and the lossless rebuild of the real file."""
from __future__ import annotations

import os
import struct

import numpy as np
import pytest

from motn_kaitai import MotnError, MotnFile, Record, Sequence, Track, spec, to_bytes, write
from motn_kaitai.authoring import encoded, keyframed_record, track_from_values
from motn_kaitai.writer import encode_record

from motn_struct import keyframed_record as struct_record
from motn_struct import motn_file as struct_file
from spec_model import model_from_spec


def raw_track(bone, channel, axis, frames, codes, words):
    codes = np.array(codes, dtype=np.uint8)
    return Track(bone_id=bone, channel=channel, axis=axis, frames=np.array(frames),
                 flags=codes, words=np.array(words, dtype=np.uint16),
                 word_offsets=np.concatenate(([0], np.cumsum(codes))))


def one_file(*records, names=None, **kw):
    names = names or [f"S{i}" for i in range(len(records))]
    return MotnFile(sequences=[Sequence(n, r) for n, r in zip(names, records)], **kw)


# --- layout --------------------------------------------------------------------------------

@pytest.mark.parametrize("frame_count", [5, 300])
def test_keyframed_record_matches_the_struct_builder(frame_count):
    last = frame_count - 1
    tracks = [raw_track(0, "pos", "x", [0, 2, 3, last], [1, 2, 3, 0], [1, 2, 3, 4, 5, 6]),
              raw_track(0, "rot", "z", [0, last], [0, 1], [7]),
              raw_track(9, "pos", "y", [0, 1, 1, last], [3, 0, 2, 1], [8, 9, 10, 11, 12, 13])]
    rec = Record("keyframed", frame_count, tracks=tracks)
    expected = struct_record(frame_count, [(0, 0x100 | 0x08), (9, 0x80)],
                             [([2, 3], [1, 2, 3, 0], [[1], [2, 3], [4, 5, 6], []]),
                              ([], [0, 1], [[], [7]]),
                              ([1, 1], [3, 0, 2, 1], [[8, 9, 10], [], [11, 12], [13]])])
    assert encode_record(rec) == expected


def test_whole_file_matches_the_struct_builder():
    last = 9
    rec_a = Record("keyframed", 10, tracks=[raw_track(3, "rot", "y", [0, 4, last], [1, 1, 1], [1, 2, 3])])
    rec_b = Record("keyframed", 10, tracks=[raw_track(0, "pos", "x", [0, last], [2, 0], [4, 5])])
    trailer = b"Fri Nov 12 16:10:23 1999\n".ljust(32, b"\0")
    model = MotnFile(sequences=[Sequence("A", rec_a), Sequence("B_LONGER", rec_b), Sequence("A2", rec_a)],
                     trailer=trailer, extra_blocks=[bytes(12)])
    for s in model.sequences:
        s.extra = model.extra_blocks[0]
    expected = struct_file([("A", 0), ("B_LONGER", 1), ("A2", 0)],
                           [encode_record(rec_a), encode_record(rec_b)], extra=bytes(12))
    assert to_bytes(model, strict=False) == expected
    # strict mode insists on the retail shape of extra blocks (>= 16 bytes, ending in u32 0)
    with pytest.raises(MotnError, match="extra block #0 is 12 bytes"):
        to_bytes(model)


def test_widths_and_alignment_bytes_seen_by_the_parser():
    def body(fc, n_tracks, n_inner, wide=False):
        tracks = [raw_track(0, c, a, [0] + [1] * n_inner + [fc - 1], [1] * (n_inner + 2),
                            list(range(n_inner + 2)))
                  for c, a in [("pos", "x"), ("pos", "y"), ("pos", "z")][:n_tracks]]
        data = to_bytes(one_file(Record("keyframed", fc, tracks=tracks, wide_key_counts=wide)))
        root = spec.parse(data)
        return root.entries[0].record

    r = body(300, 3, 2)   # block 2 ends at 12 + 4 + 3 = 19: odd, so one alignment byte
    assert r.body.has_u2_frames and getattr(r.body, "pad_block3", None) == 0 and r.body.ofs_block3 == 20
    r = body(300, 2, 2)   # 18: even, no byte
    assert getattr(r.body, "pad_block3", None) is None and r.body.ofs_block3 == 18
    r = body(255, 3, 2)   # u1 frames never align
    assert not r.body.has_u2_frames and r.body.ofs_block3 == 19
    r = body(300, 1, 256)  # more than 255 intermediate keys: u2 counts and bit 15
    assert r.has_wide_key_counts and r.frame_info == 0x8000 | 300
    assert list(r.body.num_inner_keys) == [256]
    assert body(300, 1, 255).has_wide_key_counts is False
    assert body(10, 1, 2, wide=True).has_wide_key_counts  # the model's flag is kept
    # 1 track: count at 16, block 3 from 17; 1 inner frame ends block 3 at 18, 1 code byte at 19:
    # odd, so block 5 takes an alignment byte; with 0 inner keys block 4 ends at 18, even.
    r = body(10, 1, 1)
    assert r.body.ofs_block4 == 18 and getattr(r.body, "pad_block5", None) == 0 and r.body.ofs_block5 == 20
    r = body(10, 1, 0)
    assert r.body.ofs_block4 == 17 and getattr(r.body, "pad_block5", None) is None and r.body.ofs_block5 == 18


def test_code_packing_is_msb_first():
    codes = [0, 1, 2, 3, 3, 2]
    words = list(range(sum(codes)))
    rec = Record("keyframed", 9, tracks=[raw_track(1, "rot", "x", [0, 1, 2, 3, 4, 8], codes, words)])
    data = encode_record(rec)
    ofs4 = struct.unpack_from("<H", data, 8)[0]
    assert data[ofs4:ofs4 + 2] == bytes([0b00011011, 0b11100000])


def test_shared_record_written_once_and_orphans_kept_in_order():
    shared = keyframed_record(4, [track_from_values(0, "pos", "y", [0, 3], [1.0, 2.0])])
    orphan = keyframed_record(2, [track_from_values(2, "rot", "x", [0, 1], [0.5, 0.25])])
    other = keyframed_record(3, [track_from_values(1, "pos", "x", [0, 2], [0.0, 1.0])])
    model = MotnFile(sequences=[Sequence("L", shared), Sequence("R", shared), Sequence("O", other)],
                     records=[shared, orphan, other])
    data = to_bytes(model)
    root = spec.parse(data)
    rel = [e.ofs_record_rel for e in root.entries]
    assert rel[0] == rel[1] == 0
    size_shared, size_orphan = len(encode_record(shared)), len(encode_record(orphan))
    assert rel[2] == size_shared + size_orphan
    back = model_from_spec(data)
    assert len(back.records) == 3 and back.orphans[0].tracks[0].bone_id == 2


def test_extra_blocks_by_identity_then_value():
    rec = keyframed_record(2, [])
    a = bytes(16)
    a_twin = bytes(bytearray(a))           # equal bytes, a separate block in the model
    b = bytes(12) + b"\x08\0\0\0" + bytes(4)
    model = MotnFile(sequences=[Sequence("X", rec, extra=a), Sequence("Y", rec, extra=a_twin),
                                Sequence("Z", rec, extra=bytes(bytearray(b))),
                                Sequence("W", rec, extra=bytes(bytearray(b)))],
                     extra_blocks=[a, a_twin])
    root = spec.parse(to_bytes(model))
    ofs = [e.ofs_extra for e in root.entries]
    base = 0x20 + 8 * 4
    assert ofs == [base, base + 16, base + 32, base + 32]  # Z and W equal by value: one block
    assert root.header.ofs_name_table == base + 32 + len(b)


def test_name_table_padding():
    rec = keyframed_record(1, [])
    for names in (["A"], ["AB"], ["ABC"], ["ABCD"]):
        data = to_bytes(one_file(*[rec] * len(names), names=names))
        root = spec.parse(data)
        assert root.header.ofs_data % 4 == 0
        end = root.ofs_names[-1] + len(names[-1]) + 1
        assert data[end:root.header.ofs_data] == bytes(root.header.ofs_data - end)
    # a model's own padding is kept as given (leniently; strict wants zeros to a 4-byte boundary)
    names_end = 0x20 + 8 + 16 + 4 + 2   # table, default extra block, one pointer, "A\0"
    assert names_end == 0x3E
    odd = one_file(rec, names=["A"], name_padding=bytes(4))
    with pytest.raises(MotnError, match="data section at 0x42") as info:
        to_bytes(odd)
    assert info.value.field == "name_strings.padding"
    assert spec.parse(to_bytes(odd, strict=False)).header.ofs_data == 0x42
    assert spec.parse(to_bytes(one_file(rec, names=["A"], name_padding=bytes(6)))).header.ofs_data == 0x44
    with pytest.raises(MotnError, match="name_padding of 2 bytes"):
        to_bytes(one_file(rec, names=["A"], name_padding=b"\0\1"))


# --- validation ----------------------------------------------------------------------------

def _bad(mutate):
    tracks = [track_from_values(0, "pos", "x", [0, 2, 5], [0.0, 1.0, 0.0]),
              track_from_values(3, "rot", "y", [0, 5], [0.0, 1.0])]
    rec = keyframed_record(6, tracks)
    model = one_file(rec, names=["WALK"])
    mutate(model, rec, tracks)
    return model


@pytest.mark.parametrize("mutate, message, field", [
    (lambda m, r, t: setattr(t[0], "frames", np.array([0, 4, 3, 5])) or setattr(t[0], "flags", np.array([1] * 4))
     or setattr(t[0], "words", np.zeros(4, dtype=np.uint16)) or setattr(t[0], "word_offsets", None),
     r"track 0 \(bone 0 pos.x\), key 2: frame 3 comes after frame 4", "track_frames.inner"),
    (lambda m, r, t: setattr(t[0], "frames", np.array([1, 2, 5])), r"track 0 .*key 0: the first key must be at frame 0", "track_frames.inner"),
    (lambda m, r, t: setattr(t[1], "frames", np.array([0, 4])), r"track 1 \(bone 3 rot.y\), key 1: the last key must be at frame 5", "track_frames.inner"),
    (lambda m, r, t: setattr(t[0], "frames", np.array([0, 9, 5])), r"key 1: frame 9 is outside 0..5", "track_frames.inner"),
    (lambda m, r, t: setattr(t[1], "bone_id", 128), r"bone id 128 is outside 0..127", "channel_set.bone_id"),
    (lambda m, r, t: setattr(t[1], "bone_id", 0) or setattr(t[1], "channel", "pos") or setattr(t[1], "axis", "x"),
     r"track 1 \(bone 0 pos.x\) repeats bone 0", "channel_set.raw"),
    (lambda m, r, t: r.tracks.reverse(), r"track 1 \(bone 0 pos.x\): bone 0 comes after bone 3", "channel_set.bone_id"),
    (lambda m, r, t: setattr(r, "frame_count", 0), r"frame count 0 is outside 1..32767", "record.frame_info"),
    (lambda m, r, t: setattr(r, "frame_count", 32768), r"frame count 32768 is outside", "record.frame_info"),
    (lambda m, r, t: setattr(m.sequences[0], "name", "WALK\0"), r"name .WALK.x00. has a NUL at 4", "entry.name"),
    (lambda m, r, t: setattr(m.sequences[0], "name", "WALK_\u00e9"), r"non-ASCII character at 5", "entry.name"),
    (lambda m, r, t: setattr(t[0], "words", np.array([0x7C00, 0x3C00, 0], dtype=np.uint16)),
     r"track 0 \(bone 0 pos.x\), key 0: word 0x7c00 is not a finite binary16", "key.words"),
    (lambda m, r, t: setattr(t[0], "words", t[0].words[:-1]), r"2 words, but the flag codes call for 3", "key.words"),
    (lambda m, r, t: setattr(t[0], "channel", "scale"), r"unknown channel/axis 'scale'", "channel_set.raw"),
    (lambda m, r, t: setattr(r, "rig_info", 0x8001), r"rig_info 0x8001 of a keyframed record", "record.rig_info"),
])
def test_validation_names_sequence_track_and_key(mutate, message, field):
    model = _bad(mutate)
    with pytest.raises(MotnError, match=message) as info:
        to_bytes(model)
    # a sequence is named by its name, or by its table position when the name is the problem
    assert info.value.sequence == (0 if field == "entry.name" else "WALK")
    assert info.value.field == field


def test_block_offsets_must_fit_u16():
    # 6 tracks of 6000 keys: block 3 alone is 6 * 5998 * 2 bytes, so block 5 lies beyond 0xffff.
    fc = 6000
    frames = np.arange(fc)
    tracks = [raw_track(0, c, a, frames, np.zeros(fc, dtype=np.uint8), [])
              for c in ("pos", "rot") for a in "xyz"]
    with pytest.raises(MotnError, match=r"block 5 at offset 0x[0-9a-f]+, beyond the u16") as info:
        to_bytes(one_file(Record("keyframed", fc, tracks=tracks), names=["BIG"]))
    assert info.value.field == "keyframed_body.ofs_block5" and info.value.sequence == "BIG"
    # the same record with 4 tracks still fits, and the parser reads it back
    data = to_bytes(one_file(Record("keyframed", fc, tracks=tracks[:4]), names=["BIG"]))
    assert spec.parse(data).entries[0].record.body.ofs_block5 <= 0xFFFF


def test_orphan_errors_name_the_orphan():
    orphan = Record("keyframed", 3, tracks=[raw_track(0, "pos", "x", [0, 1], [1, 1], [0, 0])])
    model = MotnFile(sequences=[], records=[orphan])
    with pytest.raises(MotnError, match="last key must be at frame 2") as info:
        to_bytes(model)
    assert info.value.sequence == "orphan record #0"


def test_too_many_entries():
    rec = keyframed_record(1, [])
    with pytest.raises(MotnError, match="4095 sequences"):
        to_bytes(MotnFile([Sequence(f"S{i}", rec) for i in range(4095)]))
    root = spec.parse(to_bytes(MotnFile([Sequence(f"S{i}", rec) for i in range(4094)])))
    assert root.header.attributes == 0xFFF and root.header.num_entries == 4094


def test_raw_records_must_agree_with_the_model():
    raw = struct.pack("<3HI2H", 2, 0x8000, 32, 0x80000000, 21, 0) + bytes(64)
    rec = Record("sampled", 2, rig_info=0x8000, raw=raw)
    assert encode_record(rec) == raw
    # raw that would not load back as this record is refused (issue 26): a frame length the
    # mask does not select, and bytes after the record's end (read back as an orphan)
    bad = struct.pack("<3HI2H", 2, 0x8000, 4, 0, 21, 0) + bytes(8)
    with pytest.raises(MotnError, match="len_frame is 4"):
        encode_record(Record("sampled", 2, rig_info=0x8000, raw=bad))
    with pytest.raises(MotnError, match="2 bytes after its end"):
        encode_record(Record("sampled", 2, rig_info=0x8000, raw=raw + b"\0\0"))
    rec.frame_count = 3
    with pytest.raises(MotnError, match="raw bytes start with frame count 2"):
        encode_record(rec)
    with pytest.raises(MotnError, match="raw is None"):
        encode_record(Record("prop", 2, rig_info=0xFFFF))


class _FailingSource:
    """A KeySource (model.KeySource) whose keys do not decode."""

    def __init__(self, data: bytes) -> None:
        self.data = data
        self.span = (0, len(data))

    def key_table(self):
        raise MotnError("block 3 overruns", field="keyframed_body.check_block3_end")

    def raw(self) -> bytes:
        return self.data


def test_damaged_record_is_written_from_raw():
    raw = struct.pack("<6H", 4, 0, 14, 15, 16, 16) + b"\xab\xcd"

    rec = Record("keyframed", 4, raw=raw, source=_FailingSource(raw))
    assert encode_record(rec) == raw and rec.error is not None
    # a damaged record's header fields are not checked: its raw bytes are what is written
    broken = Record("keyframed", 0, raw=b"\xff\xff", error=MotnError("unreadable"))
    assert encode_record(broken) == b"\xff\xff"


# --- atomic writes -------------------------------------------------------------------------

def test_failed_write_leaves_no_file(tmp_path):
    model = _bad(lambda m, r, t: setattr(r, "frame_count", 0))
    target = tmp_path / "out.motn"
    with pytest.raises(MotnError):
        write(model, target)
    assert list(tmp_path.iterdir()) == []


def test_failed_write_keeps_the_existing_file(tmp_path):
    target = tmp_path / "out.motn"
    target.write_bytes(b"previous contents")
    with pytest.raises(MotnError):
        write(_bad(lambda m, r, t: setattr(t[0], "bone_id", 200)), target)
    assert target.read_bytes() == b"previous contents"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.motn"]


def test_failure_during_replace_cleans_up(tmp_path, monkeypatch):
    target = tmp_path / "out.motn"
    target.write_bytes(b"previous contents")

    def broken_replace(src, dst):
        raise OSError("disk full")
    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError, match="disk full"):
        write(_bad(lambda m, r, t: None), target)
    assert target.read_bytes() == b"previous contents"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.motn"]


def test_write_replaces_and_keeps_mode(tmp_path):
    target = tmp_path / "out.motn"
    target.write_bytes(b"old")
    os.chmod(target, 0o640)
    model = _bad(lambda m, r, t: None)
    write(model, target)
    assert target.read_bytes() == to_bytes(model)
    assert target.stat().st_mode & 0o777 == 0o640


def test_write_to_file_object(tmp_path):
    import io
    model = _bad(lambda m, r, t: None)
    buf = io.BytesIO()
    write(model, buf)
    assert buf.getvalue() == to_bytes(model)


# --- authoring -----------------------------------------------------------------------------

def test_from_values_round_trips_encoded_values():
    values = [0.1, -1.2345, 2.0, 0.333]
    slopes = [0.0, 1.5, 1.5, 0.0]
    pos = Track.from_values(0, "pos", "y", [0, 3, 3, 9], values, slope_in=slopes,
                            slope_out=[0.0, 1.5, -2.25, 0.0])
    assert list(pos.flags) == [1, 2, 3, 1]
    angles = [0.0, np.pi / 2, -np.pi, 2.0]
    rot = Track.from_values(0, "rot", "x", [0, 2, 5, 9], angles)
    model = one_file(keyframed_record(10, [rot, pos]), names=["AUTHORED"])
    back = model_from_spec(to_bytes(model))["AUTHORED"].tracks
    assert [(t.channel, t.axis) for t in back] == [("pos", "y"), ("rot", "x")]
    assert np.array_equal(back[0].words, pos.words)
    value_words = back[0].words[np.cumsum(back[0].flags) - 1]
    assert np.array_equal(value_words.view(np.float16).astype(np.float64),
                          encoded(values, rotation=False))
    rot_words = back[1].words[np.cumsum(back[1].flags) - 1]
    assert np.array_equal(rot_words.view(np.float16).astype(np.float64) * 2 * np.pi,
                          encoded(angles, rotation=True))
    # pi/2 is a quarter turn, exactly 0.25 in binary16
    assert rot_words[1] == np.float16(0.25).view(np.uint16)


def test_rounding_is_nearest_even():
    ulp = 2.0 ** -10  # binary16 spacing in [1, 2)
    halfway_down = 1 + ulp / 2         # tie between 1 and 1+ulp: even mantissa is 1
    halfway_up = 1 + 3 * ulp / 2       # tie between 1+ulp and 1+2ulp: even is 1+2ulp
    just_above = 1 + ulp / 2 + 2 ** -30
    got = encoded([halfway_down, halfway_up, just_above], rotation=False)
    assert list(got) == [1.0, 1 + 2 * ulp, 1 + ulp]


def test_from_values_rejects_unstorable_values():
    with pytest.raises(MotnError, match=r"bone 0 pos.x\): key 1: value 70000.0 overflows binary16"):
        Track.from_values(0, "pos", "x", [0, 1], [0.0, 70000.0])
    with pytest.raises(MotnError, match="key 0: slope_in nan is not finite"):
        Track.from_values(0, "pos", "x", [0, 1], [0.0, 1.0], slope_in=[np.nan, 0.0])
    with pytest.raises(MotnError, match="key 1: code 1 has a flat tangent"):
        Track.from_values(0, "rot", "z", [0, 1], [0.0, 1.0], slope_in=[0.0, 1.0], codes=[1, 1])
    with pytest.raises(MotnError, match="key 0: code 2 stores one slope"):
        Track.from_values(0, "rot", "z", [0, 1], [0.0, 1.0], slope_in=[1.0, 0.0],
                          slope_out=[2.0, 0.0], codes=[2, 1])
    with pytest.raises(MotnError, match="key 1: code 0 stores nothing"):
        Track.from_values(0, "rot", "z", [0, 1], [0.0, 1.0], codes=[0, 0])
    with pytest.raises(MotnError, match="key 2: frame 1 comes after frame 3"):
        Track.from_values(0, "rot", "z", [0, 3, 1, 4], [0.0] * 4)
    # 65504 is the largest finite binary16; 65519 still rounds down to it
    assert Track.from_values(0, "pos", "x", [0, 1], [0.0, 65519.0]).words[-1] == 0x7BFF


def test_codes_chosen_from_encoded_slopes():
    t = Track.from_values(0, "pos", "x", [0, 1, 2, 3], [0.0] * 4,
                          slope_in=[0.0, 1e-9, 2.0, 2.0], slope_out=[0.0, 0.0, 2.0, 2.0001])
    # 1e-9 rounds to 0 in binary16; 2.0001 rounds to 2.0
    assert list(t.flags) == [1, 1, 2, 2]


# --- lossless ------------------------------------------------------------------------------

def test_real_file_rebuilds_byte_identical_from_the_spec_model(real_bytes):
    model = model_from_spec(real_bytes)
    assert to_bytes(model) == real_bytes           # strict: the retail file follows every convention


def test_rebuild_of_the_real_file_is_byte_identical(real_path, real_bytes, tmp_path):
    from motn_kaitai.writer import rebuild
    out = tmp_path / "rebuilt.bin"
    assert rebuild(real_path, out) == real_bytes
    assert out.read_bytes() == real_bytes


def test_the_real_file_is_laid_out_again_from_the_loaded_tracks(real_bytes):
    # A loaded, unedited model is written back as its file's bytes; the layout rules
    # still reproduce every record and the whole file from the decoded tracks alone.
    from motn_kaitai import load
    from motn_kaitai.writer import encode_model
    model = load(real_bytes)
    for rec in model.records:
        if rec.kind == "keyframed":
            assert encode_model(rec, strict=True) == rec.original
    model.trailer = bytes(model.trailer)  # an equal trailer is no edit
    assert model.unchanged_original() is real_bytes
    model.sequences[0].record.tracks[0].words[-1] ^= 0  # touched, not changed
    assert to_bytes(model) == real_bytes
    model._origin = None  # forget the file: lay everything out from the model
    for rec in model.records:
        rec._origin = None
    assert to_bytes(model) == real_bytes


def test_rebuild_keeps_what_strict_mode_would_refuse(tmp_path):
    # A file the parser accepts but the authoring rules do not: decreasing frames, an infinite
    # word, bones out of order, a short extra block and no build stamp. rebuild() keeps it all.
    from motn_kaitai.writer import rebuild
    tracks = [raw_track(7, "pos", "x", [0, 5, 3, 9], [1, 1, 1, 1], [0x7C00, 1, 2, 3]),
              raw_track(2, "rot", "y", [0, 9], [1, 1], [4, 5])]
    model = one_file(Record("keyframed", 10, tracks=tracks), names=["ODD"], trailer=b"",
                     extra_blocks=[bytes(8)])
    model.sequences[0].extra = model.extra_blocks[0]
    with pytest.raises(MotnError):
        to_bytes(model)
    src, out = tmp_path / "odd.bin", tmp_path / "out.bin"
    src.write_bytes(to_bytes(model, strict=False))
    rebuild(src, out)
    assert out.read_bytes() == src.read_bytes()


def test_load_gives_back_what_was_authored():
    from motn_kaitai import load
    values = [0.25, -1.0, 0.7, 0.1]
    s_in = [0.0, 3.0, 2.0, 0.0]
    s_out = [0.0, 3.0, -1.0, 0.0]
    rot = Track.from_values(4, "rot", "z", [0, 3, 3, 11], values, s_in, s_out)
    pos = Track.from_values(4, "pos", "x", [0, 11], [1.5, 1.5])
    model = one_file(keyframed_record(12, [rot, pos], rig=0xD), names=["MINE"])
    back = load(to_bytes(model))["MINE"]
    assert (back.frame_count, back.rig, back.kind) == (12, 0xD, "keyframed")
    t_pos, t_rot = back.tracks
    assert np.array_equal(t_rot.values, encoded(values, rotation=True))
    assert np.array_equal(t_rot.slope_in, encoded(s_in, rotation=True))
    assert np.array_equal(t_rot.slope_out, encoded(s_out, rotation=True))
    assert np.array_equal(t_rot.frames, [0, 3, 3, 11]) and list(t_rot.flags) == [1, 2, 3, 1]
    assert np.array_equal(t_pos.values, [1.5, 1.5]) and t_pos.bone_id == 4


# --- arbitrary (possibly invalid) raw tracks: MotnError or an exact round trip, nothing else ----

from hypothesis import event, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


CORRUPTIONS = ["frame out of range", "first frame", "decreasing", "code 4", "extra word",
               "inf word", "bone 128", "wrong offsets", "one key"]


@st.composite
def raw_track_lists(draw):
    """1-3 valid tracks (bones ascending), each possibly broken in one way."""
    fc = draw(st.sampled_from([1, 3, 256]))
    tracks = []
    bones = sorted(draw(st.lists(st.sampled_from([0, 5, 127]), min_size=1, max_size=3, unique=True)))
    for bone in bones:
        n_inner = draw(st.integers(0, 5))
        frames = [0, *sorted(draw(st.lists(st.integers(0, fc - 1), min_size=n_inner,
                                           max_size=n_inner))), fc - 1]
        codes = draw(st.lists(st.integers(0, 3), min_size=len(frames), max_size=len(frames)))
        words = draw(st.lists(st.sampled_from([0, 0x3C00, 0x8001, 0x1234]), min_size=sum(codes),
                              max_size=sum(codes)))
        offsets = list(np.concatenate(([0], np.cumsum(codes))))
        broken = draw(st.one_of(st.none(), st.sampled_from(CORRUPTIONS)))
        if broken == "frame out of range" and n_inner:
            frames[1] = fc
        elif broken == "first frame":
            frames[0] = 1
        elif broken == "decreasing" and n_inner and frames[1]:
            frames[1], frames[2] = frames[1], frames[1] - 1
        elif broken == "code 4":
            codes[0] = 4
        elif broken == "extra word":
            words.append(0)
        elif broken == "inf word" and words:
            words[0] = 0x7C00
        elif broken == "bone 128":
            bone = 128
        elif broken == "wrong offsets":
            offsets[-1] += 1
        elif broken == "one key":
            frames, codes, words, offsets = frames[:1], codes[:1], words[:codes[0]], offsets[:2]
        event(f"broken: {broken}")
        tracks.append(Track(bone_id=bone, channel="pos", axis=draw(st.sampled_from("xyz")),
                            frames=np.array(frames, dtype=np.int64),
                            flags=np.array(codes, dtype=np.int64),
                            words=np.array(words, dtype=np.int64),
                            word_offsets=draw(st.sampled_from([None, np.array(offsets)]))))
    return fc, tracks


@settings(max_examples=150, deadline=None)
@given(raw_track_lists(), st.booleans())
def test_property_any_tracks_are_an_error_or_round_trip(drawn, strict):
    from motn_kaitai.validate import check_keys
    fc, tracks = drawn
    # the writer checks keys with the one validator: what it rejects, the writer rejects
    # with the same error (block-1 checks of bones and channels may come first)
    try:
        check_keys(tracks, fc, strict=strict)
        verdict = None
    except MotnError as exc:
        verdict = exc
    model = one_file(Record("keyframed", fc, tracks=tracks), names=["T"])
    try:
        data = to_bytes(model, strict=strict)
    except MotnError as exc:
        assert exc.sequence == "T"
        if exc.field not in ("channel_set.raw", "channel_set.bone_id"):
            assert verdict is not None and (exc.reason, exc.field) == (verdict.reason, verdict.field)
        event(f"rejected: {exc.field}")
        return
    assert verdict is None
    event("written")
    back = model_from_spec(data)["T"].tracks
    assert len(back) == len(tracks)
    for got, track in zip(back, tracks):
        assert np.array_equal(got.frames, track.frames) and np.array_equal(got.flags, track.flags)
        assert np.array_equal(got.words, track.words) and got.bone_id == track.bone_id


def test_the_authoring_example_in_the_docs_runs(tmp_path, monkeypatch):
    import re
    from pathlib import Path
    text = (Path(__file__).resolve().parent.parent / "docs" / "WRITING.md").read_text()
    section = text.split("## Authoring a file from values", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "WRITING.md", "exec"), {})
    from motn_kaitai import load
    m = load(tmp_path / "mine.motn")
    assert m.names == ["MY_TURN", "MY_TURN_ALIAS"] and m[0].record is m[1].record
    turn = next(t for t in m[0].tracks if t.channel == "rot")
    assert turn.values[-1] == encoded([np.pi], rotation=True)[0]
    assert np.isclose(turn.values[-1], np.pi, atol=1e-3)


def test_rebuild_carries_a_damaged_record_as_is(tmp_path):
    from motn_kaitai import generate, load
    from motn_kaitai.writer import rebuild
    data = bytearray(to_bytes(generate(0, num_random=2)))
    entry = next(e for e in spec.parse(bytes(data)).entries if e.name == "GEN_STEPS")
    word = struct.unpack_from("<H", data, entry.ofs_record + 12)[0]
    struct.pack_into("<H", data, entry.ofs_record + 12, word | 1)   # a reserved block-1 bit
    damaged = bytes(data)
    with pytest.raises(MotnError, match="check_reserved_bits"):
        load(damaged)["GEN_STEPS"].tracks
    assert rebuild(damaged, tmp_path / "out.bin") == damaged
    assert (tmp_path / "out.bin").read_bytes() == damaged


# --- the key-table path (records without Track objects) -------------------------------------

def _table_copy(table, **changes):
    from motn_kaitai.decode import KeyTable
    fields = {name: np.array(getattr(table, name)) for name in
              ("bone", "slot", "key_offsets", "frames", "flags", "word_offsets", "words")}
    for name, change in changes.items():
        change(fields[name])
    return KeyTable(table.frame_count, **fields)


def _encoded_both_ways(table, rig_info: int, strict: bool):
    """encode_model of the record given as a key table, and given as tracks over it."""
    from motn_kaitai.model import tracks_from_table
    from motn_kaitai.writer import encode_model
    out = []
    for as_tracks in (False, True):
        rec = Record("keyframed", table.frame_count, rig_info=rig_info)
        if as_tracks:  # as the model holds them (the setter would refuse a broken track)
            rec._tracks = tracks_from_table(table, rig_info)
        else:
            rec._tracks = None
            rec.provide_key_table(table)
        try:
            out.append(encode_model(rec, sequence="S", strict=strict))
        except MotnError as exc:
            out.append(str(exc))
    return out


@pytest.mark.parametrize("strict", [True, False])
def test_key_table_path_writes_and_refuses_what_the_track_path_does(strict):
    """A record without Track objects (loaded or packed) is checked on its key table with
    whole-array rules; every broken rule sends it down the track path, so the bytes and
    the error (naming the first broken track and key) are the same either way."""
    from motn_kaitai import decode, load, validate
    tracks = [raw_track(3, "pos", "x", [0, 2, 5, 9], [1, 2, 3, 0], [1, 2, 3, 4, 5, 6]),
              raw_track(3, "rot", "z", [0, 9], [0, 1], [7]),
              raw_track(9, "pos", "y", [0, 1, 1, 9], [3, 0, 2, 1], [8, 9, 10, 11, 12, 13])]
    data = to_bytes(one_file(Record("keyframed", 10, rig_info=2, tracks=tracks)))
    rec = load(data).records[0]
    table = decode.decode_keyframed(data, rec.span[0])
    k, same, word = 1, 0, 0  # inner keys k and k + 1; tracks same and same + 1 share a bone

    def at(j, v):
        return lambda a: a.__setitem__(j, v)
    cases = {  # name: (changes, breaks the strict rules, breaks the loose ones)
        "as loaded": ({}, False, False),
        "first frame": ({"frames": at(0, 1)}, True, True),
        "last frame": ({"frames": at(3, table.frame_count)}, True, True),
        "frames decrease": ({"frames": lambda a: a.__setitem__(slice(k, k + 2),
                                                               [table.frame_count - 1, 1])},
                            True, False),
        "code 4": ({"flags": at(0, 4)}, True, True),
        "codes and words": ({"flags": at(word, 0)}, True, True),
        "bone 200": ({"bone": at(0, 200)}, True, True),
        "bones descend": ({"bone": lambda a: a.__setitem__(slice(None), 127 - a)}, True, False),
        "slot repeated": ({"slot": lambda a: a.__setitem__(same + 1, a[same])}, True, True),
        "slot 6": ({"slot": at(0, 6)}, True, True),
        "infinite word": ({"words": at(0, 0x7C00)}, True, False),
    }
    for name, (changes, strict_breaks, loose_breaks) in cases.items():
        t = _table_copy(table, **changes)
        breaks = strict_breaks if strict else loose_breaks
        assert validate.table_keeps_rules(t, table.frame_count, strict=strict) is not breaks, name
        if name == "slot 6":
            continue  # no track can say it (a decoded or packed table never holds it)
        via_table, via_tracks = _encoded_both_ways(t, rec.rig_info, strict)
        assert via_table == via_tracks, name
        assert isinstance(via_table, str) is breaks, (name, via_table)
        if breaks:
            assert "track " in via_table, (name, via_table)
    assert _encoded_both_ways(table, rec.rig_info, strict)[0] == rec.original
