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


# --- issue 15: no silent loss of bytes (points 6-8) --------------------------------------------

def _rebuilt(data: bytes, touch: bool = False, strict: bool = False) -> bytes:
    f = motn_kaitai.load(data)
    if touch:
        for s in f.sequences:
            try:
                s.tracks
            except MotnError:
                pass
    return motn_kaitai.to_bytes(f, strict=strict)


def _mutated_files() -> dict[str, bytes]:
    """The mutation classes the attack found not rebuilding byte for byte."""
    base = _three()
    ofs_table, ofs_names, ofs_data = _tables(base)
    out = {}
    d = bytearray(base)
    struct.pack_into("<H", d, ofs_data, 0x100)        # a record's frame word set to 0x100
    out["frame word 0x100"] = bytes(d)
    d = bytearray(base)
    struct.pack_into("<I", d, ofs_table + 8 + 4, 1)   # an entry's extra offset set to 1
    out["extra offset 1"] = bytes(d)
    d = bytearray(base)
    d[ofs_table + 8:ofs_table + 12] = d[ofs_table:ofs_table + 4]   # B re-pointed at A's record
    out["entry re-pointed"] = bytes(d)
    cut = ofs_data + len(_rec(4)) + 10
    d = bytearray(base[:cut])
    struct.pack_into("<I", d, 16, cut)                 # truncated, len_file patched
    out["truncated, length patched"] = bytes(d)
    d = bytearray(base)
    a = _rec(4)
    d[ofs_data + len(a):ofs_data + len(a) + len(a)] = a   # A's bytes copied over B's
    out["record copied over another"] = bytes(d)
    d = bytearray(base)
    p0, p1 = struct.unpack_from("<2I", d, ofs_names)
    struct.pack_into("<2I", d, ofs_names, p1, p0)      # names in another order than pointers
    out["name pointers swapped"] = bytes(d)
    d = bytearray(base)
    struct.pack_into("<I", d, ofs_names + 4, struct.unpack_from("<I", d, ofs_names)[0] + 1)
    out["name pointer into a name"] = bytes(d)
    return out


@pytest.mark.parametrize("case", list(_mutated_files()))
@pytest.mark.parametrize("touch", [False, True])
def test_a_loaded_file_rebuilds_byte_for_byte(case, touch):
    # Issue 15 point 6: 50 of 152 mutated real files that load accepted did not rebuild
    # byte-identically. The model now carries its file's bytes until it is edited.
    data = _mutated_files()[case]
    motn_kaitai.load(data)  # the loader accepts each of them
    assert _rebuilt(data, touch) == data


def _with(record: bytes) -> bytes:
    ok = keyframed_record(3, [(0, 0x08)], [([1], [1, 1, 1], [[1], [2], [3]])])
    return motn_file([("X", 0), ("OK", 1)], [record, ok], extra=bytes(16))


def _seven() -> dict[str, bytes]:
    from seeds import prop_record, sampled_record
    two = struct.pack("<H", 5)   # a 2-byte prop record: the next record starts with 0xffff
    after = struct.pack("<6H", 0xFFFF, 0xFFFF, 0x3C00, 0, 1, 0) + prop_record(4, 1)[12:]
    ok = keyframed_record(3, [(0, 0x08)], [([1], [1, 1, 1], [[1], [2], [3]])])
    return {
        "keyframed, frame count 0": _with(keyframed_record(0, [(0, 0x08)], [([], [1, 1], [[1], [2]])])),
        "sampled, frame count 0": _with(sampled_record(0, 32)),
        "prop, frame count 0": _with(prop_record(0, 1)),
        "a bone split over two block-1 words": _with(
            keyframed_record(3, [(0, 0x100), (0, 0x80)], [([], [1, 1], [[1], [2]])] * 2)),
        "a 2-byte prop record": motn_file([("P2", 0), ("P", 1), ("OK", 2)], [two, after, ok],
                                          extra=bytes(16)),
    }


@pytest.mark.parametrize("case", list(_seven()))
@pytest.mark.parametrize("strict", [False, True])
def test_records_the_writer_cannot_lay_out_are_carried(case, strict):
    # Issue 15 point 7: loaded, no damaged sequence, yet to_bytes(strict=False) refused them.
    data = _seven()[case]
    f = motn_kaitai.load(data)
    assert f["OK"].tracks
    assert _rebuilt(data, strict=strict) == data
    assert _rebuilt(data, touch=True, strict=strict) == data


def test_writing_does_not_depend_on_what_was_touched_first():
    # Issue 15 point 8: a frame count set to 0 (A_WALK_L_02 in the real file) made to_bytes
    # fail untouched and succeed once the damaged record had been decoded.
    data = bytearray(_three())
    struct.pack_into("<H", data, _tables(data)[2] + len(_rec(4)), 0)   # B's frame count
    data = bytes(data)
    untouched = motn_kaitai.load(data)
    touched = motn_kaitai.load(data)
    try:
        touched["B"].tracks
    except MotnError:
        pass
    for strict in (False, True):
        assert motn_kaitai.to_bytes(untouched, strict=strict) == data
        assert motn_kaitai.to_bytes(touched, strict=strict) == data
    # With an edit the file is laid out again, from the model: the damaged record as it was.
    touched["A"].tracks[0].words[0] = 9
    out = motn_kaitai.to_bytes(touched, strict=False)
    assert out != data and len(out) == len(data)
    again = motn_kaitai.load(out)
    assert again["A"].tracks[0].words[0] == 9
    assert again["B"].record.original == motn_kaitai.load(data)["B"].record.original


# --- issue 15: one format, one answer (point 9) ------------------------------------------------

def _name_cases() -> dict[str, bytes]:
    base = _three()
    ofs_table, ofs_names, ofs_data = _tables(base)
    first = struct.unpack_from("<I", base, ofs_names)[0]
    out = {}
    d = bytearray(base)
    d[first] = 0xC1                                              # a non-ASCII byte in A's name
    out["non-ASCII byte"] = bytes(d)
    for label, ptr in [("pointer past EOF", len(base) + 100), ("pointer into a name", first + 1),
                       ("pointer into the table", ofs_table + 2), ("pointer into data", ofs_data + 4)]:
        d = bytearray(base)
        struct.pack_into("<I", d, ofs_names + 4, ptr)
        out[label] = bytes(d)
    d = bytearray(base)
    last = struct.unpack_from("<I", base, ofs_names + 8)[0]
    d[last:ofs_data] = b"Z" * (ofs_data - last)                  # no NUL before the data section
    out["no NUL before the data"] = bytes(d)
    return out


@pytest.mark.parametrize("case", list(_name_cases()))
def test_both_parsers_judge_damaged_names_alike(case):
    # Issue 15 point 9: the numpy path marked such an entry damaged while parser="kaitai"
    # rejected the file or read whatever bytes it found. Both now apply checks.check_name.
    import harness
    import properties
    data = _name_cases()[case]
    a = harness.exercise(data)
    b = harness.exercise(data, parser="kaitai")
    assert a.loaded and not properties.disagreement(a, b)
    damaged = sorted(a.damaged)
    assert len(damaged) == 1 and a.names[damaged[0]] == f"#{damaged[0]}"
    assert a.damaged[damaged[0]].field in ("motn.ofs_names", "entry.name")
    assert a.rebuild_difference is None and b.rebuild_difference is None


# --- issue 15: audit judges every entry (point 11) ---------------------------------------------

@pytest.mark.parametrize("back", [32, 4, 2])
def test_audit_judges_an_entry_pointing_into_the_trailer(back):
    # Issue 15 point 11: audit said ok (it never parsed that entry) while list said damaged.
    from motn_kaitai.audit import audit
    good = motn_file([("A", 0), ("B", 1)], [_rec(4), _rec(5)], extra=bytes(16))
    assert audit(good).ok
    data = bytearray(good)
    ofs_table, _, ofs_data = _tables(data)
    struct.pack_into("<I", data, ofs_table + 8, len(data) - back - ofs_data)
    data = bytes(data)
    with pytest.raises(MotnError):
        motn_kaitai.load(data)["B"].tracks
    report = audit(data)
    assert not report.ok
    assert any(d.start == len(data) - back and "trailer" in d.reason for d in report.damaged)


def test_a_failing_case_can_be_explained():
    # A campaign found a failing case and then crashed saving it: properties.explain was
    # lost. Every property's failure text must be printable.
    import harness
    import mutators
    import properties
    m = mutators.Mutation(_three(), "intact", set(), set(), False)
    out = harness.exercise(m.data)
    out.rebuild_difference = "1 of the first 3 bytes differ"
    text = properties.explain(m, out, ["rebuild not byte-identical"])
    assert text.splitlines()[:2] == ["intact", "rebuild not byte-identical"]
    assert "rebuild: 1 of the first 3 bytes differ" in text
