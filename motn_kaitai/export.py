"""Export a loaded MOTN file as JSON (the stable ``motn dump`` layout), CSV, or
the JSON layout of the original DashGL tool. See docs/DUMP-JSON.md.

>>> from motn_kaitai import load, export, sample_path
>>> d = export.dump_dict(load(sample_path()), names=["GEN_CODES"])
>>> d["records"][d["sequences"][0]["record"]]["tracks"][0]["keyframes"][0]
{'frame': 0, 'flags': 0, 'words': [], 'value': 0.0, 'slope_in': 0.0, 'slope_out': 0.0}
"""
from __future__ import annotations

import csv
import gc
import io
import json
import math
import re
from collections import Counter
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from functools import lru_cache
from typing import Any

import numpy as np
import orjson

from . import dump_layout
from .bones import bone_name
from .decode import KeyTable, key_slope_words
from .dump_layout import DUMP_FORMAT_VERSION, Source
from .errors import MotnError
from .evaluate import record_table
from .layout import SLOTS, RotationUnit, half_to_float
from .model import FrameTrack, MotnFile, Record, Sequence, Track, rotation_scale

__all__ = ["select", "lookup", "dump_dict", "to_json", "to_csv", "damaged", "unrepresentable",
           "csv_chunks", "json_chunks", "CSV_COLUMNS", "DUMP_FORMAT_VERSION", "Source"]

CSV_COLUMNS = ("sequence_index", "sequence", "bone_id", "bone_name", "channel", "axis",
               "key", "frame", "flags", "words", "value", "slope_in", "slope_out", "unit",
               "node_index")


def value_unit(channel: str, unit: RotationUnit = "rad") -> str:
    """The unit of a channel's values: ``"m"`` for positions, ``unit`` for rotations
    (slopes are that unit per second)."""
    return unit if channel == "rot" else "" if channel == "scale" else "m"


def select(motn_file: MotnFile, names: Iterable[str | int] | None = None) -> list[Sequence]:
    """The sequences named by ``names`` (names, or table indexes as ints or
    digit strings), in the order given; all sequences when ``names`` is None
    or empty. An unknown name raises KeyError listing close matches."""
    if not names:
        return list(motn_file.sequences)
    chosen = []
    for key in names:
        chosen.append(lookup(motn_file, key))
    return chosen


def lookup(motn_file: MotnFile, key: str | int) -> Sequence:
    """One sequence by name, or by table index (an int or a string of digits
    that is not itself a name; negative indexes count from the end, as in Python)."""
    if isinstance(key, bool) or not isinstance(key, (int, str)):
        raise TypeError(f"a sequence is named by a name or an index, not {type(key).__name__}")
    if isinstance(key, int) or (re.fullmatch(r"-?[0-9]+", key) and key not in motn_file.names):
        i, n = int(key), len(motn_file.sequences)
        if not -n <= i < n:
            raise KeyError(f"no sequence #{i}; the file has {n}"
                           + (f" (0..{n - 1}, or -{n}..-1 from the end)" if n else ""))
        return motn_file.sequences[i]
    return motn_file[key]


#: The record kinds each export layout can hold. A sequence of another kind is
#: left out of that layout, and :func:`unrepresentable` says so.
LAYOUT_KINDS = {"json": ("keyframed", "sampled", "prop"), "csv": ("keyframed", "sampled", "prop"),
                "dashgl": ("keyframed",)}


def unrepresentable(sequences: Iterable[Sequence], layout: str) -> list[str]:
    """One message per sequence that ``layout`` ("json", "csv" or "dashgl") cannot
    hold, so that a caller never drops one silently."""
    if layout not in LAYOUT_KINDS:
        raise ValueError(f"layout must be one of {', '.join(LAYOUT_KINDS)}, not {layout!r}")
    kinds = LAYOUT_KINDS[layout]
    return [f"sequence {s.name!r}: a {s.kind} record has no {layout} form; it is left out "
            f"(the JSON dump holds it)" for s in sequences if s.kind not in kinds]


def _num(x: Any) -> float | None:
    """A JSON number; non-finite floats (possible only in damaged data) become null."""
    f = float(x)
    return f if math.isfinite(f) else None


def _halves(words: np.ndarray) -> np.ndarray:
    """Raw block-5 words read as IEEE binary16 floats (no unit conversion)."""
    return half_to_float(words)


def _floats(a: np.ndarray) -> list[float | None]:
    values = np.asarray(a, dtype=np.float64)
    if np.isfinite(values).all():
        return values.tolist()
    return [_num(x) for x in values]


def unit_values(table: KeyTable, unit: RotationUnit = "rad") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per key of a table, (value, slope_in, slope_out) with rotations in ``unit``, exactly
    as :meth:`Track.values_in` and :meth:`Track.slopes_in` give them track by track."""
    if unit == "rad":
        return (table.values(), *table.slopes())
    scale = np.where(table.is_rotation_key, rotation_scale(unit), 1.0)
    s_in, s_out = key_slope_words(table.flags, table.word_offsets, table.words)
    return (half_to_float(table.value_words()) * scale, half_to_float(s_in) * scale,
            half_to_float(s_out) * scale)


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
            for f, c, w, v, i, o in zip(frames, flags, key_words, _floats(values),
                                        _floats(slope_in), _floats(slope_out))]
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
    values = _floats(track.values_in(unit))
    out["keyframes"] = [{"frame": f, "flags": 1, "words": [w], "value": v, "slope_in": 0.0,
                         "slope_out": 0.0}
                        for f, w, v in zip(track.frames.tolist(), track.words.tolist(), values)]
    return out


def _dashgl_track(track: Track, unit: RotationUnit = "rad") -> dict[str, Any]:
    # DashGL's layout: "easing" holds the stored slope halfwords as plain half
    # floats (one for code 2, in and out for code 3, none otherwise) and a
    # key without data has value 0. Values are in the library's units.
    frames = []
    values = track.values_in(unit)
    for j in range(track.num_keys):
        stored = _halves(track.key_words(j))
        frames.append({"frame": int(track.frames[j]),
                       "easing": [_num(x) for x in stored[:-1]],
                       "value": _num(values[j]) if len(stored) else 0.0})
    return {"boneId": int(track.bone_id), "type": track.channel, "axis": track.axis,
            "frames": frames}


def dashgl_sequence(seq: Sequence, unit: RotationUnit = "rad") -> list[dict[str, Any]] | dict[str, str]:
    """One sequence in DashGL's layout: a list of ``{boneId, type, axis, frames}``,
    or ``{"error": ...}`` when it is damaged."""
    try:
        return [_dashgl_track(t, unit) for t in seq.tracks]
    except MotnError as exc:
        return {"error": str(exc.with_context(sequence=seq.name))}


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
        return dump_layout.build(motn_file, seqs, complete=complete, unit=unit, source=source,
                                 tracks=tracks)


def damaged(doc: dict[str, Any]) -> list[str]:
    """The error messages of the damaged sequences in a ``dump_dict`` result: one per
    entry that is damaged itself or whose record is damaged."""
    if "sequences" in doc and "records" in doc:
        return dump_layout.damaged_messages(doc)
    return [v["error"] for v in doc.values() if isinstance(v, dict) and "error" in v]


def _is_leaf(obj: Any) -> bool:
    """A dict or list holding only scalars or lists of scalars (e.g. a keyframe)."""
    items = obj.values() if isinstance(obj, dict) else obj
    return all(not isinstance(v, (dict, list)) or
               (isinstance(v, list) and all(not isinstance(x, (dict, list)) for x in v))
               for v in items)


def _pretty(obj: Any, indent: int, level: int, out: list[str]) -> None:
    if not isinstance(obj, (dict, list)) or not obj or _is_leaf(obj):
        out.append(json.dumps(obj, separators=(", ", ": "), allow_nan=False))
        return
    pad, inner = " " * (indent * level), " " * (indent * (level + 1))
    items = list(obj.items()) if isinstance(obj, dict) else list(enumerate(obj))
    out.append("{" if isinstance(obj, dict) else "[")
    for n, (k, v) in enumerate(items):
        out.append("\n" + inner + (json.dumps(k) + ": " if isinstance(obj, dict) else ""))
        _pretty(v, indent, level + 1, out)
        if n < len(items) - 1:
            out.append(",")
    out.append("\n" + pad + ("}" if isinstance(obj, dict) else "]"))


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


@contextmanager
def bulk_objects() -> Iterator[None]:
    """Pause the cyclic garbage collector while building many small acyclic objects
    (dicts, lists, rows): its passes would otherwise take most of a whole-file dump."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


@lru_cache(maxsize=1)
def _hex_words() -> np.ndarray:
    """Every u16 as 4-digit lower-case hex (the CSV ``words`` column), as an object array
    so a whole column is one gather."""
    return np.array([f"{w:04x}" for w in range(1 << 16)], dtype=object)


@lru_cache(maxsize=1)
def _int_table() -> np.ndarray:
    """``str(i)`` for every u16, as an object array (frames and key indexes are u16)."""
    return np.array([str(i) for i in range(1 << 16)], dtype=object)


def _int_texts(a: np.ndarray) -> np.ndarray:
    """``str(int(x))`` of each element, as an object array."""
    a = np.asarray(a, dtype=np.int64)
    if not a.size or (a.min() >= 0 and a.max() < 1 << 16):
        return _int_table()[a]
    return np.array([str(x) for x in a.tolist()], dtype=object)


def float_texts(values: np.ndarray) -> list[str]:
    """``[repr(float(x)) for x in values]``, fast. orjson prints the same shortest
    round-trip digits as repr, a hundred times faster; it spells exponents and tiny
    or non-finite numbers differently, so those few go through repr.
    (tests/test_cli.py checks this against repr for every value a key can have.)"""
    values = np.asarray(values, dtype=np.float64)
    texts = orjson.dumps(values, option=orjson.OPT_SERIALIZE_NUMPY)[1:-1].decode().split(",")
    if not len(values):
        return []
    with np.errstate(invalid="ignore"):
        size = np.abs(values)
        odd = np.flatnonzero(~(size < 1e16) | ((size < 1e-4) & (size != 0)))
    for i in odd.tolist():
        texts[i] = repr(float(values[i]))
    return texts


def _csv_number_texts(values: np.ndarray) -> list[str]:
    """:func:`float_texts` for CSV fields: a non-finite number (only from NaN or infinity
    words) is an empty field, as it is null in the JSON (docs/DUMP-JSON.md)."""
    texts = float_texts(values)
    for i in np.flatnonzero(~np.isfinite(values)).tolist():
        texts[i] = ""
    return texts


@lru_cache(maxsize=1)
def _hex_chars() -> np.ndarray:
    """(65536, 5) uint8: every u16 as 4 lower-case hex digits and a space."""
    return np.frombuffer("".join(f"{w:04x} " for w in range(1 << 16)).encode("ascii"),
                         dtype=np.uint8).reshape(-1, 5)


def _key_words_texts(words: np.ndarray, word_offsets: np.ndarray) -> list[str]:
    """Per key, its words as space-separated hex ("" for none): one byte string with a
    "|" after each key, split once (a join per key costs ten times more)."""
    offsets = np.asarray(word_offsets, dtype=np.int64)
    counts = np.diff(offsets)
    chars = _hex_chars()[words]  # a copy: the end marks below do not touch the table
    chars[offsets[1:][counts > 0] - 1, 4] = ord("|")
    flat = chars.ravel()
    empty = np.flatnonzero(counts == 0)
    if len(empty):  # keys without words: a mark at their place
        flat = np.insert(flat, 5 * offsets[empty], ord("|"))
    return flat.tobytes().decode("ascii").split("|")[:-1]


def _rows_text(heads: list[str], tails: list[str], counts: np.ndarray,
               columns: list[Any]) -> str:
    """CSV lines (each ending in a newline) of one record, without the two sequence columns:
    per track ``heads[i]`` (its first columns) and ``tails[i]`` (its last), per key the
    texts of ``columns``. All fields go into one list, each line's tail and the next
    line's head as one field, and are joined by one ``",".join``."""
    n = int(np.sum(counts))
    if not n:
        return ""
    width = len(columns) + 1
    fields: list[Any] = [None] * (width * n + 1)
    for i, column in enumerate(columns):
        fields[i + 1::width] = column.tolist() if isinstance(column, np.ndarray) else column
    # tail of each key's line, newline, head of the next: per track, the same text but at
    # its last key (the next track's head follows); the file's last line has no next head
    tracks = np.flatnonzero(counts)
    heads_used = [heads[i] for i in tracks.tolist()]
    tails_used = [tails[i] for i in tracks.tolist()]
    inner = [t + "\n" + h for t, h in zip(tails_used, heads_used)]
    step = [t + "\n" + h for t, h in zip(tails_used, heads_used[1:])] + [tails_used[-1] + "\n"]
    joints = np.repeat(np.array(inner, dtype=object), counts[tracks])
    joints[np.cumsum(counts[tracks]) - 1] = step
    fields[0] = heads_used[0]
    fields[width::width] = joints.tolist()
    return ",".join(fields)


def _csv_text(record: Record, unit: RotationUnit = "rad") -> str:
    """The CSV lines of a keyframed record's keys, without the two sequence columns; a
    non-finite value or slope (only from NaN or infinity words) is an empty field."""
    table = record_table(record)
    ko = np.asarray(table.key_offsets, dtype=np.int64)
    counts = np.diff(ko)
    n = int(ko[-1]) if len(ko) else 0
    key_index = np.arange(n, dtype=np.int64) - np.repeat(ko[:-1], counts)
    texts = _csv_number_texts(np.concatenate(unit_values(table, unit)))
    rig = record.rig
    slots = table.slot.tolist()
    heads = [_csv_track_head(bone, slot, rig) for bone, slot in zip(table.bone.tolist(), slots)]
    tails = [f"{value_unit(SLOTS[slot][0], unit)}," for slot in slots]  # node_index empty: a bone
    return _rows_text(heads, tails, counts, [
        _int_texts(key_index), _int_texts(table.frames), _int_texts(table.flags),
        _key_words_texts(table.words, table.word_offsets),
        texts[:n], texts[n:2 * n], texts[2 * n:]])


def _frame_csv_text(record: Record, unit: RotationUnit = "rad") -> str:
    """The CSV lines of a sampled or prop record (one per frame and channel); prop rows
    have an empty bone_id and their node in node_index; a non-finite value is empty."""
    tracks = record.tracks
    if not tracks:
        return ""
    heads, tails = [], []
    for t in tracks:
        assert isinstance(t, FrameTrack)
        node = t.node_index
        heads.append(_csv_row(("" if node is not None else t.bone_id, t.bone_name, t.channel,
                               t.axis)))
        tails.append(f"{value_unit(t.channel, unit)},{'' if node is None else node}")
    counts = np.array([len(t.words) for t in tracks], dtype=np.int64)
    values = np.concatenate([t.values_in(unit) for t in tracks])
    texts = _csv_number_texts(values)
    ko = np.concatenate([[0], np.cumsum(counts)])
    index = _int_texts(np.arange(int(ko[-1]), dtype=np.int64) - np.repeat(ko[:-1], counts))
    n = len(values)
    return _rows_text(heads, tails, counts, [
        index, index, ["1"] * n, _hex_words()[np.concatenate([t.words for t in tracks])],
        texts, ["0.0"] * n, ["0.0"] * n])


@lru_cache(maxsize=4096)
def _csv_track_head(bone: int, slot: int, rig: int) -> str:
    """The bone_id, bone_name, channel and axis columns of a track's rows."""
    return _csv_row((bone, bone_name(bone, rig)) + SLOTS[slot])


def _csv_row(fields: tuple) -> str:
    """One CSV row as the csv module writes it, without the line end."""
    buf = io.StringIO()
    csv.writer(buf, lineterminator="").writerow(fields)
    return buf.getvalue()


def csv_chunks(sequences: Iterable[Sequence], errors: list[str] | None = None,
               unit: RotationUnit = "rad") -> Iterator[str]:
    """:func:`to_csv`'s text in pieces: the header row, then one piece per sequence (its
    rows; empty if it has none), so a whole-file export can be written as it is made
    (``motn dump`` does)."""
    rotation_scale(unit)
    seqs = list(sequences)
    uses = Counter(id(s.record) for s in seqs)
    text_of: dict[int, str] = {}  # a shared record's rows, kept until its last entry
    yield _csv_row(CSV_COLUMNS) + "\n"
    for seq in seqs:
        key = id(seq.record)
        uses[key] -= 1
        try:
            for error in (seq.error, seq.record.error):
                if error is not None:
                    raise error
            text = text_of.pop(key, None)
            if text is None:
                with bulk_objects():
                    text = (_csv_text(seq.record, unit) if seq.kind == "keyframed"
                            else _frame_csv_text(seq.record, unit))
            if uses[key]:
                text_of[key] = text
        except MotnError as exc:
            if errors is not None:
                errors.append(str(exc.with_context(sequence=seq.name)))
            text = ""
        if not text:
            yield ""
            continue
        # Only the sequence name can hold a newline (quoted, in the prefix): the record's
        # rows are numbers and fixed names, so every newline there ends a row.
        prefix = _csv_row((seq.index, seq.name, ""))  # "index,name,", quoted if need be
        yield prefix + text[:-1].replace("\n", "\n" + prefix) + "\n"


def to_csv(sequences: Iterable[Sequence], errors: list[str] | None = None,
           unit: RotationUnit = "rad") -> str:
    """One CSV row per key (columns ``CSV_COLUMNS``); ``words`` is the key's raw
    words as space-separated 4-digit hex; ``unit`` is the row's value unit
    (``m``, or the rotation ``unit``; slopes are per second). Damaged sequences
    are left out and their messages appended to ``errors``; a sequence of a kind
    CSV cannot hold has no rows (:func:`unrepresentable` names them)."""
    return "".join(csv_chunks(sequences, errors, unit))
