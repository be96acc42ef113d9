"""Values in real units -> the arrays a track stores: the mirror of :mod:`motn_kaitai.decode`.

Every value and slope is encoded to IEEE binary16 with round-to-nearest-even
(numpy's float64 -> float16 conversion); rotations (radians) are divided by
2 pi first, since the file stores revolutions.

>>> hex(int(encode_half([1.0], rotation=False)[0]))
'0x3c00'
>>> frames, codes, words, offsets = track_arrays(0, "rot", "y", [0, 29], [0.0, 3.14159])
>>> codes.tolist(), offsets.tolist()
([1, 1], [0, 1, 2])
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import MotnError
from .layout import SLOT_INDEX, TWO_PI, float_to_half, half_to_float
from .validate import check_identity, check_keys, int_array, track_label

__all__ = ["encode_half", "encoded", "choose_codes", "track_arrays", "many_track_arrays", "code_holds",
           "encode_key"]


def encode_half(values, *, rotation: bool, what: str = "value") -> np.ndarray:
    """Values in API units -> binary16 words (uint16), round-to-nearest-even.

    Rotations (radians) are divided by 2 pi first. Raises MotnError for a
    non-finite value or one too large for binary16 (|v| >= 65520 in file
    units rounds to infinity).
    """
    arr = np.asarray(values, dtype=np.float64)
    if arr.ndim != 1:
        raise MotnError(f"{what}s must be a 1-D array, got shape {arr.shape}", field="key.words")
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        j = int(bad[0])
        raise MotnError(f"key {j}: {what} {arr[j]} is not finite", field="key.words")
    words = float_to_half(arr / TWO_PI if rotation else arr)
    bad = np.flatnonzero(~np.isfinite(words.view(np.float16)))
    if bad.size:
        j = int(bad[0])
        unit = " (radians; stored as revolutions)" if rotation else ""
        raise MotnError(f"key {j}: {what} {arr[j]}{unit} overflows binary16 (max 65504 in file units)",
                        field="key.words")
    return words


def encoded(values, *, rotation: bool) -> np.ndarray:
    """What ``values`` read back as after writing: float64 of their binary16 encoding."""
    out = half_to_float(encode_half(values, rotation=rotation))
    return out * TWO_PI if rotation else out


def choose_codes(slope_in_words: np.ndarray, slope_out_words: np.ndarray) -> np.ndarray:
    """Per key: code 1 when both encoded slopes are 0, 2 when they are equal, else 3."""
    s_in = np.asarray(slope_in_words, dtype=np.uint16).view(np.float16)
    s_out = np.asarray(slope_out_words, dtype=np.uint16).view(np.float16)
    return np.where((s_in == 0) & (s_out == 0), 1, np.where(s_in == s_out, 2, 3)).astype(np.uint8)


def _fail(label: str, reason: str, field: str) -> MotnError:
    return MotnError(f"{label}: {reason}", field=field)


def _check_codes(label: str, code_arr: np.ndarray, v: np.ndarray, s_in: np.ndarray,
                 s_out: np.ndarray) -> None:
    """Each given code must store what was given: code 0 nothing, 1 a flat tangent, 2 one slope."""
    hv, hi, ho = (w.view(np.float16) for w in (v, s_in, s_out))
    for j, c in enumerate(code_arr.tolist()):
        if c == 0 and (hv[j] != 0 or hi[j] != 0 or ho[j] != 0):
            raise _fail(label, f"key {j}: code 0 stores nothing (reads as value 0, slope 0), "
                        f"but value {float(hv[j])} / slopes {float(hi[j])}, {float(ho[j])} "
                        f"were given", "track_codes.packed")
        if c == 1 and (hi[j] != 0 or ho[j] != 0):
            raise _fail(label, f"key {j}: code 1 has a flat tangent, but slopes "
                        f"{float(hi[j])}, {float(ho[j])} were given", "track_codes.packed")
        if c == 2 and hi[j] != ho[j]:
            raise _fail(label, f"key {j}: code 2 stores one slope for both sides, but "
                        f"slope_in {float(hi[j])} != slope_out {float(ho[j])}",
                        "track_codes.packed")


def _key_words(code_arr: np.ndarray, v: np.ndarray, s_in: np.ndarray, s_out: np.ndarray
               ) -> np.ndarray:
    """Block-5 words in key order: code 3 [in, out, value], 2 [slope, value], 1 [value], 0 none."""
    table = np.stack([s_in, s_out, v], axis=1)  # (n, 3): the code-3 layout
    # Per code, which of the three columns a key stores (code 2 keeps in and value).
    keep = np.array([[0, 0, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1]], dtype=bool)[code_arr]
    return table[keep].astype(np.uint16)


def track_arrays(bone_id: int, channel: str, axis: str, frames, values, slope_in=None,
                 slope_out=None, codes=None) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                      np.ndarray]:
    """(frames, codes, words, word_offsets) of a track given in real units.

    Args:
        bone_id:   0..127.
        channel:   ``"pos"`` (metres) or ``"rot"`` (radians).
        axis:      ``"x"``, ``"y"`` or ``"z"``.
        frames:    one frame per key, non-decreasing, first 0 and last
                   ``frame_count - 1`` of the record (checked when written);
                   a repeated frame is a step.
        values:    one value per key.
        slope_in, slope_out: per-key slopes per second (units/s); None means
                   0. Give one of them alone for the same slope on both sides.
        codes:     per-key 2-bit codes; None chooses them: 1 where both
                   encoded slopes are 0, 2 where they are equal, else 3.
                   Code 0 (no data, reads as 0) is used only when asked for,
                   and then the key's value and slopes must encode to 0.

    Raises MotnError naming the track and key for anything that cannot be
    stored as given.
    """
    label = track_label(None, bone_id, channel, axis)
    if (channel, axis) not in SLOT_INDEX:  # a misuse of the API, not bad data
        raise ValueError(f"{label}: channel must be 'pos' or 'rot' and axis 'x', 'y' or 'z'")
    check_identity(label, bone_id, channel, axis)
    frame_arr = int_array(frames, f"{label}: frames", "track_frames.inner")
    n = len(frame_arr)
    rotation = channel == "rot"

    def words_of(arr, what):
        if arr is None:
            return np.zeros(n, dtype=np.uint16)
        arr = np.asarray(arr, dtype=np.float64)
        if arr.shape != (n,):
            raise _fail(label, f"{len(arr) if arr.ndim == 1 else arr.shape} {what}s for {n} keys",
                        "key.words")
        try:
            return encode_half(arr, rotation=rotation, what=what)
        except MotnError as exc:
            raise _fail(label, exc.reason, "key.words") from None

    v = words_of(values, "value")
    if slope_in is None and slope_out is not None:
        slope_in = slope_out
    elif slope_out is None and slope_in is not None:
        slope_out = slope_in
    s_in, s_out = words_of(slope_in, "slope_in"), words_of(slope_out, "slope_out")
    if codes is None:
        code_arr = choose_codes(s_in, s_out)
    else:
        code_arr = np.asarray(codes)
        if code_arr.shape != (n,) or not np.issubdtype(code_arr.dtype, np.integer) \
                or np.any((code_arr < 0) | (code_arr > 3)):
            raise _fail(label, f"codes must be {n} integers 0-3", "track_codes.packed")
        code_arr = code_arr.astype(np.uint8)
        _check_codes(label, code_arr, v, s_in, s_out)
    words = _key_words(code_arr, v, s_in, s_out)
    # The frames (and what the writer checks of every track) by the one validator.
    check_keys([_Arrays(bone_id, channel, axis, frame_arr, code_arr, words)], None,
               label=lambda i, t: label)
    return frame_arr, code_arr, words, np.concatenate(([0], np.cumsum(code_arr, dtype=np.int64)))


@dataclass
class _Arrays:
    """A track's arrays before it is a Track (what :func:`~motn_kaitai.validate.check_keys` reads)."""

    bone_id: int
    channel: str
    axis: str
    frames: np.ndarray
    flags: np.ndarray
    words: np.ndarray


def many_track_arrays(rotation: list[bool], frames: list[list[int]], values: list[list[float]],
                      slope_in: list[list[float]], slope_out: list[list[float]],
                      codes: list[list[int | None]]
                      ) -> list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
    """:func:`track_arrays` for many tracks in one numpy pass, for generators that make
    thousands of tracks: (frames, codes, words, word_offsets) per track. A code of None is
    chosen as 2 where the two encoded slopes are equal, else 3; given codes are kept as they
    are (the caller makes code 0 and 1 keys flat). The keys' order rules are not checked here:
    the writer checks every track before it writes (``validate.check_keys``)."""
    n_keys = np.array([len(f) for f in frames], dtype=np.int64)
    cat = [np.concatenate(x) if len(x) else np.zeros(0) for x in (values, slope_in, slope_out)]
    scale = np.repeat(np.where(np.asarray(rotation, dtype=bool), 1.0 / TWO_PI, 1.0), n_keys)
    with np.errstate(over="ignore", invalid="ignore"):
        v, s_in, s_out = (float_to_half(np.asarray(x, dtype=np.float64) * scale) for x in cat)
    for name, w in (("value", v), ("slope_in", s_in), ("slope_out", s_out)):
        bad = np.flatnonzero(~np.isfinite(w.view(np.float16)))
        if bad.size:
            raise MotnError(f"key {int(bad[0])}: {name} does not fit binary16", field="key.words")
    given = np.array([-1 if c is None else c for cs in codes for c in cs], dtype=np.int64)
    code_arr = np.where(given >= 0, given, np.where(s_in == s_out, 2, 3)).astype(np.uint8)
    words = _key_words(code_arr, v, s_in, s_out)
    key_ends = np.cumsum(n_keys)
    word_ends = np.cumsum(code_arr, dtype=np.int64)
    out = []
    k0 = w0 = 0
    for f, k1 in zip(frames, key_ends.tolist()):
        w1 = int(word_ends[k1 - 1]) if k1 > k0 else w0
        flags = code_arr[k0:k1]
        offsets = np.zeros(k1 - k0 + 1, dtype=np.int64)
        np.cumsum(flags, out=offsets[1:])
        out.append((np.asarray(f, dtype=np.int64), flags, words[w0:w1], offsets))
        k0, w0 = k1, w1
    return out


def code_holds(code: int, value_half, slope_in_half, slope_out_half) -> bool:
    """Whether a key of ``code`` can store these binary16 values: 0 stores nothing (all
    must be 0), 1 a value with a flat tangent, 2 one slope for both sides, 3 anything."""
    return (code == 3 or (code == 2 and slope_in_half == slope_out_half)
            or (code == 1 and slope_in_half == 0 and slope_out_half == 0)
            or (code == 0 and value_half == 0 and slope_in_half == 0 and slope_out_half == 0))


def encode_key(value: float, slope_in: float, slope_out: float, *, code: int, scale: float = 1.0,
               keep_code: bool = True) -> tuple[int, list[int]]:
    """(code, words) of one key re-encoded from its value and slopes (in units where the
    file's unit is ``scale``: 1 for positions, 2 pi for radians, 360 for degrees).

    The key keeps ``code`` when that code can hold the encoded values; otherwise the
    smallest code that can (1, 2 or 3) when ``keep_code`` is false, else ValueError
    (the caller asked for that code). A value binary16 cannot hold raises ValueError
    naming the field ("value", "slope_in" or "slope_out") as ``args[1]``.
    """
    fields = (value, slope_in, slope_out)
    names = ("value", "slope_in", "slope_out")
    for name, x in zip(names, fields):
        if not np.isfinite(x):
            raise ValueError(f"{name} {x!r} is not finite", name)
    half = float_to_half(np.array(fields, dtype=np.float64) / scale).view(np.float16)
    for name, x, h in zip(names, fields, half):
        if not np.isfinite(h):
            unit = " (stored as revolutions)" if scale != 1.0 else ""
            raise ValueError(f"{name} {x!r}{unit} does not fit binary16 (at most 65504 in the "
                             f"file's units)", name)
    if not code_holds(code, *half):
        if keep_code:
            raise ValueError(f"flags {code} cannot hold value {value!r}, slopes {slope_in!r} / "
                             f"{slope_out!r} (0: all zero, 1: flat, 2: equal slopes)", "flags")
        code = next(c for c in (1, 2, 3) if code_holds(c, *half))
    w = half.view(np.uint16).tolist()
    return code, ([], [w[0]], [w[1], w[0]], [w[1], w[2], w[0]])[code]
