"""The track validator: one set of rules for the keys a record's tracks hold.

The writer checks every record with it before laying out a byte (and, when a
rule is broken, reports the first broken rule of the first broken track, naming
track and key), and :func:`motn_kaitai.encode.track_arrays` (``Track.from_values``,
authoring) checks each track it makes with the same rules. A record that holds a key
table and no Track objects (loaded, or packed from a dump) is first checked on the table
as a whole (:func:`table_keeps_rules`); only a table that breaks a rule is checked track
by track, for the message.

>>> import numpy as np
>>> from motn_kaitai.model import Track
>>> t = Track(0, "pos", "x", np.array([0, 4, 3, 5]), np.ones(4, np.uint8),
...           np.zeros(4, np.uint16), np.arange(5))
>>> try:
...     check_keys([t], 6)
... except MotnError as exc:
...     print(exc.field, "|", exc.reason)
track_frames.inner | track 0 (bone 0 pos.x), key 2: frame 3 comes after frame 4; frames must not decrease
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from .errors import MotnError
from .layout import HALF_EXP_MASK, MAX_BONE_ID, SLOT_INDEX, U2_MAX, ranges

__all__ = ["TrackLike", "CheckedKeys", "check_keys", "check_identity", "track_label",
           "table_keeps_rules"]


class TrackLike(Protocol):
    """What the validator reads of a track (:class:`motn_kaitai.model.Track` is one);
    a ``word_offsets`` attribute, if present and not None, is checked too."""

    bone_id: Any
    channel: Any
    axis: Any
    frames: Any
    flags: Any
    words: Any


def track_label(i: int | None, bone_id: object, channel: object, axis: object) -> str:
    """How errors name a track: ``track 3 (bone 5 rot.y)``; without ``i`` for a lone track."""
    number = "" if i is None else f" {i}"
    return f"track{number} (bone {bone_id} {channel}.{axis})"


def check_identity(label: str | Callable[[], str], bone_id: object, channel: object,
                   axis: object) -> int:
    """A track's channel and axis are known and its bone id fits block 1's 7 bits; returns
    its slot. ``label`` (or what it returns, made only for an error) names the track."""
    slot = _SLOT_OF.get((channel, axis))
    if slot is None:
        raise MotnError(f"{_text(label)}: unknown channel/axis {channel!r}/{axis!r}; expected "
                        f"channel 'pos' or 'rot' and axis 'x', 'y' or 'z'", field="channel_set.raw")
    if not isinstance(bone_id, (int, np.integer)) or not 0 <= bone_id <= MAX_BONE_ID:
        raise MotnError(f"{_text(label)}: bone id {bone_id!r} is outside 0..{MAX_BONE_ID}",
                        field="channel_set.bone_id")
    return slot


#: SLOT_INDEX keyed by any pair, for looking up what a caller's track says.
_SLOT_OF: dict[tuple[object, object], int] = {k: v for k, v in SLOT_INDEX.items()}


def _text(label: str | Callable[[], str]) -> str:
    return label if isinstance(label, str) else label()


@dataclass(frozen=True)
class CheckedKeys:
    """The keys of a record's tracks, gathered and checked: per track its key count, and
    every key's frame and code and every block-5 word, in track order (int64)."""

    n_keys: np.ndarray
    frames: np.ndarray
    codes: np.ndarray
    words: np.ndarray


#: (attribute, what errors call it, ksy field) of the arrays a track holds.
_ARRAYS = (("frames", "frames", "track_frames.inner"), ("flags", "flags", "track_codes.packed"),
           ("words", "words", "key.words"))


def _int_array(values: object, what: str) -> np.ndarray | str:
    """``values`` as a 1-D int64 array, or the reason it is not one."""
    try:
        arr = np.asarray(values)
    except (TypeError, ValueError):
        return f"{what} must be a 1-D array of integers"
    if arr.ndim != 1:
        return f"{what} must be a 1-D array, got shape {arr.shape}"
    if arr.size and arr.dtype.kind not in "iu":
        return f"{what} must hold integers, got {arr.dtype}"
    return arr


def int_array(values: object, what: str, field: str) -> np.ndarray:
    """``values`` as a 1-D int64 array; MotnError (``what`` must be ...) if it is not one."""
    arr = _int_array(values, what)
    if isinstance(arr, str):
        raise MotnError(arr, field=field)
    return arr.astype(np.int64)


def _concat(arrays: list[np.ndarray]) -> np.ndarray:
    """Integer arrays back to back as int64 (each converted first if their types differ)."""
    if not arrays:
        return np.zeros(0, np.int64)
    if len({a.dtype for a in arrays}) > 1:
        arrays = [a.astype(np.int64) for a in arrays]
    return np.concatenate(arrays).astype(np.int64, copy=False)


def _shape(name: Callable[[int, TrackLike], str], i: int, track: TrackLike, frame_count: int | None
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None] | MotnError:
    """A track's (frames, codes, words, word_offsets or None), or the first error in their shapes."""
    arrays = []
    for attr, what, field in _ARRAYS:
        arr = _int_array(getattr(track, attr), what)
        if isinstance(arr, str):
            return MotnError(f"{name(i, track)}: {arr}", field=field)
        arrays.append(arr)
    frames, codes, words = arrays
    if len(frames) < 2 or len(codes) != len(frames):
        return _count_error(name(i, track), frames, codes, frame_count)
    offsets = getattr(track, "word_offsets", None)
    return frames, codes, words, None if offsets is None else np.asarray(offsets)


def _count_error(label: str, frames: np.ndarray, codes: np.ndarray, frame_count: int | None
                 ) -> MotnError:
    if len(frames) < 2:
        last = "the last frame" if frame_count is None else f"last at frame {frame_count - 1}"
        return MotnError(f"{label}: a track needs at least 2 keys (first at frame 0, {last}), "
                         f"got {len(frames)}", field="track_frames.inner")
    return MotnError(f"{label}: {len(codes)} flags for {len(frames)} keys", field="track_codes.packed")


@dataclass(frozen=True)
class _Rule:
    """A rule: where it is broken (``mask`` over keys, words or tracks; ``owner`` maps an
    index of the mask to its track, None for per-track masks) and, for a broken track,
    the key (or -1) and the message."""

    field: str
    mask: np.ndarray
    owner: np.ndarray | None
    explain: Callable[[int], tuple[int, str]]

    def first_track(self) -> int | None:
        """The first track that breaks the rule, or None."""
        if not self.mask.any():
            return None
        i = int(np.argmax(self.mask))
        return i if self.owner is None else int(self.owner[i])


def _gather(tracks: Sequence[TrackLike], frame_count: int | None,
            name: Callable[[int, TrackLike], str]) -> tuple[_Flat, MotnError | None]:
    """The tracks' arrays, up to the first track whose arrays are malformed, and its error."""
    try:
        arrays = [[np.asarray(getattr(t, attr)) for t in tracks] for attr, _, _ in _ARRAYS]
    except (TypeError, ValueError):
        arrays = None
    if arrays is not None:
        frames, codes, words = arrays
        n_keys = list(map(len, frames))
        if all(a.ndim == 1 and (not a.size or a.dtype.kind in "iu") for group in arrays for a in group) \
                and min(n_keys, default=2) >= 2 and n_keys == list(map(len, codes)):
            offsets = [getattr(t, "word_offsets", None) for t in tracks]
            return _Flat(frames, codes, words,
                         [None if o is None else np.asarray(o) for o in offsets]), None
    # A malformed track: take the tracks before it, track by track.
    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]] = []
    for i, track in enumerate(tracks):
        checked = _shape(name, i, track, frame_count)
        if isinstance(checked, MotnError):
            return _Flat(*(list(p) for p in zip(*parts, strict=True)) if parts else ([], [], [], [])), \
                checked
        parts.append(checked)
    raise AssertionError("a malformed track was expected")  # pragma: no cover


class _Flat:
    """The tracks' arrays back to back, with each track's key and word ranges."""

    def __init__(self, frames: list[np.ndarray], codes: list[np.ndarray], words: list[np.ndarray],
                 offsets: list[np.ndarray | None]) -> None:
        n = len(frames)
        self.n_keys = np.fromiter(map(len, frames), dtype=np.int64, count=n)
        self.n_words = np.fromiter(map(len, words), dtype=np.int64, count=n)
        self.frames, self.codes, self.words = _concat(frames), _concat(codes), _concat(words)
        self.offsets = offsets
        self.key_start = np.cumsum(self.n_keys) - self.n_keys
        self.word_start = np.cumsum(self.n_words) - self.n_words
        self.key_track = np.repeat(np.arange(n), self.n_keys)
        self.word_track = np.repeat(np.arange(n), self.n_words)

    def per_key(self, field: str, bad: np.ndarray, message: Callable[[int], str]) -> _Rule:
        """A rule broken at the keys in ``bad``; ``message(k)`` explains key ``k`` (of all keys)."""
        def explain(t: int) -> tuple[int, str]:
            s = int(self.key_start[t])
            k = s + int(np.flatnonzero(bad[s:s + int(self.n_keys[t])])[0])
            return k - s, message(k)
        return _Rule(field, bad, self.key_track, explain)

    def first_word(self, bad: np.ndarray, t: int) -> int:
        """The index (into all words) of track ``t``'s first word in ``bad``."""
        s = int(self.word_start[t])
        return s + int(np.flatnonzero(bad[s:s + int(self.n_words[t])])[0])

    def key_of_word(self, t: int, w: int) -> int:
        """The key of track ``t`` that word ``w`` (an index into all words) belongs to."""
        s = int(self.key_start[t])
        codes = self.codes[s:s + int(self.n_keys[t])]
        return int(np.searchsorted(np.cumsum(codes), w - int(self.word_start[t]), side="right"))


def _frame_rules(flat: _Flat, frame_count: int | None, strict: bool) -> list[_Rule]:
    frames, codes = flat.frames, flat.codes
    first = np.zeros(len(frames), dtype=bool)
    first[flat.key_start] = True
    last = np.zeros(len(frames), dtype=bool)
    last[flat.key_start + flat.n_keys - 1] = True
    rules = [flat.per_key("track_codes.packed", (codes < 0) | (codes > 3),
                          lambda k: f"flag code {int(codes[k])} is not 0-3"),
             flat.per_key("track_frames.inner", first & (frames != 0),
                          lambda k: f"the first key must be at frame 0, got {int(frames[k])}")]
    if frame_count is not None:
        top = frame_count - 1
        rules += [flat.per_key("track_frames.inner", last & (frames != top),
                               lambda k: f"the last key must be at frame {top} (frame_count - 1), "
                                         f"got {int(frames[k])}"),
                  flat.per_key("track_frames.inner", (frames < 0) | (frames > top),
                               lambda k: f"frame {int(frames[k])} is outside 0..{top}")]
    if strict:
        down = np.zeros(len(frames), dtype=bool)
        down[1:] = (frames[1:] < frames[:-1]) & ~first[1:]
        rules.append(flat.per_key("track_frames.inner", down,
                                  lambda k: f"frame {int(frames[k])} comes after frame "
                                            f"{int(frames[k - 1])}; frames must not decrease"))
    return rules


def _offsets_bad(flat: _Flat) -> np.ndarray:
    """Per track: it has ``word_offsets`` and they are not 0 and its running word count."""
    bad = np.zeros(len(flat.n_keys), dtype=bool)
    given = [t for t, o in enumerate(flat.offsets) if o is not None]
    if not given:
        return bad
    running = np.concatenate(([0], np.cumsum(flat.codes)))
    bounds = flat.key_start + flat.n_keys
    # per track: n_keys + 1 offsets, 0 first, then its running word count
    wanted = ranges(flat.key_start[given], flat.n_keys[given] + 1)
    base = np.repeat(running[flat.key_start[given]], flat.n_keys[given] + 1)
    expected = running[wanted] - base
    try:
        got = np.concatenate([flat.offsets[t] for t in given])
    except ValueError:
        got = None
    if got is not None and got.shape == expected.shape and np.array_equal(got, expected):
        return bad
    for t in given:  # something differs: find the tracks
        s, e = int(flat.key_start[t]), int(bounds[t])
        want = running[s:e + 1] - running[s]
        o = flat.offsets[t]
        assert o is not None
        bad[t] = o.shape != want.shape or not np.array_equal(o, want)
    return bad


def _word_rules(flat: _Flat, strict: bool) -> list[_Rule]:
    codes, words = flat.codes, flat.words
    called_for = np.add.reduceat(codes, flat.key_start) if len(codes) else np.zeros(0, np.int64)
    offsets_bad = _offsets_bad(flat)
    big = (words < 0) | (words > U2_MAX)
    rules = [
        _Rule("key.words", called_for != flat.n_words, None,
              lambda t: (-1, f"{int(flat.n_words[t])} words, but the flag codes call for "
                             f"{int(called_for[t])}")),
        _Rule("key.words", offsets_bad, None,
              lambda t: (-1, "word_offsets disagree with the flag codes")),
        _Rule("key.words", big, flat.word_track,
              lambda t: (-1, f"word {int(words[flat.first_word(big, t)])} does not fit u16"))]
    if strict:
        special = (words & HALF_EXP_MASK) == HALF_EXP_MASK

        def not_finite(t: int) -> tuple[int, str]:
            w = flat.first_word(special, t)
            return flat.key_of_word(t, w), f"word 0x{int(words[w]):04x} is not a finite binary16 value"
        rules.append(_Rule("key.words", special, flat.word_track, not_finite))
    return rules


def check_keys(tracks: Sequence[TrackLike], frame_count: int | None, *, strict: bool = True,
               label: Callable[[int, Any], str] | None = None) -> CheckedKeys:
    """Check the keys of a record's tracks and gather them.

    Per track, in this order: frames, flags and words are 1-D integer arrays; at least 2
    keys; one flag per key; flags 0-3; the first key at frame 0; the last at
    ``frame_count - 1`` and every frame inside 0..frame_count-1 (when ``frame_count`` is
    given); with ``strict``, frames never decrease; as many words as the flags call for;
    ``word_offsets`` (if the track has them) agree; words fit u16; with ``strict``, every
    word is a finite binary16. The first broken rule of the first broken track raises
    MotnError naming the track (``label(i, track)``, by default :func:`track_label`) and
    key. When nothing is broken the work is whole-array numpy over all tracks at once.
    """
    name = label or (lambda i, t: track_label(i, t.bone_id, t.channel, t.axis))
    flat, shape_error = _gather(tracks, frame_count, name)
    if len(flat.n_keys):
        rules = _frame_rules(flat, frame_count, strict) + _word_rules(flat, strict)
        firsts = [r.first_track() for r in rules]
        broken = [t for t in firsts if t is not None]
        if broken:
            t = min(broken)
            rule = rules[firsts.index(t)]  # the first rule this track breaks
            j, text = rule.explain(t)
            where = name(t, tracks[t]) + (f", key {j}" if j >= 0 else "")
            raise MotnError(f"{where}: {text}", field=rule.field)
    if shape_error is not None:
        raise shape_error
    return CheckedKeys(flat.n_keys, flat.frames, flat.codes, flat.words)


def table_keeps_rules(table: Any, frame_count: int, *, strict: bool = True) -> bool:
    """Whether a record's key table (:class:`motn_kaitai.decode.KeyTable`) keeps every rule
    :func:`check_keys` and the writer's block-1 checks apply to its tracks: whole-array
    numpy over the table, no per-track work. It only says yes or no; the writer checks a
    table that says no track by track, which names the first broken rule."""
    ko = np.asarray(table.key_offsets)
    bone, slot = np.asarray(table.bone), np.asarray(table.slot)
    frames, codes = np.asarray(table.frames), np.asarray(table.flags)
    wo, words = np.asarray(table.word_offsets), np.asarray(table.words)
    n = len(bone)
    if not all(a.ndim == 1 and (not a.size or a.dtype.kind in "iu")
               for a in (ko, bone, slot, frames, codes, wo, words)):
        return False
    if len(slot) != n or len(ko) != n + 1 or ko[0] != 0 or ko[-1] != len(frames) \
            or len(codes) != len(frames) or len(wo) != len(frames) + 1:
        return False
    if not n:
        return not len(words) and not wo[-1]
    n_keys = np.diff(ko)
    frames, codes = frames.astype(np.int64), codes.astype(np.int64)
    if n_keys.min() < 2 or n_keys.max() - 2 > U2_MAX:
        return False
    if bone.min() < 0 or bone.max() > MAX_BONE_ID or slot.min() < 0 or slot.max() > 5:
        return False
    if codes.min() < 0 or codes.max() > 3:
        return False
    first, last = ko[:-1], ko[1:] - 1
    if frames[first].any() or np.any(frames[last] != frame_count - 1) \
            or frames.min() < 0 or frames.max() > frame_count - 1:
        return False
    same_bone = bone[1:] == bone[:-1]
    if np.any(same_bone & (slot[1:] <= slot[:-1])):  # a bone's tracks go px .. rz, each once
        return False
    if strict:
        if np.any(bone[1:] < bone[:-1]):
            return False
        down = frames[1:] < frames[:-1]
        down[last[:-1]] = False  # a new track starts at frame 0 again
        if down.any():
            return False
    if wo[0] != 0 or not np.array_equal(np.diff(wo), codes) or wo[-1] != len(words):
        return False
    if len(words) and (words.min() < 0 or words.max() > U2_MAX):
        return False
    return not (strict and np.any((words.astype(np.int64) & HALF_EXP_MASK) == HALF_EXP_MASK))
