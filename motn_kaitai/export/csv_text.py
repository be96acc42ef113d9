"""The ``motn dump --format csv`` text: one row per key of a keyframed record, one per frame
of a sampled or prop record (docs/DUMP-JSON.md)."""
from __future__ import annotations

import csv
import io
from collections import Counter
from collections.abc import Iterable, Iterator
from functools import lru_cache
from typing import Any

import numpy as np
import orjson

from ..bones import bone_name
from ..errors import MotnError
from ..evaluate import record_table
from ..layout import SLOTS, RotationUnit
from ..model import FrameTrack, Record, Sequence, rotation_scale, value_unit
from .document import bulk_objects, unit_values

CSV_COLUMNS = ("sequence_index", "sequence", "bone_id", "bone_name", "channel", "axis",
               "key", "frame", "flags", "words", "value", "slope_in", "slope_out", "unit",
               "node_index")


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
    CSV cannot hold has no rows (:func:`~motn_kaitai.export.unrepresentable` names them)."""
    return "".join(csv_chunks(sequences, errors, unit))
