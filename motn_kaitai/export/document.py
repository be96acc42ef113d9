"""The whole-file JSON layout of ``motn dump`` (version 2; docs/DUMP-JSON.md).

The document holds everything the writer uses to rebuild the file, each
thing once: the file-level fields (header words, paddings, trailer), the
extra-data blocks, the records in data-section order (orphans included;
damaged and non-keyframed records as raw bytes) and the sequence entries,
which refer to records and extra blocks by ``id``. Entries that share a
record share one record object, so an edit to it is unambiguous and the dump
grows with the file, not with its aliases. ``motn_kaitai.export.pack`` reads it back.
"""
from __future__ import annotations

import gc
import math
import hashlib
from collections.abc import Iterable, Iterator, Callable
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._version import __version__
from ..decode import KeyTable, key_slope_words
from ..errors import MotnError
from ..evaluate import record_table
from ..extra import decode_extra
from ..kinds import encode_kind
from ..layout import (HALF_EXP_MASK, HEADER_SIZE, TRAILER_LEN, RotationUnit, half_to_float,
                      wide_key_counts)
from ..model import MotnFile, Record, Sequence, Track, rotation_scale
from ..writer import check_extra, extra_order, record_order, to_bytes

__all__ = ["DUMP_FORMAT", "DUMP_FORMAT_VERSION", "FRAME_RATE", "Source", "build",
           "damaged_messages", "keyframes", "track_dict", "units"]

#: The ``"format"`` field: what the document is.
DUMP_FORMAT = "motn-dump"
#: Bumped when the layout changes incompatibly (2: records and extra blocks by id).
DUMP_FORMAT_VERSION = 3
#: Frames per second of every MOTN animation (the unit of the slopes' "per second").
FRAME_RATE = 30


@dataclass(frozen=True)
class Source:
    """The file a dump was made from: its name (as given, or a label such as
    ``"stdin"``) and its bytes (for the size and sha256)."""

    name: str
    data: bytes

    def to_dict(self) -> dict[str, Any]:
        return {"file": self.name, "size": len(self.data),
                "sha256": hashlib.sha256(self.data).hexdigest()}


def tool_version() -> str:
    """The package's version (``motn_kaitai/_version.py``, its one source)."""
    return __version__


def units(unit: RotationUnit = "rad") -> dict[str, str]:
    """The ``"units"`` header for a dump whose rotations are in ``unit``."""
    rotation_scale(unit)
    return {"position": "m", "rotation": unit, "slope": "per second", "frame": "frame"}


def json_number(x: Any) -> float | None:
    """A JSON number; non-finite floats (possible only in damaged data) become null."""
    f = float(x)
    return f if math.isfinite(f) else None


def json_floats(a: np.ndarray) -> list[float | None]:
    values = np.asarray(a, dtype=np.float64)
    if np.isfinite(values).all():
        return values.tolist()
    return [json_number(x) for x in values]


def keyframes(track: Track, unit: RotationUnit = "rad") -> list[dict[str, Any]]:
    """The keyframe objects of one track (rotations in ``unit``)."""
    # plain lists first: a per-element numpy access is ten times slower
    frames, flags = np.asarray(track.frames).tolist(), np.asarray(track.flags).tolist()
    words, ofs = np.asarray(track.words).tolist(), np.asarray(track.word_offsets).tolist()
    values = json_floats(track.values_in(unit))
    slope_in, slope_out = track.slopes_in(unit)
    s_in, s_out = json_floats(slope_in), json_floats(slope_out)
    return [{"frame": frames[j], "flags": flags[j], "words": words[ofs[j]:ofs[j + 1]],
             "value": values[j], "slope_in": s_in[j], "slope_out": s_out[j]}
            for j in range(len(frames))]


def track_dict(track: Track, unit: RotationUnit = "rad") -> dict[str, Any]:
    """One track object: bone, channel, axis and its keyframes."""
    return {"bone_id": int(track.bone_id), "bone_name": track.bone_name,
            "channel": track.channel, "axis": track.axis, "keyframes": keyframes(track, unit)}


def _record_dict(rec: Record, rid: int, orphan: bool, unit: str,
                 tracks: Callable[[Record], Any]) -> dict[str, Any]:
    out: dict[str, Any] = {"id": rid, "kind": rec.kind, "frame_count": int(rec.frame_count),
                           "rig_info": int(rec.rig_info), "data_ofs": rec.data_ofs,
                           "orphan": orphan}
    if rec.kind == "keyframed":
        out["wide_key_counts"] = bool(rec.wide_key_counts)
    try:
        if rec.kind == "keyframed":
            out["tracks"] = tracks(rec)  # decodes; a damaged record raises
            if isinstance(out["tracks"], list):  # what the file holds: the writer widens
                out["wide_key_counts"] = wide_key_counts(   # the counts of a long track
                    rec.wide_key_counts, [len(t["keyframes"]) - 2 for t in out["tracks"]])
            irregular = _irregular_original(rec, record_table(rec))
            if irregular is not None:  # bytes the tracks cannot say: pack keeps them if unedited
                out["raw"] = irregular.hex()
        else:
            view = rec.sampled if rec.kind == "sampled" else rec.prop
            assert view is not None
            out["raw"] = encode_kind(view).hex()  # what pack reads (the view, as edited)
            out[rec.kind] = view.to_dict()  # header fields (see docs/DUMP-JSON.md)
            out["frame_tracks"] = tracks(rec)  # one key per frame; read-only: pack uses raw
    except MotnError as exc:
        out.pop("tracks", None)
        out["raw"] = bytes(rec.raw or b"").hex()
        out["error"] = str(exc)
    return out


def _irregular_original(rec: Record, table: KeyTable) -> bytes | None:
    """The loaded bytes of a keyframed record that decodes but that the writer would lay
    out differently, else None. The decoder accepts only canonical blocks 2-5 (exact
    offsets, zero alignment bytes and unused code bits), so the one freedom left is block
    1: a bone's channels split over several words, seen as a longer block 1."""
    original = rec.original
    if original is None or len(original) < 6:
        return None
    bones = table.bone
    words = 1 + int(np.count_nonzero(np.diff(bones))) if len(bones) else 0
    ofs_block2 = int.from_bytes(original[4:6], "little")
    return None if ofs_block2 == 12 + 2 * (words + 1) else bytes(original)


def shadow_layout(motn_file: MotnFile, records: list[Record] | None = None) -> bytes | None:
    """What the writer lays out for ``motn_file`` with every record written as its bytes
    (a loaded keyframed record's original, the others' raw): the file minus the table
    details no model field says. None when a record has no bytes or the model cannot be
    written. ``motn pack`` compares it with what a document lays out."""
    records = record_order(motn_file) if records is None else records
    stand_in: dict[int, Record] = {}
    for rec in records:
        raw = rec.original if rec.kind == "keyframed" and rec.error is None else rec.raw
        if raw is None:
            return None
        # written back as these bytes (the writer writes a damaged record from raw)
        stand_in[id(rec)] = Record(rec.kind, rec.frame_count, rig_info=rec.rig_info,
                                   raw=bytes(raw), error=MotnError("stand-in"))
    seqs = [Sequence(s.name, stand_in[id(s.record)], s.extra, i)
            for i, s in enumerate(motn_file.sequences)]
    shadow = MotnFile(seqs, [stand_in[id(r)] for r in records], list(motn_file.extra_blocks),
                      motn_file.trailer, attributes_high=motn_file.attributes_high,
                      header_padding=motn_file.header_padding,
                      name_padding=motn_file.name_padding)
    try:
        return to_bytes(shadow, strict=False)
    except MotnError:
        return None


def _file_original(motn_file: MotnFile, records: list[Record], source: Source | None
                   ) -> tuple[bytes, bytes] | None:
    """(the loaded file's bytes, the bytes pack lays out from this dump) when they differ:
    table details no model field says (names shared or out of order, damaged entries,
    pointers into records). None when they agree, and whenever the model is not exactly
    what was loaded (an edit, or no file at all): ``original`` may only describe what is
    still true, so an edit is never undone by it."""
    data = motn_file.unchanged_original()
    if data is None or (source is not None and source.data != data):
        return None
    laid_out = shadow_layout(motn_file, records)
    if laid_out is None:
        return None
    return None if laid_out == data else (bytes(data), laid_out)


def _extra_blocks(motn_file: MotnFile) -> tuple[list[bytes], list[int]]:
    """The blocks the writer writes and each entry's block index (writer rules:
    by identity, else by value, else appended)."""
    return extra_order(motn_file)


def _events(block: bytes) -> list[dict[str, Any]] | None:
    """A block's events (frame, type, param, args as u16 numbers; motn_kaitai.extra), or
    None when the block does not decode (the bytes are still there)."""
    try:
        return [e.to_dict() for e in decode_extra(block).events or []]
    except MotnError:
        return None


def build(motn_file: MotnFile, seqs: Iterable[Sequence], *, complete: bool = True,
          unit: RotationUnit = "rad", source: Source | None = None,
          tracks: Callable[[Record], Any] | None = None) -> dict[str, Any]:
    """The version-2 dump of ``seqs`` (all entries when ``complete``). ``tracks`` makes a
    keyframed record's ``"tracks"`` value (default: a list of :func:`track_dict`)."""
    def plain_tracks(rec: Record) -> Any:
        return [track_dict(t, unit) for t in rec.tracks]
    tracks_of = tracks if tracks is not None else plain_tracks
    seqs = list(seqs)
    blocks, block_of = _extra_blocks(motn_file)
    block_by_seq = {id(s): i for s, i in zip(motn_file.sequences, block_of)}
    all_records = record_order(motn_file)
    used = {id(s.record) for s in motn_file.sequences}
    if complete:
        records, kept_blocks = all_records, list(range(len(blocks)))
    else:
        wanted = {id(s.record) for s in seqs}
        records = [r for r in all_records if id(r) in wanted]
        kept_blocks = sorted({block_by_seq[id(s)] for s in seqs if id(s) in block_by_seq})
    rec_id = {id(r): k for k, r in enumerate(records)}
    block_id = {b: k for k, b in enumerate(kept_blocks)}

    entries = []
    for seq in seqs:
        entry: dict[str, Any] = {"index": seq.index, "name": seq.name,
                                 "record": rec_id[id(seq.record)]}
        if id(seq) not in block_by_seq:
            raise ValueError(f"sequence {seq.name!r} is not one of the file's sequences")
        entry["extra"] = block_id[block_by_seq[id(seq)]]
        if seq.error is not None:
            entry["error"] = str(seq.error)
        entries.append(entry)
    with np.errstate(invalid="ignore", over="ignore"):  # damaged words may be NaN/Inf halves
        record_dicts = [_record_dict(r, k, id(r) not in used, unit, tracks_of)
                        for k, r in enumerate(records)]
    header = motn_file
    file_fields: dict[str, Any] = {
        "attributes_high": int(header.attributes_high),
        "header_padding": bytes(header.header_padding).hex(),
        # a selection packs to a new file, whose names end elsewhere
        "name_padding": None if header.name_padding is None or not complete
        else bytes(header.name_padding).hex(),
        "trailer": bytes(header.trailer).hex()}
    if complete:
        differs = _file_original(motn_file, records, source)
        if differs is not None:
            file_fields["original"] = differs[0].hex()
            file_fields["layout_sha256"] = hashlib.sha256(differs[1]).hexdigest()
    return {
        "format": DUMP_FORMAT,
        "dump_format_version": DUMP_FORMAT_VERSION,
        "tool": {"name": "motn-kaitai", "version": tool_version()},
        "source": source.to_dict() if source is not None else None,
        "frame_rate": FRAME_RATE,
        "units": units(unit),
        "complete": complete,
        "retail_conventions": follows_conventions(motn_file, records, blocks, complete=complete),
        "file": file_fields,
        "sequences": entries,
        "extra_blocks": [{"id": block_id[i], "bytes": blocks[i].hex(), "events": _events(blocks[i])}
                         for i in kept_blocks],
        "records": record_dicts,
    }


def follows_conventions(motn_file: MotnFile, records: list[Record], blocks: list[bytes], *,
                        complete: bool = True) -> bool:
    """Whether the writer's strict rules hold for these records and blocks and the
    file-level fields (frames never decrease, bones ascend, finite key words, extra
    blocks of whole u32 ending in 0, zero name padding to a 4-byte boundary, a
    32-byte trailer) and the names are unique. Damaged records are written as raw
    bytes and do not count. ``motn pack`` enforces the rules when this is true."""
    if len(bytes(motn_file.trailer)) != TRAILER_LEN:
        return False
    names = [s.name for s in motn_file.sequences]
    if len(set(names)) != len(names):
        return False
    pad = motn_file.name_padding
    if complete and pad is not None:
        pad = bytes(pad)
        n = len(names)
        names_end = (HEADER_SIZE + 8 * n + sum(len(b) for b in blocks) + 4 * n
                     + sum(len(str(name).encode("utf-8")) + 1 for name in names))
        if pad.strip(b"\0") or (names_end + len(pad)) % 4:
            return False
    for i, block in enumerate(blocks):
        try:
            check_extra(i, block, [])
        except MotnError:
            return False
    for rec in records:
        if rec.kind != "keyframed" or rec.error is not None:
            continue
        try:
            table = record_table(rec)
        except MotnError:
            continue  # damaged: written from its raw bytes
        if not _table_follows_conventions(table):
            return False
    return True


def _table_follows_conventions(table: KeyTable) -> bool:
    """Bones ascend, each track's frames never decrease, every word is a finite binary16
    (the writer's strict rules for a record's keys)."""
    if len(table.bone) > 1 and np.any(np.diff(table.bone.astype(np.int64)) < 0):
        return False
    frames = table.frames.astype(np.int64)
    if len(frames) > 1:
        down = np.diff(frames) < 0
        down[table.key_offsets[1:-1] - 1] = False  # a new track starts at frame 0 again
        if down.any():
            return False
    words = table.words.astype(np.int64)
    return not np.any((words & HALF_EXP_MASK) == HALF_EXP_MASK)


def damaged_messages(doc: dict[str, Any]) -> list[str]:
    """One message per entry of a version-2 dump that is damaged itself or whose
    record is, naming the entry."""
    errors = {r["id"]: r["error"] for r in doc["records"] if "error" in r}
    out = []
    for entry in doc["sequences"]:
        if "error" in entry:
            out.append(entry["error"])
        elif entry["record"] in errors:
            out.append(f"sequence {entry['name']!r}, {errors[entry['record']]}")
    return out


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


def halves(words: np.ndarray) -> np.ndarray:
    """Raw block-5 words read as IEEE binary16 floats (no unit conversion)."""
    return half_to_float(words)


def unit_values(table: KeyTable, unit: RotationUnit = "rad") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per key of a table, (value, slope_in, slope_out) with rotations in ``unit``, exactly
    as :meth:`Track.values_in` and :meth:`Track.slopes_in` give them track by track."""
    if unit == "rad":
        return (table.values(), *table.slopes())
    scale = np.where(table.is_rotation_key, rotation_scale(unit), 1.0)
    s_in, s_out = key_slope_words(table.flags, table.word_offsets, table.words)
    return (half_to_float(table.value_words()) * scale, half_to_float(s_in) * scale,
            half_to_float(s_out) * scale)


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
