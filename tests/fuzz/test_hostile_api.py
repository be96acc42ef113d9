"""Issue 26 (hostile input, round three), the editing API: wrong types are TypeError,
wrong values ValueError (or MotnError) naming the argument or field, checked when set,
never at write time (point 8); an edit never loses or invents data (points 2 and 6,
API form). Inputs are built by code; everything goes through the public API."""
from __future__ import annotations

import math

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai import MotnError

import seeds
import surfaces


def _track():
    f = motn_kaitai.load(seeds.struct_built())
    return f["WALK_L"].record.tracks[1]  # keys at frames 0, 11


def _long_prop() -> motn_kaitai.MotnFile:
    """A prop record of 0x7fff frames and two constant nodes: one angle array fits below
    offset 0xffff, the next one would start past it."""
    return motn_kaitai.load(_file_with(seeds.prop_record(0x7FFF, 2)))


def _file_with(record: bytes) -> bytes:
    from motn_struct import motn_file
    return motn_file([("ONE", 0)], [record], extra=b"\0" * 16)


@pytest.mark.parametrize("call, error", [
    (lambda t: t.insert_key(1, frame=1.5), TypeError),
    (lambda t: t.insert_key(1, frame="3"), TypeError),
    (lambda t: t.insert_key(1, frame=np.float64(2.0)), TypeError),
    (lambda t: t.insert_key(1, frame=True), TypeError),
    (lambda t: t.insert_key(1, frame=5, value="1"), TypeError),
    (lambda t: t.insert_key(1, frame=5, slope_in=[1.0]), TypeError),
    (lambda t: t.with_key(0, value="1"), TypeError),
    (lambda t: t.with_key(0, slope_out=b"1"), TypeError),
    (lambda t: t.with_key(0, frame=1.0), TypeError),
    (lambda t: t.with_key(0, frame=2 ** 70), ValueError),
    (lambda t: t.with_key(0, frame=-(2 ** 70)), ValueError),
    (lambda t: t.insert_key(1, frame=2 ** 64), ValueError),
    (lambda t: t.insert_key(1, frame=-1), ValueError),
    (lambda t: t.with_key(1, frame=0x8000), ValueError),
    (lambda t: t.with_key(0, value=math.nan), ValueError),
    (lambda t: t.insert_key(1, frame=4, value=math.inf), ValueError),
    (lambda t: t.with_key(0, unit="grad"), ValueError),
])
def test_key_edits_check_their_arguments(call, error):
    t = _track()
    before = (t.frames.tolist(), t.flags.tolist(), t.words.tolist())
    with pytest.raises(error):
        call(t)
    assert (t.frames.tolist(), t.flags.tolist(), t.words.tolist()) == before


def test_an_integral_frame_of_numpy_type_is_accepted():
    t = _track().insert_key(1, frame=np.int16(5), value=0.25)
    assert t.frames.tolist() == [0, 5, 11] and t.values[1] == 0.25


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_sampled_set_values_refuses_non_finite_values(bad):
    f = motn_kaitai.load(seeds.struct_built())
    view = f["SAMPLED"].sampled
    before = view.words.copy()
    for column in (0, 3):  # a binary16 root position and an angle
        values = np.zeros(view.frame_count)
        values[1] = bad
        with pytest.raises(ValueError):
            view.set_values(column, values)
    assert np.array_equal(view.words, before)
    assert motn_kaitai.to_bytes(f) == seeds.struct_built()


@pytest.mark.parametrize("field, value, error", [
    ("rig", 0x10000, ValueError), ("rig", 0x8000, ValueError), ("rig", -1, ValueError),
    ("rig", 1.5, TypeError), ("unknown_0c", 0x10000, ValueError), ("mask", 1 << 48, ValueError),
    ("frame_count", 0x8000, ValueError), ("frame_info_high", 1, ValueError),
    ("trailing", "ab", TypeError),
])
def test_sampled_header_fields_are_checked_when_set(field, value, error):
    f = motn_kaitai.load(seeds.struct_built())
    view = f["SAMPLED"].sampled
    with pytest.raises(error):
        setattr(view, field, value)
    assert motn_kaitai.to_bytes(f) == seeds.struct_built()


@pytest.mark.parametrize("field, value, error", [
    ("unknown_04", 70000, ValueError), ("unknown_06", -1, ValueError),
    ("unknown_0a", 0x10000, ValueError), ("unknown_04", "1", TypeError),
    ("frame_count", 0x8000, ValueError), ("nodes", None, TypeError),
])
def test_prop_header_fields_are_checked_when_set(field, value, error):
    f = motn_kaitai.load(seeds.struct_built())
    view = f["PROP"].prop
    with pytest.raises(error):
        setattr(view, field, value)
    assert motn_kaitai.to_bytes(f) == seeds.struct_built()


def test_prop_set_values_refuses_arrays_past_offset_0xffff_when_set():
    f = _long_prop()
    view = f["ONE"].prop
    n = view.num_samples
    view.set_values(0, "rot", "x", np.zeros(n))  # 0x4c + 2 * 0x8000 bytes: still addressable
    with pytest.raises(ValueError) as info:
        view.set_values(1, "rot", "y", np.zeros(n))
    assert "0xffff" in str(info.value)
    assert view.nodes[1].angle_array_words[1] is None  # nothing half set
    assert motn_kaitai.load(motn_kaitai.to_bytes(f))["ONE"].prop.nodes[0].angle_array_words[0] is not None


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_prop_set_values_refuses_non_finite_values(bad):
    f = motn_kaitai.load(seeds.struct_built())
    view = f["PROP"].prop
    values = np.zeros(view.num_samples)
    values[0] = bad
    for channel in ("rot", "scale"):
        with pytest.raises(ValueError):
            view.set_values(0, channel, "x", values)
    with pytest.raises(ValueError):
        view.set_values(0, "pos", "x", [bad])
    assert motn_kaitai.to_bytes(f) == seeds.struct_built()


# --- points 2 and 6 through the API --------------------------------------------------------------

def test_removing_an_entry_does_not_merge_its_extra_block_into_another():
    data = surfaces.own_blocks_file()
    f = motn_kaitai.load(data)
    extras = {s.name: bytes(s.extra) for s in f}
    f.remove_sequence("B")
    back = motn_kaitai.load(motn_kaitai.to_bytes(f))
    assert {s.name: bytes(s.extra) for s in back} == {n: e for n, e in extras.items() if n != "B"}


def test_removing_every_entry_does_not_turn_an_orphan_into_trailer_bytes():
    data = surfaces.orphan_record_file()
    f = motn_kaitai.load(data)
    trailer = bytes(f.trailer)
    f.remove_sequence("A")
    f.remove_sequence("B")
    try:
        out = motn_kaitai.to_bytes(f)
    except (MotnError, ValueError) as exc:
        assert "orphan" in str(exc) or "record" in str(exc)
        return
    back = motn_kaitai.load(out)
    assert bytes(back.trailer) == trailer and len(back.records) == len(f.records)


def test_unalias_of_an_edited_sampled_record_keeps_the_edit():
    # Found reading Record.copy (issue 26): the copy was made from the bytes read, not
    # from the view as edited, so unalias() dropped a set_values or a rig edit.
    import motn_struct
    raw = seeds.sampled_record(3, 32)
    f = motn_kaitai.load(motn_struct.motn_file([("S", 0), ("S2", 0)], [raw], extra=b"\0" * 16))
    view = f["S"].sampled
    view.set_values(0, [0.5, 0.25, 0.125])
    view.rig = 7
    copy = f.unalias("S2")
    assert copy.rig_info == 0x8007 and copy.sampled.values()[0].tolist() == [0.5, 0.25, 0.125]
    back = motn_kaitai.load(motn_kaitai.to_bytes(f))
    for name in ("S", "S2"):
        assert back[name].sampled.rig == 7 and back[name].record.rig_info == 0x8007
        assert back[name].sampled.values()[0].tolist() == [0.5, 0.25, 0.125]
