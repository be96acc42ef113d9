"""The ``motn dump`` JSON text: the document of :mod:`~motn_kaitai.export.document` for a file or some of its
sequences, and its compact, pretty or streamed encoding (docs/DUMP-JSON.md)."""
from __future__ import annotations

import json
from itertools import chain
import math
from collections.abc import Iterable, Iterator
from typing import Any

import orjson

from ..bones import bone_name
from ..evaluate import record_table
from ..layout import SLOTS, RotationUnit
from ..model import FrameTrack, MotnFile, Record, Sequence, Track, rotation_scale, select
from . import document
from .dashgl import dashgl_sequence
from .document import Source, bulk_objects, json_floats, unit_values

def track_dicts(record: Record, unit: RotationUnit = "rad") -> list[dict[str, Any]]:
    """The ``tracks`` list of a keyframed record's sequence objects, built from its key
    table in one pass (plain lists first: per-element numpy access is ten times slower)."""
    if record.kind != "keyframed":
        return [_frame_track_dict(t, unit) for t in record.tracks]
    table = record_table(record)
    frames, flags = table.frames.tolist(), table.flags.tolist()
    words, ofs = table.words.tolist(), table.word_offsets.tolist()
    key_words = [words[a:b] for a, b in zip(ofs, ofs[1:])]
    values, slope_in, slope_out = unit_values(table, unit)
    keys = [{"frame": f, "flags": c, "words": w, "value": v, "slope_in": i, "slope_out": o}
            for f, c, w, v, i, o in zip(frames, flags, key_words, json_floats(values),
                                        json_floats(slope_in), json_floats(slope_out))]
    ko = table.key_offsets.tolist()
    rig = record.rig
    return [{"bone_id": bone, "bone_name": bone_name(bone, rig), "channel": SLOTS[slot][0],
             "axis": SLOTS[slot][1], "keyframes": keys[a:b]}
            for bone, slot, a, b in zip(table.bone.tolist(), table.slot.tolist(), ko, ko[1:])]


def _frame_track_dict(track: Track, unit: RotationUnit = "rad") -> dict[str, Any]:
    """A sampled or prop track (:class:`FrameTrack`): one key per frame, one word, no slopes."""
    assert isinstance(track, FrameTrack)
    out: dict[str, Any] = {"bone_id": int(track.bone_id), "bone_name": track.bone_name,
                           "channel": track.channel, "axis": track.axis}
    if track.node_index is not None:  # a prop node, not a skeleton bone
        out["bone_id"] = None
        out["node_index"] = track.node_index
    out["encoding"] = track.encoding
    if track.hinge:
        out["hinge"] = True
    values = json_floats(track.values_in(unit))
    out["keyframes"] = [{"frame": f, "flags": 1, "words": [w], "value": v, "slope_in": 0.0,
                         "slope_out": 0.0}
                        for f, w, v in zip(track.frames.tolist(), track.words.tolist(), values)]
    return out


def dump_dict(motn_file: MotnFile, names: Iterable[str | int] | None = None,
              dashgl: bool = False, sequences: Iterable[Sequence] | None = None, *,
              unit: RotationUnit = "rad", source: Source | None = None, encoded: bool = False
              ) -> dict[str, Any]:
    """The JSON document of ``motn dump`` as a dict (layout: docs/DUMP-JSON.md).

    ``names`` picks sequences by name or index (all when None); ``sequences``
    may pass the Sequence objects directly (e.g. wrapped in a progress bar)
    and overrides ``names``. A selection dumps only the records and extra
    blocks its entries use (``"complete": false`` unless it is every entry in
    table order). With ``dashgl=True`` the result maps each sequence name to
    its DashGL-layout track list instead. ``unit`` is the rotation unit of
    values and slopes ("rad", "deg" or "rev"; positions are metres);
    ``source`` (a :class:`Source`) fills the ``"source"`` header.

    With ``encoded``, each record's ``"tracks"`` list is held already encoded
    (an ``orjson.Fragment``, made as soon as the record is done): the document
    then takes a fraction of the memory, and only compact :func:`encode_json`
    can write it. ``motn dump`` uses this for compact JSON.
    """
    rotation_scale(unit)  # a bad unit is an error before any work
    seqs = list(sequences) if sequences is not None else select(motn_file, names)
    if dashgl:
        return {seq.name: dashgl_sequence(seq, unit) for seq in seqs}
    complete = len(seqs) == len(motn_file.sequences) and all(
        a is b for a, b in zip(seqs, motn_file.sequences))

    def tracks(record: Record) -> Any:
        dicts = track_dicts(record, unit)
        return orjson.Fragment(orjson.dumps(dicts)) if encoded else dicts

    with bulk_objects():
        return document.build(motn_file, seqs, complete=complete, unit=unit, source=source,
                                 tracks=tracks)


def damaged(doc: dict[str, Any]) -> list[str]:
    """The error messages of the damaged sequences in a ``dump_dict`` result: one per
    entry that is damaged itself or whose record is damaged."""
    if "sequences" in doc and "records" in doc:
        return document.damaged_messages(doc)
    return [v["error"] for v in doc.values() if isinstance(v, dict) and "error" in v]


def _is_leaf(obj: Any) -> bool:
    """A dict or list holding only scalars or lists of scalars (e.g. a keyframe)."""
    items = obj.values() if isinstance(obj, dict) else obj
    return all(not isinstance(v, (dict, list)) or
               (isinstance(v, list) and all(not isinstance(x, (dict, list)) for x in v))
               for v in items)


_NUMBERS = frozenset({int, float, bool, type(None)})
_SCALARS = _NUMBERS | {str}
_KEY_TEXT: dict[str, str] = {}  # a field name's JSON text and ": " (a dump has a few dozen)


def _dumps(obj: Any) -> str:
    return json.dumps(obj, separators=(", ", ": "), allow_nan=False)


def _leaf_text(obj: dict) -> str | None:
    """One dict as ``json.dumps(obj, separators=(", ", ": "))`` writes it, when it is a leaf
    (only scalars and lists of scalars); None when it is not. A keyframe (numbers and a
    list of numbers) is encoded by orjson and spaced, ten times faster: with no string in
    it, every "," and ":" of its text is a separator."""
    strings = False
    for v in obj.values():
        tv = type(v)
        if tv in _NUMBERS:
            if tv is float and not math.isfinite(v):
                raise ValueError("a non-finite number")  # the caller writes null for it
        elif tv is str:
            strings = True
        elif tv is list:
            for x in v:
                tx = type(x)
                if tx not in _SCALARS:
                    return None
                strings = strings or tx is str
        else:
            return None
    if strings or any("," in k or ":" in k or '"' in k or "\\" in k for k in obj):
        return _dumps(obj)
    return orjson.dumps(obj).decode().replace(",", ", ").replace(":", ": ")


#: Fields of the one-line objects a dump holds by the hundred thousand (keyframes, events).
_PLAIN_FIELDS = frozenset({"frame", "flags", "words", "value", "slope_in", "slope_out", "type",
                           "param", "args"})


def _plain_objects(obj: list, inner: str) -> str | None:
    """A list of keyframes (or events) as one text, one object a line, encoded by orjson in
    one call; None unless every item is an object of those fields holding numbers and lists
    of numbers, which the counts of its compact text prove (no string: two quotes per field;
    no nested object or list)."""
    if set(map(type, obj)) != {dict} or not set(chain.from_iterable(obj)) <= _PLAIN_FIELDS:
        return None
    text = orjson.dumps(obj).decode()  # NaN and infinity become null, as finite() makes them
    if text.count('"') != 2 * sum(map(len, obj)) or text.count("{") != len(obj) \
            or text.count("[") != 1 + text.count(":["):
        return None
    spaced = text[1:-1].replace(",", ", ").replace(":", ": ")
    return "[" + inner + spaced.replace("}, {", "}," + inner + "{")


def _pretty(obj: Any, indent: int, level: int, out: list[str]) -> None:
    """``obj`` indented by ``indent`` per level, each leaf (a keyframe, an entry, a list of
    numbers) on one line."""
    if type(obj) is list and obj and type(obj[0]) is dict:
        block = _plain_objects(obj, "\n" + " " * (indent * (level + 1)))
        if block is not None:
            out.append(block + "\n" + " " * (indent * level) + "]")
            return
    if type(obj) is dict:
        leaf = _leaf_text(obj) if obj else "{}"
        if leaf is not None:
            out.append(leaf)
            return
        items: list = list(obj.items())
    elif type(obj) is list:
        if not obj or _is_leaf(obj):
            out.append(_dumps(obj))
            return
        items = list(enumerate(obj))
    else:
        out.append(_dumps(obj))
        return
    pad, inner = " " * (indent * level), "\n" + " " * (indent * (level + 1))
    is_dict = type(obj) is dict
    out.append("{" if is_dict else "[")
    last = len(items) - 1
    for n, (k, v) in enumerate(items):
        if is_dict:
            key = _KEY_TEXT.get(k)
            if key is None:
                key = json.dumps(k) + ": "
                if len(_KEY_TEXT) < 256:
                    _KEY_TEXT[k] = key
            out.append(inner + key)
        else:
            out.append(inner)
        _pretty(v, indent, level + 1, out)
        if n < last:
            out.append(",")
    out.append("\n" + pad + ("}" if is_dict else "]"))


def finite(obj: Any) -> Any:
    """``obj`` with every non-finite float (NaN, infinity: only damaged binary16 words
    give them) replaced by None, so JSON gets ``null`` wherever a layout puts one."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite(v) for v in obj]
    return obj


def encode_json(doc: dict[str, Any], indent: int | None = None) -> bytes:
    """:func:`to_json` as UTF-8 bytes: compact output is encoded by orjson (ten times
    faster than the standard library on a whole-file dump; the same document).
    Non-finite numbers anywhere are written as ``null`` (orjson does so itself)."""
    if indent is None:
        return orjson.dumps(doc, option=orjson.OPT_APPEND_NEWLINE)
    out: list[str] = []
    try:
        _pretty(doc, indent, 0, out)
    except ValueError:  # a NaN or infinity that no layout function turned into None
        out = []
        _pretty(finite(doc), indent, 0, out)
    return ("".join(out) + "\n").encode("utf-8")


def json_chunks(doc: dict[str, Any]) -> Iterator[bytes]:
    """Compact :func:`encode_json` of a ``dump_dict`` result in pieces: everything up to the
    records, then one piece per record, then the end, so ``motn dump`` writes the document
    without holding its whole text as well. orjson's compact text of a value is the same
    alone as inside a document, so the pieces join to exactly ``encode_json(doc)``."""
    records = doc.get("records")
    if not isinstance(records, list) or not records or next(reversed(doc)) != "records":
        yield encode_json(doc)
        return
    head = orjson.dumps({**doc, "records": []})
    yield head[:-len(b"]}")]  # up to and including the records' "["
    for i, record in enumerate(records):
        yield (b"," if i else b"") + orjson.dumps(record)
    yield b"]}\n"


def to_json(doc: dict[str, Any], indent: int | None = None) -> str:
    """Serialise a ``dump_dict`` result: compact, or with ``indent`` spaces per
    level and each keyframe (any object of plain values) kept on one line.
    Non-finite numbers anywhere in it are written as ``null``."""
    return encode_json(doc, indent).decode("utf-8")
