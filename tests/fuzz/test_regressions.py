"""Regression tests for what the fuzzers found; each input is built by code from
the minimized case (no pasted bytes)."""
from __future__ import annotations

import struct

import pytest

import motn_kaitai
from motn_kaitai import MotnError

from motn_struct import keyframed_record, motn_file


def _rec(frames: int) -> bytes:
    return keyframed_record(frames, [(0, 0x1C0)], [([1], [1, 2, 1], [[1], [2, 3], [4]])] * 3)


def _three() -> bytes:
    """Three records, one entry each."""
    return motn_file([("A", 0), ("B", 1), ("C", 2)], [_rec(4), _rec(5), _rec(6)])


def _tables(data: bytes) -> tuple[int, int, int]:
    return struct.unpack_from("<3I", data, 0)


def _decodes(seq) -> None:
    assert len(seq.tracks) == 3
    seq.sample()


def test_name_pointer_damage_keeps_the_file_loading():
    # tools/fuzz: "local damage stopped the load: entry.name" (a name pointer past the names).
    data = bytearray(_three())
    ofs_names = _tables(data)[1]
    struct.pack_into("<I", data, ofs_names + 4, len(data) - 1)
    f = motn_kaitai.load(bytes(data))
    assert f.names == ["A", "#1", "C"]
    _decodes(f["A"]), _decodes(f["C"])
    with pytest.raises(MotnError) as info:
        f[1].tracks
    assert (info.value.field, info.value.sequence, info.value.offset) == ("motn.ofs_names", 1, ofs_names + 4)


def test_extra_offset_damage_keeps_the_file_loading():
    # tools/fuzz: "local damage stopped the load: entry.ofs_extra" (0xffffffff written there).
    data = bytearray(_three())
    ofs_table = _tables(data)[0]
    struct.pack_into("<I", data, ofs_table + 8 + 4, 0xFFFFFFFF)
    f = motn_kaitai.load(bytes(data))
    _decodes(f["A"]), _decodes(f["C"])
    with pytest.raises(MotnError) as info:
        f["B"].sample()
    assert info.value.field == "entry.ofs_extra" and info.value.offset == ofs_table + 12


@pytest.mark.parametrize("delta", [1, 6, 14])
def test_pointer_into_the_middle_of_a_record_blames_only_the_pointer(delta):
    # tools/fuzz: "untouched entry broke: keyframed_body.keys" / "record": entry C pointed
    # at A's start + delta cut A short, so the intact A was reported as overrunning.
    data = bytearray(_three())
    ofs_table = _tables(data)[0]
    struct.pack_into("<I", data, ofs_table + 16, delta)
    f = motn_kaitai.load(bytes(data))
    _decodes(f["A"]), _decodes(f["B"])
    with pytest.raises(MotnError) as info:
        f["C"].tracks
    assert info.value.sequence == "C"
    assert info.value.field in ("entry.ofs_record_rel", "entry.record")


def test_pointer_into_a_sampled_record_followed_by_an_orphaned_prop():
    # tools/fuzz #4674: "untouched entry broke: record". P's pointer moved 4 bytes into
    # the sampled record S, so the prop after S became unreferenced; S's chain ended on
    # that prop (extent unknown) and S was cut short at the bogus start.
    from seeds import prop_record, sampled_record
    records = [_rec(4), sampled_record(3, 32), prop_record(4, 2), _rec(6)]
    data = bytearray(motn_file([("A", 0), ("S", 1), ("P", 2), ("C", 3)], records))
    ofs_table = _tables(data)[0]
    s_rel = struct.unpack_from("<I", data, ofs_table + 8)[0]
    struct.pack_into("<I", data, ofs_table + 16, s_rel + 4)
    f = motn_kaitai.load(bytes(data))
    assert f["S"].record.error is None and f["S"].record.raw == bytes(records[1])
    assert len(f["S"].tracks) == 16  # a sampled record's tracks: bone 31's mask, 16 words a frame
    assert f["S"].sample().shape == (16, 3)
    _decodes(f["A"]), _decodes(f["C"])
    with pytest.raises(MotnError, match="middle") as info:
        f["P"].tracks
    assert info.value.sequence == "P" and info.value.field == "entry.ofs_record_rel"


def test_pointer_into_a_record_whose_successor_is_damaged():
    # tools/fuzz #33748: "untouched entry broke: keyframed_body.keys". The sampled record
    # after A was damaged (frame count bit flipped) and S's pointer moved 16 bytes into A:
    # A's chain no longer reached a known start, so the bogus start cut A short.
    from seeds import sampled_record
    records = [_rec(4), sampled_record(3, 32), _rec(6)]
    data = bytearray(motn_file([("A", 0), ("S", 1), ("C", 2)], records))
    ofs_table, _, ofs_data = _tables(data)
    s_abs = ofs_data + len(records[0])
    data[s_abs] ^= 0x01
    struct.pack_into("<I", data, ofs_table + 8, 16)
    f = motn_kaitai.load(bytes(data))
    _decodes(f["A"]), _decodes(f["C"])
    with pytest.raises(MotnError, match="middle") as info:
        f["S"].tracks
    assert info.value.offset == ofs_data + 16
