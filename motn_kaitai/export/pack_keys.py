"""The keyframed records of a dump: their tracks and keys read into key tables at once
(numpy over every key of the dump), each edited value or slope re-encoded, and every
refusal named by its JSON path. Used by :mod:`motn_kaitai.export.pack`."""
from __future__ import annotations

import math
from itertools import chain
from operator import itemgetter
from typing import TYPE_CHECKING, Any

import numpy as np

from ..encode import encode_key
from ..decode import KeyTable
from ..layout import SLOT_INDEX
from ..model import AXES, CHANNELS, Record
from .pack_fields import (DumpError, FieldIssues, check_keys, check_known)

from .pack_fields import _array, _field, _int, _object, _type_name

if TYPE_CHECKING:
    from .pack import PackOptions

_CHANNELS, _AXES = set(CHANNELS), set(AXES)
_NUM = (int, float)


# --- tracks and keys, in bulk -------------------------------------------------------------------

_DECODED = ("value", "slope_in", "slope_out")
_TRACK_FIELDS = frozenset({"bone_id", "bone_name", "channel", "axis", "keyframes"})


class _Paths:
    """JSON paths of the tracks and keys of a dump, from their positions in the flat lists."""

    def __init__(self, keyframed: list[tuple[int, dict, Record]], t_rec: list[int],
                 t_local: list[int]) -> None:
        self.keyframed, self.t_rec, self.t_local = keyframed, t_rec, t_local
        self.starts = np.zeros(1, np.int64)

    def track(self, i: int) -> str:
        return f"records[{self.keyframed[self.t_rec[i]][0]}].tracks[{self.t_local[i]}]"

    def key(self, j: int) -> str:
        i = int(np.searchsorted(self.starts, j, side="right")) - 1
        return f"{self.track(i)}.keyframes[{j - int(self.starts[i])}]"


def _track_meta(track_items: list, paths: _Paths) -> list[tuple[int, str, str, list]]:
    """(bone, channel, axis, keyframes) per track, all checked at once; on any problem
    the track-by-track pass names it."""
    try:
        bones = list(map(itemgetter("bone_id"), track_items))
        channels = list(map(itemgetter("channel"), track_items))
        axes = list(map(itemgetter("axis"), track_items))
        key_lists = list(map(itemgetter("keyframes"), track_items))
        ok = (set(map(type, bones)) <= {int} and set(channels) <= _CHANNELS
              and set(axes) <= _AXES and set(map(type, key_lists)) <= {list}
              and 0 <= min(bones) and max(bones) <= 127 and min(map(len, key_lists)) >= 2)
    except (TypeError, KeyError):
        ok = False
    if not ok:
        for i, t in enumerate(track_items):
            _check_track(t, paths.track(i))
    return list(zip(bones, channels, axes, key_lists))


def _key_lists(keys_l: list, paths: _Paths, issues: FieldIssues
               ) -> tuple[list, list, list, list[list]]:
    """frames, flags, words and the three decoded fields of every key, types checked
    (flags and words are None in a new key given by its value alone)."""
    try:
        frames = list(map(itemgetter("frame"), keys_l))
    except (TypeError, KeyError):
        _find_bad_key(keys_l, paths.key)
        raise
    all_present = True
    fields = []
    for f in ("flags", "words", *_DECODED):
        try:
            fields.append(list(map(itemgetter(f), keys_l)))
        except KeyError:  # optional: absent means "as the words say"
            fields.append([key.get(f) for key in keys_l])
            all_present = False
    check_keys(keys_l, paths.key, issues, all_present=all_present)
    flags, words_l, given = fields[0], fields[1], fields[2:]
    _check_types(frames, (int,), "frame", "an integer", paths.key)
    _check_types(flags, (int, type(None)), "flags", "an integer", paths.key)
    _check_types(words_l, (list, type(None)), "words", "an array", paths.key)
    _check_int64(frames, "frame", paths.key)
    _check_int64(flags, "flags", paths.key)
    for f, values in zip(_DECODED, given):
        _check_types(values, (int, float, type(None)), f, "a number or null", paths.key)
    return frames, flags, words_l, given


def _new_keys(flags: list, words_l: list, given: list[list], paths: _Paths) -> np.ndarray:
    """Which keys come without ``words`` (new keys, given by their value and slopes): their
    words become [] and a flags left out -1 ("the smallest code"); a slope given alone is
    used for both sides. Such a key needs a value, and flags only with words."""
    new = np.fromiter((w is None for w in words_l), bool, len(words_l))
    for j in np.flatnonzero(new).tolist():
        if given[0][j] is None:
            raise DumpError(paths.key(j), "a key without 'words' needs a 'value' (and may give "
                                          "'slope_in', 'slope_out' and 'flags')")
        words_l[j] = []
        if flags[j] is None:
            flags[j] = -1
        if given[1][j] is None:
            given[1][j] = given[2][j]
        elif given[2][j] is None:
            given[2][j] = given[1][j]
    if not new.all():
        bad = next((j for j, c in enumerate(flags) if c is None), None)
        if bad is not None:
            raise DumpError(paths.key(bad), "missing field 'flags' (a key with 'words' gives "
                                            "its code; leave both out to encode from 'value')")
    return new


def _words_array(words_l: list[list], paths: _Paths) -> tuple[np.ndarray, np.ndarray]:
    """(words per key, all words) with each key's 0-3 u16 words checked."""
    n_words = np.fromiter(map(len, words_l), np.int64, len(words_l))
    flat = list(chain.from_iterable(words_l))
    if not set(map(type, flat)) <= {int}:
        j = next(j for j, ws in enumerate(words_l) if any(type(w) is not int for w in ws))
        raise DumpError(f"{paths.key(j)}.words", "expected an array of integers")
    if flat and (min(flat) < 0 or max(flat) > 0xFFFF):  # before numpy: it cannot hold 2**64
        k = next(k for k, w in enumerate(flat) if not 0 <= w <= 0xFFFF)
        j = int(np.searchsorted(np.cumsum(n_words), k, side="right"))
        raise DumpError(f"{paths.key(j)}.words", f"word {flat[k]} does not fit u16")
    words_a = np.array(flat, dtype=np.int64) if flat else np.zeros(0, np.int64)
    bad = np.flatnonzero(n_words > 3)
    if bad.size:
        raise DumpError(f"{paths.key(int(bad[0]))}.words",
                        f"{int(n_words[bad[0]])} words; a key stores 0 to 3")
    bad = np.flatnonzero((words_a < 0) | (words_a > 0xFFFF))
    if bad.size:
        j = int(np.searchsorted(np.cumsum(n_words), int(bad[0]), side="right"))
        raise DumpError(f"{paths.key(j)}.words", f"word {int(words_a[bad[0]])} does not fit u16")
    return n_words, words_a


def _decode_fields(words_a: np.ndarray, n_words: np.ndarray, key_scale: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(value, slope_in, slope_out) per key as the dump wrote them (model.Track.values_in,
    slopes_in), reading each key's words by their number."""
    w_start = np.concatenate(([0], np.cumsum(n_words)[:-1])) if len(n_words) else n_words
    halves = words_a.astype(np.uint16).view(np.float16).astype(np.float64)

    def word_at(pos: np.ndarray, has: np.ndarray) -> np.ndarray:
        out = np.zeros(len(n_words))
        out[has] = halves[pos[has]]
        return out

    with np.errstate(invalid="ignore", over="ignore"):
        value = word_at(w_start + n_words - 1, n_words > 0) * key_scale
        s_in = word_at(w_start, n_words >= 2) * key_scale
        s_out = np.where(n_words == 3, word_at(w_start + 1, n_words == 3) * key_scale, s_in)
    return value, s_in, s_out


def _edited(given: list[list], decoded: tuple, n_words: np.ndarray, code_a: np.ndarray
            ) -> tuple[np.ndarray, list[np.ndarray], list[np.ndarray]]:
    """Which keys were edited (a decoded field given and different, or flags changed),
    the given fields as floats (NaN where absent) and which of them differ."""
    given_a = [np.array(values, dtype=np.float64) for values in given]  # None becomes NaN
    with np.errstate(invalid="ignore"):
        differs = [~np.isnan(g) & (g != d) for g, d in zip(given_a, decoded)]
    return differs[0] | differs[1] | differs[2] | (n_words != code_a), given_a, differs


def _refuse_strict(j: int, given_a, decoded, differs, n_words, code_a, paths: _Paths) -> None:
    what = next((f for f in range(3) if differs[f][j]), None)
    if what is None:
        raise DumpError(f"{paths.key(j)}.flags", f"flags {int(code_a[j])} but {int(n_words[j])} "
                        f"words (--strict: words and flags must agree)")
    raise DumpError(f"{paths.key(j)}.{_DECODED[what]}",
                    f"{_DECODED[what]} {given_a[what][j]!r} is not what the words decode to "
                    f"({decoded[what][j]!r}); --strict refuses to re-encode")


def _tracks(keyframed: list[tuple[int, dict, Record]], scale: float, conventions: bool,
            opts: PackOptions) -> None:
    """Fill each keyframed record's tracks from its JSON, checking every key at once."""
    track_items: list = []
    t_rec: list[int] = []
    t_local: list[int] = []
    for n, (k, r, _) in enumerate(keyframed):
        tracks = _array(r, "tracks", f"records[{k}]")
        track_items.extend(tracks)
        t_rec.extend([n] * len(tracks))
        t_local.extend(range(len(tracks)))
    if not track_items:
        return
    paths = _Paths(keyframed, t_rec, t_local)
    _check_bone_names(track_items, paths)
    if not _only_track_fields(track_items):
        for i, t in enumerate(track_items):
            check_known(t, "track", paths.track(i), opts.issues)
    meta = _track_meta(track_items, paths)
    keys_l = list(chain.from_iterable(m[3] for m in meta))
    counts = np.fromiter((len(m[3]) for m in meta), np.int64, len(meta))
    starts = paths.starts = np.concatenate(([0], np.cumsum(counts)))
    frames, flags, words_l, given = _key_lists(keys_l, paths, opts.issues)
    new = _new_keys(flags, words_l, given, paths)
    code_a = np.array(flags, dtype=np.int64)
    bad = np.flatnonzero(((code_a < 0) & ~new) | (code_a > 3))
    if bad.size:
        raise DumpError(f"{paths.key(int(bad[0]))}.flags", f"{int(code_a[bad[0]])} is not a code 0-3")
    n_words, words_a = _words_array(words_l, paths)
    frame_a = np.array(frames, dtype=np.int64)
    _check_frames(frame_a, starts, counts, keyframed, t_rec, conventions, paths.key)

    key_scale = np.repeat(np.array([scale if m[1] == "rot" else 1.0 for m in meta]), counts)
    decoded = _decode_fields(words_a, n_words, key_scale)
    edited, given_a, differs = _edited(given, decoded, n_words, code_a)
    edited |= new
    if edited.any():
        if opts.strict:
            _refuse_strict(int(np.flatnonzero(edited)[0]), given_a, decoded, differs, n_words,
                           code_a, paths)
        for j in np.flatnonzero(edited).tolist():
            fields = [float(g[j]) if not math.isnan(g[j]) else float(d[j])
                      for g, d in zip(given_a, decoded)]
            kept = bool(new[j]) or int(n_words[j]) == int(code_a[j])
            code = int(code_a[j]) if code_a[j] >= 0 else 1  # -1: a new key's smallest code
            code_a[j], words_l[j] = _encode_key(fields, code, kept, float(key_scale[j]),
                                                paths.key(j))
        n_words = code_a.copy()
        flat = list(chain.from_iterable(words_l))
        words_a = np.array(flat, dtype=np.int64) if flat else np.zeros(0, np.int64)
        opts.notes.extend(_roundings(np.flatnonzero(edited), given_a, words_a, n_words, key_scale,
                                     starts, frame_a, paths))
        tracks_edited = np.unique(np.searchsorted(starts, np.flatnonzero(edited), side="right") - 1)
        opts.edited.update(keyframed[t_rec[t]][0] for t in tracks_edited.tolist())
    _make_tables(keyframed, meta, t_rec, starts, frame_a, code_a, n_words, words_a)


def _only_track_fields(track_items: list) -> bool:
    """Whether every track object has only the fields of a track (one pass in C)."""
    try:
        return set(chain.from_iterable(track_items)) <= _TRACK_FIELDS
    except TypeError:  # not all objects: the track-by-track pass names it
        return False


def _roundings(edited: np.ndarray, given_a: list[np.ndarray], words_a: np.ndarray,
               n_words: np.ndarray, key_scale: np.ndarray, starts: np.ndarray, frame_a: np.ndarray,
               paths: _Paths) -> list[str]:
    """One note per track whose edited keys binary16 could not hold exactly: the largest
    difference between a value or slope as given and as stored, and where it is."""
    stored = _decode_fields(words_a, n_words, key_scale)
    track_of = np.searchsorted(starts, edited, side="right") - 1
    edits_per_track = np.bincount(track_of) if len(track_of) else track_of
    worst: dict[int, tuple[float, int, int]] = {}  # track -> (difference, key, field)
    for j, t in zip(edited.tolist(), track_of.tolist()):
        for f in range(3):
            g = float(given_a[f][j])
            diff = 0.0 if math.isnan(g) else abs(g - float(stored[f][j]))
            if diff > worst.get(t, (0.0,))[0]:
                worst[t] = (diff, j, f)
    notes = []
    for t, (_, j, f) in sorted(worst.items()):
        n = int(edits_per_track[t])
        notes.append(f"{paths.key(j)}.{_DECODED[f]}: {float(given_a[f][j]):.6g} is stored as "
                     f"{float(stored[f][j]):.6g} (binary16 rounding; the largest of the {n} "
                     f"edited key{'s' if n != 1 else ''} of this track)")
    return notes


def _make_tables(keyframed, meta, t_rec, starts, frame_a, code_a, n_words, words_a) -> None:
    """Each keyframed record's key table (:class:`~motn_kaitai.decode.KeyTable`, slices of
    the flat arrays): no Track objects, which a whole-file dump would make by the ten
    thousand; ``Record.tracks`` makes views on the table when asked for."""
    word_ofs = np.concatenate(([0], np.cumsum(n_words)))
    bones = np.fromiter(map(itemgetter(0), meta), np.int64, len(meta))
    slots = np.fromiter(map(SLOT_INDEX.__getitem__, map(itemgetter(1, 2), meta)), np.int64,
                        len(meta))
    # the tracks of record n are t_first[n]:t_first[n + 1] (tracks are in record order)
    t_first = np.searchsorted(np.asarray(t_rec, np.int64), np.arange(len(keyframed) + 1))
    codes8, words16 = code_a.astype(np.uint8), words_a.astype(np.uint16)
    t_list, s_list, w_list = t_first.tolist(), starts.tolist(), word_ofs.tolist()
    for n, (_, _, rec) in enumerate(keyframed):
        t0, t1 = t_list[n], t_list[n + 1]
        k0, k1 = s_list[t0], s_list[t1]
        w0, w1 = w_list[k0], w_list[k1]
        rec._tracks = None
        rec.provide_key_table(KeyTable(rec.frame_count, bones[t0:t1], slots[t0:t1],
                                       starts[t0:t1 + 1] - k0, frame_a[k0:k1], codes8[k0:k1],
                                       word_ofs[k0:k1 + 1] - w0, words16[w0:w1]))


def _check_track(t: Any, path: str) -> None:
    """Raise DumpError for the first bad field of one track object."""
    t = _object(t, path)
    _int(t, "bone_id", path, 0, 127)
    channel = _field(t, "channel", path, str, what="a string")
    if channel not in _CHANNELS:
        raise DumpError(f"{path}.channel", f"expected 'pos' or 'rot', got {channel!r}")
    axis = _field(t, "axis", path, str, what="a string")
    if axis not in _AXES:
        raise DumpError(f"{path}.axis", f"expected 'x', 'y' or 'z', got {axis!r}")
    keys = _array(t, "keyframes", path)
    if len(keys) < 2:
        raise DumpError(f"{path}.keyframes", f"a track needs at least 2 keys (frame 0 and "
                                             f"the last frame), got {len(keys)}")


_INT64 = (-(1 << 63), (1 << 63) - 1)


def _check_int64(values: list, name: str, key_path) -> None:
    """JSON integers past int64 (numpy's arrays would raise OverflowError) named by path;
    the range checks after this one give the field's own bounds."""
    try:
        inside = not values or (min(values) >= _INT64[0] and max(values) <= _INT64[1])
    except TypeError:  # None among them (absent flags: re-encoded): look at each
        inside = all(v is None or _INT64[0] <= v <= _INT64[1] for v in values)
    if not inside:
        j = next(j for j, v in enumerate(values) if v is not None and not _INT64[0] <= v <= _INT64[1])
        raise DumpError(f"{key_path(j)}.{name}", f"{values[j]} is far outside the field's range")


def _check_types(values: list, kinds: tuple, name: str, what: str, key_path) -> None:
    if set(map(type, values)) <= set(kinds):
        return
    j = next(j for j, v in enumerate(values) if type(v) not in kinds)
    raise DumpError(f"{key_path(j)}.{name}", f"expected {what}, got {_type_name(values[j])}")


def _find_bad_key(keys_l: list, key_path) -> None:
    for j, key in enumerate(keys_l):
        if type(key) is not dict:
            raise DumpError(key_path(j), f"expected an object, got {_type_name(key)}")
        if "frame" not in key:
            raise DumpError(key_path(j), "missing field 'frame'")


def _check_frames(frames: np.ndarray, starts: np.ndarray, counts: np.ndarray, keyframed, t_rec,
                  conventions: bool, key_path) -> None:
    firsts, lasts = starts[:-1], starts[1:] - 1
    fc = np.array([keyframed[n][2].frame_count for n in t_rec], dtype=np.int64)
    bad = np.flatnonzero(frames[firsts] != 0)
    if bad.size:
        j = int(firsts[bad[0]])
        raise DumpError(f"{key_path(j)}.frame", f"the first key must be at frame 0, got {int(frames[j])}")
    bad = np.flatnonzero(frames[lasts] != fc - 1)
    if bad.size:
        j = int(lasts[bad[0]])
        raise DumpError(f"{key_path(j)}.frame", f"the last key must be at frame "
                        f"{int(fc[bad[0]]) - 1} (the record's frame_count - 1), got {int(frames[j])}")
    key_fc = np.repeat(fc, counts)
    bad = np.flatnonzero((frames < 0) | (frames > key_fc - 1))
    if bad.size:
        j = int(bad[0])
        raise DumpError(f"{key_path(j)}.frame", f"frame {int(frames[j])} is outside "
                        f"0..{int(key_fc[j]) - 1}")
    if conventions:
        down = np.flatnonzero(np.diff(frames) < 0) + 1
        down = down[~np.isin(down, firsts)]  # a new track starts at 0 again
        if down.size:
            j = int(down[0])
            raise DumpError(f"{key_path(j)}.frame", f"frame {int(frames[j])} comes after frame "
                            f"{int(frames[j - 1])}; frames must not decrease")


def _encode_key(fields: list[float], code: int, code_was_kept: bool, scale: float,
                path: str) -> tuple[int, list[int]]:
    """(code, words) of a key re-encoded from (value, slope_in, slope_out) in dump units:
    :func:`motn_kaitai.encode.encode_key`, its errors named by JSON path."""
    try:
        return encode_key(*fields, code=code, scale=scale, keep_code=not code_was_kept)
    except ValueError as exc:
        raise DumpError(f"{path}.{exc.args[1]}", exc.args[0]) from None


def _check_bone_names(track_items: list, paths: _Paths) -> None:
    """``bone_name`` is informative (pack ignores it) but, where given, a string or null."""
    names = [t.get("bone_name") for t in track_items if isinstance(t, dict)]
    if not set(map(type, names)) <= {str, type(None)}:
        i = next(i for i, t in enumerate(track_items) if isinstance(t, dict)
                 and type(t.get("bone_name")) not in (str, type(None)))
        raise DumpError(f"{paths.track(i)}.bone_name", "expected a string or null, got "
                        f"{_type_name(track_items[i]['bone_name'])}")
