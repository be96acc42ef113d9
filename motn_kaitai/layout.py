"""Every fact of the MOTN byte layout, in one place.

Sizes, bit masks, the channel slot order, the trailer length, the block-4
code table, binary16 conversion, the record-kind rule and the geometry of a
record's extent (one record in plain Python, many at once in numpy) live
here and nowhere else; every other module imports them. Each fact is the one
``motn.ksy`` states, and ``tests/test_layout.py`` holds this module against
the spec (and the generated parser) so the two cannot drift apart.

>>> record_kind(0x0000), record_kind(0x800D), record_kind(0xFFFF)
('keyframed', 'sampled', 'prop')
>>> SLOTS[3], hex(CHANNEL_BITS["rot", "x"])
(('rot', 'x'), '0x20')
>>> int(CODE_SUM[0b11100100])  # codes 3, 2, 1, 0: six block-5 words
6
"""
from __future__ import annotations

import struct
from typing import Final, Literal, get_args
from collections.abc import Sequence

import numpy as np

# --- file header and tables ----------------------------------------------------------------------

#: Size of the file header (``file_header``); the sequence table follows it in the retail file.
HEADER_SIZE: Final = 0x20
#: Size of a sequence-table entry (``entry``: record offset, extra-data offset).
ENTRY_SIZE: Final = 8
#: Size of a name pointer (``ofs_names`` entries are u4).
NAME_POINTER_SIZE: Final = 4
#: The low 12 bits of the header's attributes word hold the entry count plus one.
ENTRY_COUNT_MASK: Final = 0xFFF
#: The remaining attribute bits start here (``MotnFile.attributes_high``).
ATTRIBUTES_HIGH_SHIFT: Final = 12
#: Most entries the 12-bit count can hold (it stores the count plus one).
MAX_ENTRIES: Final = ENTRY_COUNT_MASK - 1
#: Length of the build stamp after the last record (``len_trailer``).
TRAILER_LEN: Final = 32
#: Size of the header's reserved bytes at 0x14 (``file_header.reserved``).
HEADER_RESERVED_LEN: Final = 12
#: Largest value of a u2 field (block offsets, words).
U2_MAX: Final = 0xFFFF
#: Largest value of a u4 field (file offsets, the file length).
U4_MAX: Final = 0xFFFFFFFF

# --- record header ---------------------------------------------------------------------------------

RecordKind = Literal["keyframed", "sampled", "prop"]
#: The record kinds, in the order of the ``record_kind`` enum.
KINDS: Final[tuple[RecordKind, ...]] = get_args(RecordKind)
#: Bits 0-14 of a record's frame word: the frame count.
FRAME_COUNT_MASK: Final = 0x7FFF
#: Bit 15 of the frame word: block 2 holds u2 key counts.
WIDE_COUNTS_BIT: Final = 0x8000
#: Most frames a record can have.
MAX_FRAME_COUNT: Final = FRAME_COUNT_MASK
#: Bits 0-14 of the rig word: the rig (skeleton) id.
RIG_ID_MASK: Final = 0x7FFF
#: Bit 15 of the rig word: the record is not keyframed.
NOT_KEYFRAMED_BIT: Final = 0x8000
#: The rig word of a prop record.
PROP_RIG_WORD: Final = 0xFFFF
#: Bytes of each kind's header, the 4-byte frame and rig words included.
RECORD_HEADER: Final[dict[RecordKind, int]] = {"keyframed": 12, "sampled": 14, "prop": 12}
#: A keyframed record's block 1 starts right after its 12-byte header.
BLOCK1_OFS: Final = 12
#: The smallest ``ofs_block2``: block 1 holds at least its 0 terminator.
MIN_OFS_BLOCK2: Final = BLOCK1_OFS + 2
#: Size of one prop node record (``prop_node``).
PROP_NODE_SIZE: Final = 32
#: Frame numbers (block 3) are u1 up to this frame count, u2 (2-byte aligned) above it.
MAX_U1_FRAME_COUNT: Final = 255
#: Key counts (block 2) are u1 up to this many intermediate keys, else the frame word's bit 15.
MAX_U1_INNER_KEYS: Final = 0xFF


def record_kind(rig_info: int) -> RecordKind:
    """The record kind the rig word selects (``record.kind`` in motn.ksy)."""
    if rig_info == PROP_RIG_WORD:
        return "prop"
    return "sampled" if rig_info & NOT_KEYFRAMED_BIT else "keyframed"


def count_width(frame_word: int) -> int:
    """Bytes per block-2 key count: 2 when bit 15 of the frame word is set, else 1."""
    return 2 if frame_word & WIDE_COUNTS_BIT else 1


def wide_key_counts(flag: bool, inner_counts) -> bool:
    """Whether block 2 holds u2 key counts: when the record asks for them (``flag``) or a
    track has more than MAX_U1_INNER_KEYS intermediate keys (``inner_counts``, per track)."""
    counts = np.asarray(inner_counts)
    return bool(flag) or bool(counts.size and counts.max() > MAX_U1_INNER_KEYS)


def frame_width(frame_count: int) -> int:
    """Bytes per block-3 frame number: 2 when ``frame_count > 255``, else 1."""
    return 2 if frame_count > MAX_U1_FRAME_COUNT else 1


# --- block 1: bones and channels --------------------------------------------------------------------

Channel = Literal["pos", "rot"]
Axis = Literal["x", "y", "z"]
#: The ``channel_kind`` enum.
CHANNELS: Final[tuple[Channel, ...]] = get_args(Channel)
#: The ``axis`` enum.
AXES: Final[tuple[Axis, ...]] = get_args(Axis)
#: Track order of a bone's channels (block-1 bits from the top): px py pz rx ry rz.
SLOTS: Final[tuple[tuple[Channel, Axis], ...]] = tuple((c, a) for c in CHANNELS for a in AXES)
#: Slot number (0..5) of each (channel, axis).
SLOT_INDEX: Final[dict[tuple[Channel, Axis], int]] = {s: i for i, s in enumerate(SLOTS)}
#: Slots from this one on are rotations.
FIRST_ROTATION_SLOT: Final = 3
#: The Euler order of a bone's rotation channels: R = Rz · Ry · Rx, x applied first (motn_kaitai.rotation).
EULER_ORDER: Final = "zyx"
#: The axis of a sampled hinge bone's one angle (knees and elbows bend about their local z).
HINGE_AXIS: Final[Axis] = "z"
#: Block-1 word: the bone id is the bits from here up.
BONE_SHIFT: Final = 9
#: Largest bone id (7 bits).
MAX_BONE_ID: Final = 127
#: Block-1 bit of each slot: pos x 0x100 down to rot z 0x08.
CHANNEL_SHIFTS: Final = np.array([8, 7, 6, 5, 4, 3], dtype=np.uint16)
#: Block-1 channel bit of each (channel, axis), in track order.
CHANNEL_BITS: Final[dict[tuple[Channel, Axis], int]] = {
    s: 1 << int(shift) for s, shift in zip(SLOTS, CHANNEL_SHIFTS)}
#: The six channel bits of a block-1 word.
CHANNEL_MASK: Final = sum(CHANNEL_BITS.values())
#: Block-1 bits 0-2: reserved, must be 0.
RESERVED_CHANNEL_BITS: Final = 0x7


def block1_word(bone_id: int, slots: Sequence[tuple[Channel, Axis]]) -> int:
    """The block-1 word of a bone animating ``slots``."""
    word = bone_id << BONE_SHIFT
    for s in slots:
        word |= CHANNEL_BITS[s]
    return word


# --- block 4: key codes -------------------------------------------------------------------------------

KeyCode = Literal[0, 1, 2, 3]
#: Shifts of the four 2-bit codes of a block-4 byte, first key in the top bits.
CODE_SHIFTS: Final = np.array([6, 4, 2, 0], dtype=np.uint8)
#: Codes packed in one block-4 byte.
CODES_PER_BYTE: Final = 4
#: Sum of the four 2-bit codes of every byte value: the block-5 words a block-4 byte accounts for.
CODE_SUM: Final = ((np.arange(256)[:, None] >> CODE_SHIFTS.astype(np.int64)) & 3).sum(axis=1) \
    .astype(np.int64)


def code_bytes(num_keys):  # int or int array
    """Block-4 bytes of a track with ``num_keys`` keys: ``ceil(num_keys / 4)``."""
    return (num_keys + CODES_PER_BYTE - 1) // CODES_PER_BYTE


# --- block 5: binary16 words and units --------------------------------------------------------------

#: binary16 exponent bits; all set means Inf or NaN.
HALF_EXP_MASK: Final = 0x7C00
#: Rotations are stored in revolutions.
TWO_PI: Final = 2.0 * np.pi
#: Slopes are per second at this frame rate.
FPS: Final = 30.0
RotationUnit = Literal["rad", "deg", "rev"]
#: Rotation units: file unit (revolutions) -> this unit.
ROTATION_UNITS: Final[dict[RotationUnit, float]] = {"rad": TWO_PI, "deg": 360.0, "rev": 1.0}


def rotation_scale(unit: str) -> float:
    """Factor from revolutions (the file's rotation unit) to ``unit`` ("rad", "deg", "rev")."""
    try:
        return ROTATION_UNITS[unit]  # type: ignore[index]  # checked here, at run time
    except KeyError:
        raise ValueError(f"unit must be one of {', '.join(ROTATION_UNITS)}, not {unit!r}") from None


HalfRule = Literal["ieee", "game"]
#: The binary16 decodings: IEEE 754 (the default) and the game's bit shift.
HALF_RULES: Final[tuple[HalfRule, ...]] = get_args(HalfRule)
#: The game's decoding: float32 bits = (magnitude bits << 13) + this, the sign moved to bit 31.
GAME_HALF_BIAS: Final = 0x38000000
#: binary16 sign bit and magnitude bits.
HALF_SIGN_BIT: Final = 0x8000
HALF_MAGNITUDE_MASK: Final = 0x7FFF


def half_to_float(words, rule: HalfRule = "ieee") -> np.ndarray:
    """binary16 bits -> float64. ``rule="ieee"``: IEEE 754, exactly (subnormals included).
    ``rule="game"``: the game's decoding (LemonHaze420/shenmue ``F16ToF32``): the magnitude
    bits shifted into a float32 with the exponent rebiased by addition, 0 for +-0. The two
    agree on every normal word; on a subnormal word the game reads the exponent field 0 as
    2^-15 with an implicit 1 (not 2^-14 without it), and Inf/NaN words become finite
    (docs/SEMANTICS.md, "Half floats")."""
    w = np.asarray(words, dtype=np.uint16)
    if rule == "ieee":
        return w.view(np.float16).astype(np.float64)
    if rule != "game":
        raise ValueError(f"half rule must be one of {', '.join(HALF_RULES)}, not {rule!r}")
    magnitude = (w & HALF_MAGNITUDE_MASK).astype(np.uint32)
    bits = ((magnitude << 13) + GAME_HALF_BIAS) | ((w & HALF_SIGN_BIT).astype(np.uint32) << 16)
    out = bits.view(np.float32).astype(np.float64)
    out[magnitude == 0] = 0.0
    return out


def float_to_half(values) -> np.ndarray:
    """float64 -> IEEE binary16 bits (uint16), round-to-nearest-even; too large gives Inf."""
    with np.errstate(over="ignore"):
        return np.asarray(values, dtype=np.float64).astype(np.float16).view(np.uint16)


def to_api_units(file_values: np.ndarray, is_rotation) -> np.ndarray:
    """File units (metres, revolutions) -> API units (metres, radians)."""
    return np.where(is_rotation, file_values * TWO_PI, file_values)


# --- record extent -------------------------------------------------------------------------------------

def keyframed_end(start, ofs_block5, code_sum):
    """End of a keyframed record: block 5 holds ``code_sum`` u2 words (scalars or arrays)."""
    return start + ofs_block5 + 2 * code_sum


def sampled_end(start, frame_count, len_frame):
    """End of a sampled record: its header, then one ``len_frame``-byte record per frame."""
    return start + RECORD_HEADER["sampled"] + frame_count * len_frame


def prop_nodes_end(start: int, num_nodes: int) -> int:
    """End of a prop record's node records (its per-node arrays follow)."""
    return start + RECORD_HEADER["prop"] + PROP_NODE_SIZE * num_nodes


#: CODE_SUM as bytes (a gather from it is an eighth of the memory traffic).
_CODE_SUM_U8 = CODE_SUM.astype(np.uint8)


def ranges(starts, counts) -> np.ndarray:
    """Concatenated ``arange(s, s + c)`` for every (s, c), vectorized: a running sum of
    steps, 1 inside a range and a jump at the start of the next."""
    counts = np.asarray(counts, dtype=np.int64)
    used = counts > 0
    c = counts[used]
    total = int(c.sum())
    if total == 0:
        return np.zeros(0, dtype=np.int64)
    s = np.asarray(starts, dtype=np.int64)[used]
    idx = np.ones(total, dtype=np.int64)
    idx[0] = s[0]
    idx[np.cumsum(c[:-1])] = s[1:] - (s[:-1] + c[:-1]) + 1
    return np.cumsum(idx, out=idx)


#: CODE_SUM as a bytes.translate table: block 4 becomes its code sums in one C pass.
_CODE_SUM_TABLE = bytes(_CODE_SUM_U8.tolist())
#: The words of a prop node that say which arrays follow: the scale flag and x/y/z angle offsets.
_PROP_NODE_FLAGS = struct.Struct("<H6xH2xH2xH14x")
_KEYFRAMED_HEADER = struct.Struct("<6H")
_FEW_PROP_NODES = 32


def prop_end(data: bytes, start: int) -> int | None:
    """End of the prop record at ``start`` by its size formula (header, node records, then
    per node a scale array of 3 x (frames + 1) words if it has one and an angle array of
    frames + 1 words per axis that has one), or None when its nodes do not fit in ``data``."""
    nodes_end = start + RECORD_HEADER["prop"]
    if nodes_end > len(data):
        return None
    frame_info = int.from_bytes(data[start:start + 2], "little")
    num_nodes = int.from_bytes(data[start + 8:start + 10], "little")
    nodes_end = prop_nodes_end(start, num_nodes)
    if nodes_end > len(data):
        return None
    samples = (frame_info & FRAME_COUNT_MASK) + 1
    if num_nodes <= _FEW_PROP_NODES:  # a numpy call costs more than a few nodes in Python
        scales = angles = 0
        for scale, ax, ay, az in _PROP_NODE_FLAGS.iter_unpack(
                data[start + RECORD_HEADER["prop"]:nodes_end]):
            scales += scale != 0
            angles += (ax != 0) + (ay != 0) + (az != 0)
    else:
        nodes = np.frombuffer(data, dtype="<u2", count=PROP_NODE_SIZE // 2 * num_nodes,
                              offset=start + RECORD_HEADER["prop"]).reshape(-1, PROP_NODE_SIZE // 2)
        scales = int(np.count_nonzero(nodes[:, 0]))
        angles = int(np.count_nonzero(nodes[:, 4:10:2]))
    end = nodes_end + scales * 6 * samples + angles * 2 * samples  # scale, x/y/z angle arrays
    return end if end <= len(data) else None


def record_extent(data: bytes, start: int) -> int | None:
    """End of the record at ``start`` from its header (and block 4) alone, or None when
    unknown: a keyframed header whose block offsets are out of order or past the file, a
    sampled or prop record past the file (a prop record is sized by :func:`prop_end`).
    ``start`` needs its 4 header bytes in ``data``.

    >>> import struct
    >>> record_extent(struct.pack("<6H", 3, 0x8000, 4, 0, 0, 0) + bytes(14), 0)  # sampled
    26
    """
    n = len(data)
    if start + RECORD_HEADER["keyframed"] > n:
        return None  # every kind's header is at least 12 bytes
    fi, ri, b2, b3, b4, b5 = _KEYFRAMED_HEADER.unpack_from(data, start)
    if ri == PROP_RIG_WORD:
        return prop_end(data, start)
    if ri & NOT_KEYFRAMED_BIT:
        end = sampled_end(start, fi & FRAME_COUNT_MASK, b2)  # b2 is the frame size here
        return end if end <= n else None
    if not (MIN_OFS_BLOCK2 <= b2 <= b3 <= b4 <= b5 and start + b5 <= n):
        return None
    return keyframed_end(start, b5, sum(data[start + b4:start + b5].translate(_CODE_SUM_TABLE)))


def record_extents(data: bytes, starts: Sequence[int]
                   ) -> tuple[list[int], list[int], list[int | None]]:
    """:func:`record_extent` for many records at once (each start with 4 header bytes in
    ``data``), vectorized; also returns their frame words and rig words."""
    fi, ri, ends = record_extent_arrays(data, np.asarray(starts, dtype=np.int64))
    return fi.tolist(), ri.tolist(), [None if e < 0 else e for e in ends.tolist()]


_HEADER_WORDS = np.arange(RECORD_HEADER["keyframed"] // 2)
_HEADER_BYTES = np.arange(RECORD_HEADER["keyframed"])


def _header_words(data: bytes, s: np.ndarray) -> np.ndarray:
    """The six u2 words from each start as int64 rows (words past the file read the last byte)."""
    n = len(data)
    if not (s & 1).any() and int(s.max()) + RECORD_HEADER["keyframed"] <= n:
        u16 = np.frombuffer(data, "<u2", n // 2)  # records are 2-byte aligned: one gather
        return u16[(s >> 1)[:, None] + _HEADER_WORDS].T.astype(np.int64)
    u8 = np.frombuffer(data, np.uint8)
    hb = u8[np.minimum(s[:, None] + _HEADER_BYTES, n - 1)].astype(np.int64)
    return (hb[:, 0::2] | (hb[:, 1::2] << 8)).T


def record_extent_arrays(data: bytes, starts: np.ndarray, limits: np.ndarray | None = None
                         ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`record_extents` as int64 arrays (frame words, rig words, ends with -1 for
    unknown). With ``limits`` (one per start), a keyframed record whose block 5 starts
    past its limit gets ``start + ofs_block5`` as its end: past the limit, like its true
    end, without reading its block 4 (so overlapping records cost no more than the file)."""
    n = len(data)
    if len(starts) == 0:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty, empty
    s = starts
    full = s + RECORD_HEADER["keyframed"] <= n
    fi, ri, b2, b3, b4, b5 = _header_words(data, s)
    keyframed = (ri & NOT_KEYFRAMED_BIT) == 0
    ok = full & keyframed & (MIN_OFS_BLOCK2 <= b2) & (b2 <= b3) & (b3 <= b4) & (b4 <= b5) \
        & (s + b5 <= n)
    read = ok & (b5 > b4)
    if limits is not None:
        read &= s + b5 <= limits
    sums = np.zeros(len(s), dtype=np.int64)  # block-4 code sum = block-5 words
    if read.any():
        lo, hi = (s + b4)[read], (s + b5)[read]
        codes = np.frombuffer(b"".join([data[a:b] for a, b in zip(lo.tolist(), hi.tolist())])
                              .translate(_CODE_SUM_TABLE), np.uint8)
        sums[read] = np.add.reduceat(codes, np.cumsum(hi - lo) - (hi - lo), dtype=np.int64)
    kf_end = keyframed_end(s, b5, sums)
    sampled = ~keyframed & (ri != PROP_RIG_WORD) & full
    sp_end = sampled_end(s, fi & FRAME_COUNT_MASK, b2)  # b2 is the frame size in a sampled record
    ends = np.where(ok, kf_end, np.where(sampled & (sp_end <= n), sp_end, -1))
    for i in np.flatnonzero(ri == PROP_RIG_WORD).tolist():  # few: sized by their node records
        e = prop_end(data, int(s[i]))
        ends[i] = -1 if e is None else e
    return fi, ri, ends


# --- extra-data blocks -------------------------------------------------------------------------------

#: Size of an extra-data block's header (``extra_block``: flags, unknown_04, unknown_08).
EXTRA_HEADER_SIZE: Final = 12
#: Command size in bytes by ``opcode & 0x1f`` (``extra_command.command_sizes``; 0 = unknown);
#: opcodes 0 (end) and 8 (event list follows) are one word each.
EXTRA_COMMAND_SIZES: Final = (12, 4, 8, 16, 20, 12, 8, 4, 0, 16, 8, 12, 4, 4, 16, 8, 2, 8, 4, 4,
                              4, 4, 4, 4, 4, 4, 8, 8, 4, 0, 0, 0)
#: Argument bytes of each event type of known size (``extra_event.len_args``).
EXTRA_EVENT_ARG_SIZES: Final[dict[int, int]] = {
    0x0A: 12, **{t: 8 for t in (0x00, 0x03, 0x1A)},
    **{t: 0 for t in (0x01, 0x02, 0x08, 0x09, 0x0D, 0x10, 0x2D)},
    **{t: 4 for t in (0x04, 0x05, 0x06, 0x0B, 0x0E, 0x12, 0x13, 0x14, 0x16, 0x17, 0x18, 0x1D, 0x1E,
                      0x20)}}


def event_arg_size(event_type: int) -> int:
    """Argument bytes of an extra-data event type; -1 where the size is not known."""
    return EXTRA_EVENT_ARG_SIZES.get(event_type, -1)
