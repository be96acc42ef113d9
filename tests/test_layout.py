"""motn_kaitai.layout against motn.ksy: every format fact the package uses is the spec's.

Two kinds of evidence: the facts the spec writes down (sizes of its seq fields, masks in
its expressions, enum orders) read from motn.ksy itself, and the facts the generated
parser acts on (record kinds, record extents, key codes) checked by parsing files."""
from __future__ import annotations

import re
import struct
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings, strategies as st

import motn_kaitai
from motn_kaitai import layout, spec

KSY = yaml.safe_load((Path(__file__).resolve().parent.parent / "motn.ksy").read_text())
TYPES = KSY["types"]
SIZES = {"u1": 1, "u2": 2, "u4": 4}


def _seq_size(type_name: str, upto: str | None = None) -> int:
    """Bytes of a type's fixed-size seq fields (up to field ``upto``, exclusive)."""
    total = 0
    for f in TYPES[type_name]["seq"]:
        if f["id"] == upto:
            break
        if "if" in f:
            continue
        total += SIZES[f["type"]] if "type" in f and isinstance(f["type"], str) \
            and f["type"] in SIZES else int(f.get("size", 0))
    return total


def _instance(type_name: str, name: str) -> str:
    return str(TYPES[type_name]["instances"][name]["value"])


def _hex(expr: str) -> list[int]:
    return [int(h, 16) for h in re.findall(r"0x[0-9a-fA-F]+", expr)]


def _all_expressions(node) -> str:
    """Every string in a subtree of the spec, for masks that may sit in any expression."""
    if isinstance(node, dict):
        return " ".join(_all_expressions(v) for v in node.values())
    if isinstance(node, list):
        return " ".join(_all_expressions(v) for v in node)
    return str(node)


def test_sizes_are_the_specs():
    assert _seq_size("file_header") == layout.HEADER_SIZE
    assert TYPES["file_header"]["seq"][0]["valid"]["min"] == layout.HEADER_SIZE
    assert _seq_size("entry") == layout.ENTRY_SIZE
    assert next(f for f in TYPES["file_header"]["seq"] if f["id"] == "reserved")["size"] \
        == layout.HEADER_RESERVED_LEN
    assert KSY["instances"]["ofs_names"]["type"] == "u4" and layout.NAME_POINTER_SIZE == 4
    assert KSY["instances"]["len_trailer"]["value"] == layout.TRAILER_LEN
    # record headers: frame and rig words, then the kind's fixed fields
    assert 4 + _seq_size("keyframed_body", "block1") == layout.RECORD_HEADER["keyframed"] \
        == layout.BLOCK1_OFS
    assert 4 + _seq_size("sampled_body", "frames") == layout.RECORD_HEADER["sampled"]
    assert 4 + _seq_size("prop_body", "nodes") == layout.RECORD_HEADER["prop"]
    body = {f["id"]: f for f in TYPES["keyframed_body"]["seq"]}
    assert body["ofs_block2"]["valid"]["min"] == layout.MIN_OFS_BLOCK2
    assert body["block1"]["size"] == f"ofs_block2 - {layout.BLOCK1_OFS}"


def test_masks_are_the_specs():
    assert _hex(_instance("file_header", "num_entries")) == [layout.ENTRY_COUNT_MASK]
    assert _instance("file_header", "attributes_high") == f"attributes >> {layout.ATTRIBUTES_HIGH_SHIFT}"
    record = _all_expressions(TYPES["record"])
    assert _hex(_instance("record", "num_frames")) == [layout.FRAME_COUNT_MASK]
    assert _hex(_instance("record", "has_wide_key_counts")) == [layout.WIDE_COUNTS_BIT]
    assert _hex(_instance("record", "rig_id")) == [layout.RIG_ID_MASK]
    assert set(_hex(_instance("record", "kind"))) == {layout.PROP_RIG_WORD, layout.NOT_KEYFRAMED_BIT}
    assert "frame_info >> 15" in _all_expressions(TYPES["keyframed_body"]) or \
        f"{layout.WIDE_COUNTS_BIT:#x}" in record
    channel_set = TYPES["channel_set"]["instances"]
    assert channel_set["bone_id"]["value"] == f"raw >> {layout.BONE_SHIFT}"
    for (channel, axis), bit in layout.CHANNEL_BITS.items():
        assert _hex(channel_set[f"has_{channel}_{axis}"]["value"]) == [bit]
    reserved = next(f for f in TYPES["channel_set"]["seq"] if f["id"] == "check_reserved_bits")
    assert _hex(reserved["if"]) == [layout.RESERVED_CHANNEL_BITS]
    assert layout.CHANNEL_MASK | layout.RESERVED_CHANNEL_BITS | (layout.MAX_BONE_ID << layout.BONE_SHIFT) \
        == layout.U2_MAX
    # the key-code bit layout: first key in the top bits, (num_keys + 3) / 4 bytes per track
    code = _instance("key", "code")
    assert "(6 - 2 * (i_key % 4))" in code and code.endswith("& 3")
    assert [int(s) for s in layout.CODE_SHIFTS] == [6 - 2 * i for i in range(4)]
    packed = next(f for f in TYPES["track_codes"]["seq"] if f["id"] == "packed")
    assert packed["size"] == "(num_keys + 3) / 4"
    assert [int(layout.code_bytes(n)) for n in range(2, 10)] == [(n + 3) // 4 for n in range(2, 10)]


def test_enum_orders_are_the_specs():
    enums = KSY["enums"]
    kind_ids = [v["id"] if isinstance(v, dict) else v for _, v in sorted(enums["record_kind"].items())]
    assert tuple(kind_ids) == layout.KINDS
    assert tuple(v for _, v in sorted(enums["channel_kind"].items())) == layout.CHANNELS
    assert tuple(v for _, v in sorted(enums["axis"].items())) == layout.AXES
    assert [i for i, _ in sorted(enums["key_code"].items())] == [0, 1, 2, 3]
    # slot = 3 * channel + axis, as the spec's channel instances compute it
    channel = TYPES["channel"]["instances"]
    assert channel["channel"]["value"] == f"slot < {layout.FIRST_ROTATION_SLOT} ? 0 : 1"
    assert channel["axis"]["value"] == "slot % 3"
    assert layout.SLOTS == tuple((layout.CHANNELS[s // 3], layout.AXES[s % 3]) for s in range(6))


def test_code_sum_counts_the_words_of_every_byte():
    for b in range(256):
        codes = [(b >> s) & 3 for s in (6, 4, 2, 0)]
        assert layout.CODE_SUM[b] == sum(codes)


def test_binary16_conversion_is_exact_both_ways():
    words = np.arange(1 << 16, dtype=np.uint16)
    values = layout.half_to_float(words)
    finite = (words & layout.HALF_EXP_MASK) != layout.HALF_EXP_MASK
    assert np.isfinite(values).sum() == finite.sum()
    back = layout.float_to_half(values[finite])
    # every finite pattern round-trips (signed zero included)
    assert np.array_equal(back, words[finite])
    assert layout.float_to_half([70000.0])[0] == 0x7C00  # too large: infinity


@pytest.fixture(scope="module")
def generated() -> bytes:
    return motn_kaitai.to_bytes(motn_kaitai.generate(3, num_random=6))


def test_record_kind_and_extent_agree_with_the_generated_parser(generated):
    root = spec.parse(generated)
    records = root.data_section.records
    starts = [r.ofs_record for r in records] + [len(generated) - layout.TRAILER_LEN]
    frame_words, rig_words, ends = layout.record_extents(generated, starts[:-1])
    kinds_seen = set()
    for i, r in enumerate(records):
        kind = layout.record_kind(r.rig_info)
        kinds_seen.add(kind)
        assert kind == r.kind.name
        assert (frame_words[i], rig_words[i]) == (r.frame_info, r.rig_info)
        assert frame_words[i] & layout.FRAME_COUNT_MASK == r.num_frames
        assert rig_words[i] & layout.RIG_ID_MASK == r.rig_id
        assert ends[i] == starts[i + 1] == layout.record_extent(generated, r.ofs_record)
        if kind == "keyframed":
            body = r.body
            n_words = sum(len(k.words) for cs in body.block1.channel_sets[:-1]
                          for ch in cs.channels for k in ch.keys)
            block4 = generated[r.ofs_record + body.ofs_block4:r.ofs_record + body.ofs_block5]
            assert int(layout.CODE_SUM[np.frombuffer(block4, np.uint8)].sum()) == n_words
    assert kinds_seen == set(layout.KINDS)



@settings(max_examples=300, deadline=None)
@given(st.binary(min_size=80, max_size=600), st.lists(st.integers(0, 598), max_size=12),
       st.sampled_from([0x0001, 0x8002, 0xFFFF]),
       st.lists(st.integers(12, 70), min_size=4, max_size=4))
def test_record_extent_one_at_a_time_equals_many_at_once(data, picks, rig_word, words):
    # Plain Python for one record (orphans), numpy for many (load): the same ends.
    data = bytearray(data)
    # A header of each kind at 0: keyframed blocks in order, a prop's node count; the
    # other starts read whatever is there, up to the last 4 bytes.
    data[2:12] = struct.pack("<5H", rig_word, *sorted(words))
    data = bytes(data)
    starts = sorted({p for p in [0, len(data) - 12, len(data) - 4, *picks] if p + 4 <= len(data)})
    frame_words, rig_words, ends = layout.record_extents(data, starts)
    assert ends == [layout.record_extent(data, s) for s in starts]
    assert frame_words == [int.from_bytes(data[s:s + 2], "little") for s in starts]
    assert rig_words == [int.from_bytes(data[s + 2:s + 4], "little") for s in starts]
    # With limits, an end is past its limit exactly when the true end is.
    limits = np.array(starts[1:] + [len(data)], dtype=np.int64)
    _, _, limited = layout.record_extent_arrays(data, np.array(starts, dtype=np.int64), limits)
    for true, got, lim in zip(ends, limited.tolist(), limits.tolist()):
        assert (got > lim) == (true is not None and true > lim)
        assert got == (-1 if true is None else true) or got > lim


def test_prop_end_counts_the_arrays_of_few_and_many_nodes():
    # A prop with n nodes, every other node with a scale array, every third with x angles.
    for n in (3, 32, 33, 100):
        nodes = b"".join(struct.pack("<16H", *([i % 2, 0, 0, 0, 7 * (i % 3 == 0)] + [0] * 11))
                         for i in range(n))
        data = struct.pack("<6H", 5, layout.PROP_RIG_WORD, 0, 0, n, 0) + nodes + bytes(10_000)
        scales, angles = n // 2, (n + 2) // 3
        end = 12 + 32 * n + scales * 6 * 6 + angles * 2 * 6
        assert layout.prop_end(data, 0) == end == layout.record_extent(data, 0)
