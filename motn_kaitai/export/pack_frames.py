"""Edits to a sampled or prop record's ``frame_tracks``, written into its bytes by ``motn pack``.

A per-frame record is packed from its ``raw`` bytes; the values its ``frame_tracks`` show
are those bytes decoded (``motn_kaitai.kinds``). So that no field the dump shows changes
without effect, each track's keys are compared with the decoded record: a changed
``value`` (or, with the value left out, a changed word) is written into the record as the
views' ``set_values`` would write it, and anything the record cannot hold (another frame,
a slope, a key more or less, a changed channel, the read-only header objects) is refused
with a message that says what can be edited (docs/DUMP-JSON.md, "Sampled and prop tracks").
"""
from __future__ import annotations

import math
from operator import itemgetter
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import MotnError
from ..kinds import (Channel, PropRecord, SampledRecord, angle_words, decode_kind, decode_words,
                     encode_kind, half_words)
from ..layout import rotation_scale
from .pack_fields import DumpError, check_keys, check_known

if TYPE_CHECKING:
    from .pack import PackOptions

__all__ = ["frame_record_raw"]

_HOW = "edit a key's 'value' (or its one word in 'words', with 'value' removed)"


def frame_record_raw(r: dict, kind: str, frame_count: int, raw: bytes, path: str, unit: str,
                     opts: PackOptions) -> bytes:
    """The bytes of the sampled or prop record ``r`` (its JSON object) with the edits made to
    its ``frame_tracks`` written in: ``raw`` itself when there are none."""
    tracks = r.get("frame_tracks")
    if tracks is None:
        return raw  # left out: the record as its bytes say
    if type(tracks) is not list:
        raise DumpError(f"{path}.frame_tracks", "expected an array")
    try:
        view = decode_kind(raw, frame_count)
    except MotnError as exc:
        raise DumpError(f"{path}.raw", f"does not decode as a {kind} record: {exc}") from None
    if not isinstance(view, SampledRecord if kind == "sampled" else PropRecord):
        raise DumpError(f"{path}.raw", f"the bytes are not a {kind} record (their rig word says so)")
    header = r.get(kind)
    if header is not None and header != view.to_dict():
        raise DumpError(f"{path}.{kind}", f"the {kind} object is read-only: it is what 'raw' "
                                          f"decodes to (to change the layout, edit 'raw'; to "
                                          f"change values, {_HOW})")
    channels = view.channels()
    if len(tracks) != len(channels):
        raise DumpError(f"{path}.frame_tracks", f"{len(tracks)} tracks; this {kind} record has "
                                                f"{len(channels)} channels, one track each "
                                                f"(tracks cannot be added or removed)")
    edited = False
    for i, (t, channel) in enumerate(zip(tracks, channels)):
        words = _track_words(t, channel, f"{path}.frame_tracks[{i}]", unit, opts)
        if words is not None:
            _write(view, i, channel, words, f"{path}.frame_tracks[{i}]")
            edited = True
    return encode_kind(view) if edited else raw


def _identity(channel: Channel, version: int) -> dict[str, Any]:
    """What a track of ``channel`` says about itself in a dump of ``version`` (besides its
    keys): version 2 labelled a sampled hinge's one angle axis "x"."""
    prop = channel.node_index is not None
    axis = "x" if channel.hinge and version == 2 else channel.axis
    out: dict[str, Any] = {"bone_id": None if prop else channel.bone_id,
                           "channel": channel.channel, "axis": axis,
                           "encoding": channel.encoding}
    if prop:
        out["node_index"] = channel.node_index
    if channel.hinge:
        out["hinge"] = True
    return out


def _track_words(t: Any, channel: Channel, path: str, unit: str, opts: PackOptions
                 ) -> np.ndarray | None:
    """The track's words as edited (uint16, one per sample), or None when unedited."""
    if type(t) is not dict:
        raise DumpError(path, "expected an object")
    check_known(t, "frame_track", path, opts.issues)
    for name, want in _identity(channel, opts.version).items():
        if t.get(name) != want:
            raise DumpError(f"{path}.{name}", f"{t.get(name)!r}, but this track of the record is "
                                              f"{want!r}: a per-frame track's {name} follows from "
                                              f"the record (only its values can be edited: {_HOW})")
    keys = t.get("keyframes")
    n = len(channel.words)
    if type(keys) is not list or len(keys) != n:
        got = len(keys) if type(keys) is list else "no"
        raise DumpError(f"{path}.keyframes", f"{got} keys; a per-frame track has one key per "
                                             f"frame ({n}): keys cannot be added or removed")
    stored = np.asarray(channel.words, dtype=np.uint16)
    decoded = decode_words(stored, channel.encoding, unit)
    if _as_dumped(keys, stored, decoded):
        check_keys(keys, lambda j: f"{path}.keyframes[{j}]", opts.issues, all_present=True)
        return None
    check_keys(keys, lambda j: f"{path}.keyframes[{j}]", opts.issues, all_present=False)
    out = stored.copy()
    for j, key in enumerate(keys):
        out[j] = _key_word(key, j, int(stored[j]), float(decoded[j]), channel,
                           f"{path}.keyframes[{j}]", unit)
    if np.array_equal(out, stored):
        return None
    _note_rounding(out, keys, channel, path, unit, opts)
    return out


_FIELDS = [itemgetter(f) for f in ("frame", "flags", "words", "value", "slope_in", "slope_out")]


def _as_dumped(keys: list, stored: np.ndarray, decoded: np.ndarray) -> bool:
    """Whether every key of a per-frame track is exactly as the dump writes it for these
    words (all six fields, frames 0.., flags 1, slopes 0): compared as whole lists, so an
    unedited track costs a few list comparisons, not a pass per key."""
    n = len(keys)
    try:
        frames, flags, words, values, s_in, s_out = (list(map(get, keys)) for get in _FIELDS)
    except (KeyError, TypeError):
        return False
    return (frames == list(range(n)) and flags.count(1) == n and s_in.count(0) == n
            and s_out.count(0) == n and words == [[w] for w in stored.tolist()]
            and values == decoded.tolist())


def _key_word(key: Any, j: int, stored: int, decoded: float, channel: Channel, path: str,
              unit: str) -> int:
    """The word one key of a per-frame track asks for."""
    if type(key) is not dict:
        raise DumpError(path, "expected an object")
    if key.get("frame") != j:
        raise DumpError(f"{path}.frame", f"frame {key.get('frame')!r}; the keys of a per-frame "
                                         f"track are its frames 0, 1, 2, ... (this is {j})")
    if key.get("flags", 1) != 1:
        raise DumpError(f"{path}.flags", "a per-frame key stores one word (flags 1)")
    for slope in ("slope_in", "slope_out"):
        if key.get(slope) not in (None, 0, 0.0):
            raise DumpError(f"{path}.{slope}", "a per-frame track has no slopes (0); "
                                               f"only values can be edited: {_HOW}")
    value = key.get("value")
    words = key.get("words")
    if value is not None and words is not None and words != [stored]:
        # the track was dumped from other bytes than 'raw' holds now: which one was edited
        # cannot be told, so neither silently undoes the other
        raise DumpError(f"{path}.words", f"{words!r}, but 'raw' holds [{stored}] for this frame: "
                                         f"'raw' and 'frame_tracks' disagree (edit one of them, "
                                         f"or drop 'frame_tracks' to pack 'raw' as it is)")
    if value is not None:
        if type(value) not in (int, float) or not math.isfinite(value):
            raise DumpError(f"{path}.value", "expected a finite number")
        if value == decoded:
            return stored
        return _encode(float(value), channel, unit, path)
    if words is None:
        return stored
    if type(words) is not list or len(words) != 1 or type(words[0]) is not int \
            or not 0 <= words[0] <= 0xFFFF:
        raise DumpError(f"{path}.words", "expected one u16 word")
    return words[0]


def _encode(value: float, channel: Channel, unit: str, path: str) -> int:
    try:
        if channel.encoding == "angle16":
            radians = value * 2.0 * math.pi / rotation_scale(unit)
            return int(angle_words(radians).view(np.uint16))
        return int(half_words(value))
    except MotnError as exc:
        raise DumpError(f"{path}.value", exc.reason) from None


def _note_rounding(words: np.ndarray, keys: list, channel: Channel, path: str, unit: str,
                   opts: PackOptions) -> None:
    """A note when an edited value could not be stored exactly (the largest difference)."""
    stored = decode_words(words, channel.encoding, unit)
    worst, at = 0.0, -1
    for j, key in enumerate(keys):
        value = key.get("value")
        if type(value) in (int, float) and abs(value - stored[j]) > worst:
            worst, at = abs(value - float(stored[j])), j
    if at >= 0:
        what = "binary16" if channel.encoding == "binary16" else "1/65536 turn"
        opts.notes.append(f"{path}.keyframes[{at}].value: {keys[at]['value']:.6g} is stored as "
                          f"{float(stored[at]):.6g} ({what} rounding; the largest of this track)")


def _write(view: SampledRecord | PropRecord, i: int, channel: Channel, words: np.ndarray,
           path: str) -> None:
    """Put one channel's words into the record (a prop constant becomes an array)."""
    if isinstance(view, SampledRecord):
        view.words[:, i] = words
        return
    node = view.nodes[channel.node_index or 0]
    a = "xyz".index(channel.axis)
    if channel.channel == "pos":
        if not (words == words[0]).all():
            raise DumpError(f"{path}.keyframes", "a prop node's position is one constant (no "
                                                 "position arrays are known): give every frame "
                                                 "the same value")
        node.position_words[a] = words[0]
    elif channel.channel == "rot":
        node.angle_array_words[a] = words.view(np.int16).copy()
    else:
        if node.scale_array_words is None:
            node.scale_array_words = np.tile(node.scale_words, (view.num_samples, 1)).astype(np.uint16)
        node.scale_array_words[:, a] = words
