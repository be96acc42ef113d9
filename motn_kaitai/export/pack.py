"""``motn pack``: a ``motn dump`` document (version 2) back into MOTN bytes.

    from motn_kaitai import pack
    data = pack.pack_text(open("d.json").read())      # bytes of the MOTN file
    model = pack.model_from_dump(json.load(open("d.json")))

An unedited dump packs to exactly ``writer.to_bytes`` of the dumped model, so a
complete dump of a file packs to the file itself. Edits follow the rules in
docs/DUMP-JSON.md ("Packing a dump"): an edited ``value``/``slope_in``/
``slope_out`` wins over the key's ``words`` and is re-encoded to binary16;
``strict=True`` refuses such a key instead. Every problem raises
:class:`DumpError` naming the JSON path, before any byte is produced.
"""
from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import orjson

from .document import DUMP_FORMAT, DUMP_FORMAT_VERSION, FRAME_RATE, bulk_objects
from ..errors import MotnError
from ..decode import decode_keyframed
from ..layout import MAX_ENTRIES, MAX_U1_INNER_KEYS, record_kind
from ..model import AXES, CHANNELS, KINDS, MotnFile, Record, Sequence, rotation_scale
from .pack_fields import (DumpError, FieldIssues, check_known, describe,
                          find_duplicates, members_of_dump, with_place)
from .pack_frames import frame_record_raw
from .pack_fields import _array, _field, _hex, _hex_opt, _int, _object, _type_name
from .pack_keys import _tracks

__all__ = ["DumpError", "PackOptions", "PackResult", "parse_json", "model_from_dump", "pack_dict",
           "pack_text", "pack_dump", "read_dump"]

_CHANNELS, _AXES = set(CHANNELS), set(AXES)
_NUM = (int, float)


@dataclass
class PackOptions:
    """How a dump is read: ``strict`` refuses re-encoding, ``lenient`` makes unknown and
    duplicate fields warnings; what was found on the way is kept here (``warnings``, and
    ``notes``: the largest rounding of each edited track)."""

    strict: bool = False
    lenient: bool = False
    warnings: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    issues: FieldIssues = field(init=False)
    #: indexes in ``records`` of the records whose keys or frames were edited
    edited: set[int] = field(default_factory=set)
    #: the dump's ``dump_format_version`` (2 labels a sampled hinge's axis "x")
    version: int = DUMP_FORMAT_VERSION

    def __post_init__(self) -> None:
        self.issues = FieldIssues(self.lenient)
        self.warnings = self.issues.warnings


def parse_json(text: str | bytes) -> Any:
    """The document in ``text`` (parsed by orjson, several times faster than the standard
    library on a whole-file dump); malformed JSON, NaN and Infinity included, raises
    DumpError naming the line and column."""
    try:
        with bulk_objects():
            if isinstance(text, bytes):
                doc = _records_apart(text)
                if doc is not None:
                    return doc
            return orjson.loads(text)
    except orjson.JSONDecodeError as exc:
        data = text.encode("utf-8", "replace") if isinstance(text, str) else bytes(text)
        near = data[exc.pos:exc.pos + 12].decode("utf-8", "replace")
        raise DumpError("", f"malformed JSON at line {exc.lineno} column {exc.colno}: {exc.msg}"
                            + (f" (at {near!r})" if near else "")) from None


_RECORDS_AT, _NEXT_RECORD = b'"records":[', b'},{"id":'


def _records_apart(data: bytes) -> dict | None:
    """A compact dump as ``motn dump`` writes it (records last, one after another) parsed
    record by record: the same document as ``orjson.loads(data)`` at a third less peak
    memory (the parser's own copy of the text is then one record's, not the whole file's).
    None when the text is not laid out so; any piece that does not parse (a split inside a
    string or an object cannot be balanced JSON) means the same, and the caller parses it
    whole."""
    at = data.rfind(_RECORDS_AT)
    end = len(data.rstrip()) - 2
    if at < 0 or data[end:end + 2] != b"]}" or end - at < 1 << 20:
        return None  # small documents gain nothing
    start = at + len(_RECORDS_AT)
    try:
        doc = orjson.loads(data[:start] + b"]}")
        records = []
        pos = start
        while True:
            nxt = data.find(_NEXT_RECORD, pos, end)
            piece = data[pos:end] if nxt < 0 else data[pos:nxt + 1]
            records.append(orjson.loads(piece if pos == start else b'{"id":' + piece))
            if nxt < 0:
                break
            pos = nxt + len(_NEXT_RECORD)
    except orjson.JSONDecodeError:
        return None
    if not isinstance(doc, dict) or next(reversed(doc), None) != "records" \
            or not all(type(r) is dict for r in records):
        return None
    doc["records"] = records
    return doc


# --- the document -------------------------------------------------------------------------------

#: Dump versions pack reads: version 2 differs from 3 only in labels (a sampled hinge
#: bone's axis, "x" then; bone names), so it packs to the same bytes.
PACKABLE_VERSIONS = (2, DUMP_FORMAT_VERSION)


def _header(doc: Any, issues: FieldIssues) -> tuple[str, bool]:
    doc = _object(doc, "")
    check_known(doc, "", "", issues)
    for part in ("tool", "source", "units", "file"):
        check_known(doc.get(part), part, part, issues)
    if "sequences" in doc and "format" not in doc:
        raise DumpError("", "this is a version-1 dump (no \"format\" field), which holds no "
                            "records or extra blocks; dump the file again with this version")
    fmt = _field(doc, "format", "", str, what="a string")
    if fmt != DUMP_FORMAT:
        raise DumpError("format", f"expected {DUMP_FORMAT!r}, got {fmt!r}")
    version = _field(doc, "dump_format_version", "", int, what="an integer")
    if version not in PACKABLE_VERSIONS:
        raise DumpError("dump_format_version", f"version {version} is not supported (this tool "
                                               f"reads versions {PACKABLE_VERSIONS[0]} to "
                                               f"{DUMP_FORMAT_VERSION})")
    units = _object(doc.get("units"), "units")
    unit = _field(units, "rotation", "units", str, what="a string")
    try:
        rotation_scale(unit)
    except ValueError as exc:
        raise DumpError("units.rotation", str(exc)) from None
    if units.get("position", "m") != "m":
        raise DumpError("units.position", f"expected 'm', got {units.get('position')!r}")
    conventions = _field(doc, "retail_conventions", "", bool, what="a boolean")
    return unit, conventions


def model_from_dump(doc: Any, *, strict: bool = False, lenient: bool = False) -> MotnFile:
    """The :class:`MotnFile` a version-2 dump describes (see docs/DUMP-JSON.md).

    ``strict`` refuses a key whose decoded fields disagree with its words
    instead of re-encoding it; ``lenient`` ignores fields pack does not know
    (an error otherwise). Raises :class:`DumpError` naming the JSON path and,
    in words, the record, track and key.
    """
    try:
        return _model_and_paths(doc, PackOptions(strict, lenient))[0]
    except DumpError as exc:
        raise with_place(exc, doc) from None


def _model_and_paths(doc: Any, opts: PackOptions) -> tuple[MotnFile, dict[int, str], bool]:
    """The model, the JSON path of each record (by id()) and whether the retail
    conventions are to be enforced."""
    unit, conventions = _header(doc, opts.issues)
    opts.version = doc["dump_format_version"]
    _check_informative(doc)
    scale = rotation_scale(unit)
    file = _object(doc.get("file"), "file")
    attributes_high = _int(file, "attributes_high", "file", 0, (1 << 20) - 1)
    header_padding = _hex(file, "header_padding", "file")
    if len(header_padding) != 12:
        raise DumpError("file.header_padding", f"expected 12 bytes, got {len(header_padding)}")
    name_padding = _hex_opt(file, "name_padding", "file")
    trailer = _hex(file, "trailer", "file")
    blocks, block_by_id = _extra_blocks(doc, opts.issues)
    records, record_by_id, keyframed, orphan_flags = _records(doc, opts, unit)
    _tracks(keyframed, scale, conventions, opts)
    sequences, used = _sequences(doc, conventions, records, record_by_id, block_by_id, opts.issues)
    kept = [rec for k, rec in enumerate(records) if k in used or orphan_flags[k]]
    if conventions and name_padding is not None and not name_padding.strip(b"\0"):
        # zeros to the 4-byte boundary, recomputed: names may have been renamed or added
        name_padding = None if len(name_padding) < 4 else _realigned(name_padding, sequences, blocks)
    model = MotnFile(sequences, kept, blocks, trailer, attributes_high=attributes_high,
                     header_padding=header_padding, name_padding=name_padding)
    return model, {id(rec): f"records[{k}]" for k, rec in enumerate(records)}, conventions


def _extra_blocks(doc: dict, issues: FieldIssues) -> tuple[list[bytes], dict[int, bytes]]:
    """The extra blocks in document order, and each by its id."""
    blocks: list[bytes] = []
    block_by_id: dict[int, bytes] = {}
    for i, b in enumerate(_array(doc, "extra_blocks", "")):
        path = f"extra_blocks[{i}]"
        b = _object(b, path)
        check_known(b, "extra_block", path, issues)
        events = b.get("events")
        if events is not None and type(events) is not list:
            raise DumpError(f"{path}.events", f"expected an array or null, got {_type_name(events)}")
        for n, event in enumerate(events or []):
            check_known(event, "event", f"{path}.events[{n}]", issues)
        bid = _int(b, "id", path, 0, 1 << 62)
        if bid in block_by_id:
            raise DumpError(f"{path}.id", f"id {bid} is used twice")
        blocks.append(_hex(b, "bytes", path))
        block_by_id[bid] = blocks[-1]
        _check_events(b, blocks[-1], path)
    return blocks, block_by_id


def _records(doc: dict, opts: PackOptions, unit: str
             ) -> tuple[list[Record], dict[int, int], list[tuple[int, dict, Record]], list[bool]]:
    """The records in document order (keyframed ones without their tracks yet), the index of
    each id, the keyframed ones with their JSON objects, and each record's orphan flag."""
    records: list[Record] = []
    record_by_id: dict[int, int] = {}
    keyframed: list[tuple[int, dict, Record]] = []
    orphan_flags = []
    for k, r in enumerate(_array(doc, "records", "")):
        path = f"records[{k}]"
        r = _object(r, path)
        check_known(r, "record", path, opts.issues)
        rid = _int(r, "id", path, 0, 1 << 62)
        if rid in record_by_id:
            raise DumpError(f"{path}.id", f"id {rid} is used twice")
        record_by_id[rid] = k
        kind = _field(r, "kind", path, str, what="a string")
        if kind not in KINDS:
            raise DumpError(f"{path}.kind", f"expected one of {', '.join(KINDS)}, got {kind!r}")
        frame_count = _int(r, "frame_count", path, 0, 0x7FFF)
        rig_info = _int(r, "rig_info", path, 0, 0xFFFF)
        error = r.get("error")
        if error is None and record_kind(rig_info) != kind:
            raise DumpError(f"{path}.kind", f"{kind!r}, but rig_info 0x{rig_info:04x} marks a "
                            f"{record_kind(rig_info)} record (the kind is the rig word's: bit 15 "
                            "set is sampled, 0xffff prop)")
        orphan_flags.append(_field(r, "orphan", path, bool, what="a boolean", optional=True,
                                   default=False))
        error = _field(r, "error", path, str, what="a string", optional=True)
        if error is not None or kind != "keyframed":
            raw = _hex(r, "raw", path)
            if error is None:  # sampled, prop: the edits made to their frame_tracks
                given = raw
                raw = frame_record_raw(r, kind, frame_count, raw, path, unit, opts)
                if raw is not given:
                    opts.edited.add(k)
                _check_raw_view(raw, frame_count, f"{path}.raw")
            records.append(Record(kind, frame_count, rig_info=rig_info, raw=raw,
                                  error=MotnError(error) if error is not None else None))
        else:
            wide = _field(r, "wide_key_counts", path, bool, what="a boolean", optional=True,
                          default=False)
            if r.get("wide_key_counts") is False:
                _check_narrow(r, path)
            as_loaded = _hex_opt(r, "raw", path)  # bytes the tracks cannot say, if any
            rec = Record(kind, frame_count, rig_info=rig_info, tracks=[], wide_key_counts=wide,
                         raw=as_loaded)
            records.append(rec)
            keyframed.append((k, r, rec))
    return records, record_by_id, keyframed, orphan_flags


def _sequences(doc: dict, conventions: bool, records: list[Record], record_by_id: dict[int, int],
               block_by_id: dict[int, bytes], issues: FieldIssues) -> tuple[list[Sequence], set[int]]:
    """The sequence entries, and the indexes of the records they use."""
    sequences = []
    used: set[int] = set()
    used_blocks: set[int] = set()
    names: dict[str, int] = {}
    for i, e in enumerate(_array(doc, "sequences", "")):
        path = f"sequences[{i}]"
        e = _object(e, path)
        check_known(e, "sequence", path, issues)
        name = _field(e, "name", path, str, what="a string")
        if not name.isascii() or "\0" in name:
            raise DumpError(f"{path}.name", f"name {name!r} must be ASCII without NUL")
        if conventions and name in names:
            raise DumpError(f"{path}.name", f"{name!r} is also the name of sequences[{names[name]}]")
        names.setdefault(name, i)
        rid = _int(e, "record", path, 0, 1 << 62)
        if rid not in record_by_id:
            raise DumpError(f"{path}.record", f"no record has id {rid}")
        bid = _int(e, "extra", path, 0, 1 << 62)
        if bid not in block_by_id:
            raise DumpError(f"{path}.extra", f"no extra block has id {bid}")
        k = record_by_id[rid]
        used.add(k)
        used_blocks.add(bid)
        sequences.append(Sequence(name, records[k], block_by_id[bid], i))
    unused = [i for i, bid in enumerate(block_by_id) if bid not in used_blocks]
    if unused:
        raise DumpError(f"extra_blocks[{unused[0]}]", "no entry uses this block; a file has no "
                        "place for it (it would be read back as the end of the block before "
                        "it): remove it or point an entry's \"extra\" at it")
    return sequences, used


# --- fields pack does not read, held to the schema ----------------------------------------------
# So that every document pack accepts is one the schema of `motn schema` accepts (issue 26).

_HEX64 = re.compile(r"[0-9a-f]{64}")


def _check_informative(doc: dict) -> None:
    """The header fields pack does not use (tool, source, frame_rate, complete, the units'
    slope and frame, each entry's index and error, each record's data_ofs and views, the
    digest beside ``file.original``): checked as the schema says, naming the path."""
    for key in ("tool", "source", "frame_rate", "complete"):
        if key not in doc:
            raise DumpError(key, f"missing field {key!r}")
    tool = _object(doc["tool"], "tool")
    for key in ("name", "version"):
        _field(tool, key, "tool", str, what="a string")
    if doc["source"] is not None:
        source = _object(doc["source"], "source")
        _field(source, "file", "source", str, what="a string")
        _int(source, "size", "source", 0, 1 << 62)
        if _HEX64.fullmatch(_field(source, "sha256", "source", str, what="a string")) is None:
            raise DumpError("source.sha256", "expected 64 lowercase hex digits")
    if doc["frame_rate"] != FRAME_RATE or type(doc["frame_rate"]) is not int:
        raise DumpError("frame_rate", f"expected {FRAME_RATE}, got {doc['frame_rate']!r}")
    _field(doc, "complete", "", bool, what="a boolean")
    units = doc["units"]
    for key, want in (("slope", "per second"), ("frame", "frame")):
        if (key in units or key == "slope") and units.get(key) != want:
            raise DumpError(f"units.{key}", f"expected {want!r}, got {units.get(key)!r}")
    _check_informative_lists(doc)


def _check_informative_lists(doc: dict) -> None:
    """:func:`_check_informative` for the file object, the entries and the records."""
    file = _object(doc.get("file"), "file")
    if "name_padding" not in file:
        raise DumpError("file", "missing field 'name_padding'")
    if "original" in file:
        digest = _field(file, "layout_sha256", "file", str, what="a string")
        if _HEX64.fullmatch(digest) is None:
            raise DumpError("file.layout_sha256", "expected 64 lowercase hex digits")
    entries = _array(doc, "sequences", "")
    if len(entries) > MAX_ENTRIES:
        raise DumpError("sequences", f"{len(entries):,} entries; a file holds at most {MAX_ENTRIES:,}")
    for i, e in enumerate(entries):
        if isinstance(e, dict):
            _int(e, "index", f"sequences[{i}]", 0, 1 << 62, optional=True)
            _field(e, "error", f"sequences[{i}]", str, what="a string", optional=True)
    for k, r in enumerate(_array(doc, "records", "")):
        if isinstance(r, dict):
            path = f"records[{k}]"
            if r.get("data_ofs") is not None:
                _int(r, "data_ofs", path, 0, 1 << 62)
            for view in ("sampled", "prop"):
                _field(r, view, path, dict, what="an object", optional=True)


def _check_narrow(r: dict, path: str) -> None:
    """``wide_key_counts: false`` cannot be written for a track of more than 255 inner keys
    (u1 counts): refused rather than widened without a word (left out, the writer widens)."""
    tracks = r.get("tracks")
    for i, t in enumerate(tracks if type(tracks) is list else []):
        keys = t.get("keyframes") if type(t) is dict else None
        if type(keys) is list and len(keys) - 2 > MAX_U1_INNER_KEYS:
            raise DumpError(f"{path}.wide_key_counts",
                            f"false, but tracks[{i}] has {len(keys) - 2} inner keys (more than "
                            f"{MAX_U1_INNER_KEYS}: the counts must be u16): set it true or drop it")


def _check_events(block: dict, data: bytes, path: str) -> None:
    """``events`` is read-only: where given (not null), it must be what ``bytes`` decode
    to, so an edit of it is refused instead of dropped."""
    events = block.get("events")
    if events is None:
        return
    from ..extra import decode_extra
    try:
        decoded = [e.to_dict() for e in decode_extra(data).events or []]
    except MotnError:
        decoded = None
    if events != decoded:
        raise DumpError(f"{path}.events", "the events are read-only (what \"bytes\" decode to) and "
                        "differ from them: edit \"bytes\" (and drop \"events\" or set it to null)")


def _check_raw_view(raw: bytes, frame_count: int, path: str) -> None:
    """A sampled or prop record's ``raw`` must decode as its kind: written otherwise, the
    file would load with this record (and maybe its neighbours) damaged."""
    from ..kinds import decode_kind
    try:
        view = decode_kind(raw, frame_count)
    except MotnError as exc:
        raise DumpError(path, f"does not decode: {exc.reason}") from None
    if view is not None and view.trailing:
        raise DumpError(path, f"{len(view.trailing)} bytes after the record's end (its header "
                        "says where it ends); they would be read back as another record")


def _realigned(padding: bytes, sequences: list[Sequence], blocks: list[bytes]) -> bytes | None:
    """Zero name padding as given if it still ends on a 4-byte boundary, else None (the
    writer's zeros up to the boundary): renaming an entry moves where the names end."""
    from ..layout import HEADER_SIZE
    n = len(sequences)
    names_end = (HEADER_SIZE + 12 * n + sum(map(len, blocks))
                 + sum(len(s.name) + 1 for s in sequences))
    return padding if (names_end + len(padding)) % 4 == 0 else None


# --- packing ------------------------------------------------------------------------------------

def _writer_error(exc: MotnError, model: MotnFile, paths: dict[int, str]) -> DumpError:
    """A writer error in terms of the JSON: the record, extra block or entry it names."""
    who = exc.sequence
    if isinstance(who, int):
        return DumpError(f"sequences[{who}]", exc.reason)
    if isinstance(who, str):
        if who.startswith("orphan record #"):
            k = int(who.rsplit("#", 1)[1])
            if k < len(model.records):
                return DumpError(paths.get(id(model.records[k]), "records"), exc.reason)
        seq = next((s for s in model.sequences if s.name == who), None)
        if seq is not None:
            if exc.field == "entry.ofs_extra":
                return DumpError(f"sequences[{seq.index}].extra", exc.reason)
            return DumpError(paths.get(id(seq.record), f"sequences[{seq.index}].record"),
                             exc.reason)
    if exc.field in ("name_strings.padding",):
        return DumpError("file.name_padding", exc.reason)
    if exc.field in ("data_section.trailer",):
        return DumpError("file.trailer", exc.reason)
    return DumpError("", str(exc))


def pack_dict(doc: Any, *, strict: bool = False, lenient: bool = False) -> bytes:
    """The MOTN bytes a dump document describes (see :func:`model_from_dump`)."""
    return _pack(doc, PackOptions(strict, lenient))


def _pack(doc: Any, opts: PackOptions) -> bytes:
    """``file.original`` (the dumped file's bytes, for table details no model field says)
    is written only while it still describes the document: the file it holds, loaded
    and laid out as ``motn dump`` does, must be exactly what the document lays out; else
    DumpError names it. What is written is loaded back first: a sequence that would
    load damaged where the document says nothing of damage is a DumpError naming it."""
    from ..writer import to_bytes
    model, paths, conventions = _model(doc, opts)
    try:
        data = to_bytes(model, strict=conventions)
    except MotnError as exc:
        raise with_place(_writer_error(exc, model, paths), doc) from None
    file = doc["file"]
    original = file.get("original")
    if original is not None:
        original_bytes = _hex(file, "original", "file")
        if file.get("layout_sha256") == hashlib.sha256(data).hexdigest():
            _check_original(original_bytes, data)
            data = original_bytes  # unedited: the dumped file, table details included
    _check_loads(data, doc, model, paths)
    return data


def _check_original(original: bytes, laid_out: bytes) -> None:
    """Refuse a ``file.original`` that does not load, or whose layout (as ``motn dump``
    computes ``layout_sha256``) is not what the document lays out."""
    from ..loader import load
    from .document import shadow_layout
    try:
        layout = shadow_layout(load(original))
    except MotnError as exc:
        raise DumpError("file.original", f"does not load: {exc}") from None
    if layout != laid_out:
        raise DumpError("file.original", "is not the file this document describes (its tables "
                        "lay out differently); remove \"original\" and \"layout_sha256\" to lay "
                        "the file out from the document")


def _check_loads(data: bytes, doc: dict, model: MotnFile, paths: dict[int, str]) -> None:
    """Load ``data`` and decode every sequence: refuse a file that does not load or holds
    a damaged sequence the document does not say is damaged (naming its record)."""
    from ..loader import load
    try:
        back = load(data)
    except MotnError as exc:
        raise DumpError("", f"the packed file would not load: {exc}") from None
    damaged_ids = {r["id"] for r in doc["records"] if "error" in r}
    said = {i for i, e in enumerate(doc["sequences"]) if "error" in e or e["record"] in damaged_ids}
    for seq, damage in back.damaged():
        if seq.index in said or seq.index >= len(model.sequences):
            continue
        where = paths.get(id(model.sequences[seq.index].record), f"sequences[{seq.index}]")
        raise DumpError(where, f"packed, sequence {model.sequences[seq.index].name!r} would "
                        f"load damaged: {damage.reason}")


def _model(doc: Any, opts: PackOptions) -> tuple[MotnFile, dict[int, str], bool]:
    """The model to write (see :func:`_keeping_raw`), the JSON path of each record and
    whether the retail conventions hold; DumpError in words."""
    try:
        with bulk_objects():
            model, paths, conventions = _model_and_paths(doc, opts)
    except DumpError as exc:
        raise with_place(exc, doc) from None
    return (*_keeping_raw(model, paths), conventions)


def _keeping_raw(model: MotnFile, paths: dict[int, str]) -> tuple[MotnFile, dict[int, str]]:
    """The model to write: a keyframed record that came with ``raw`` (bytes its tracks
    cannot say, such as a bone split over two block-1 words) is written as those bytes
    while its tracks are still what they decode to; once edited, from its tracks."""
    swap: dict[int, Record] = {}
    for rec in model.records:
        if rec.kind == "keyframed" and rec.error is None and rec.raw is not None \
                and _keys_of(rec.raw, rec):
            swap[id(rec)] = Record(rec.kind, rec.frame_count, rig_info=rec.rig_info,
                                   raw=rec.raw, error=MotnError("written as its raw bytes"))
    if not swap:
        return model, paths
    seqs = [Sequence(s.name, swap.get(id(s.record), s.record), s.extra, s.index)
            for s in model.sequences]
    out = MotnFile(seqs, [swap.get(id(r), r) for r in model.records], model.extra_blocks,
                   model.trailer, attributes_high=model.attributes_high,
                   header_padding=model.header_padding, name_padding=model.name_padding)
    paths = {**paths, **{id(new): paths.get(old, "records") for old, new in
                         ((k, v) for k, v in swap.items())}}
    return out, paths


def _keys_of(raw: bytes, rec: Record) -> bool:
    """Whether ``raw`` decodes to exactly the keys of ``rec`` (as packed: its key table)
    and its header says the record's frame count, rig word and key-count width."""
    if len(raw) < 4:
        return False
    frame_word, rig_word = int.from_bytes(raw[0:2], "little"), int.from_bytes(raw[2:4], "little")
    if (frame_word & 0x7FFF, rig_word, bool(frame_word & 0x8000)) != \
            (rec.frame_count, rec.rig_info, bool(rec.wide_key_counts)):
        return False
    try:
        decoded = decode_keyframed(raw, 0)
        table = rec.key_table
    except MotnError:
        return False
    return all(np.array_equal(getattr(decoded, name), getattr(table, name))
               for name in ("bone", "slot", "key_offsets", "frames", "flags", "word_offsets",
                            "words"))


@dataclass
class PackResult:
    """What :func:`pack_dump` made: the bytes, the dump's ``source`` header (for a dump of a
    whole file, else None), warnings (``lenient``: fields ignored) and notes (roundings)."""

    data: bytes
    source: dict | None
    warnings: list[str]
    notes: list[str]


def pack_text(text: str | bytes, *, strict: bool = False, lenient: bool = False) -> bytes:
    """The MOTN bytes of a dump given as JSON text."""
    return pack_dump(text, strict=strict, lenient=lenient).data


def pack_text_with_source(text: str | bytes, *, strict: bool = False) -> tuple[bytes, dict | None]:
    """The MOTN bytes of a dump given as JSON text, and the dump's ``source`` header
    (file, size, sha256) when the dump is of a whole file, else None."""
    result = pack_dump(text, strict=strict)
    return result.data, result.source


def pack_dump(text: str | bytes, *, strict: bool = False, lenient: bool = False) -> PackResult:
    """Pack a dump given as JSON text: :class:`PackResult`. Raises :class:`DumpError`
    naming the JSON path (and, in words, the record, track and key) before any byte is made."""
    opts = PackOptions(strict, lenient)
    with bulk_objects():  # one pause: each re-enabling between steps cost a full collection
        doc = _parsed(text, opts)
        del text  # freed once parsed, if the caller kept no reference (motn pack does not)
        data = _pack(doc, opts)
        _in_words(opts.notes, doc)
        opts.notes.extend(_shared_edits(doc, opts.edited))
        source = doc.get("source") if doc.get("complete") else None
        del doc  # freed by reference counting before the collector is back
    return PackResult(data, source if isinstance(source, dict) else None, opts.warnings, opts.notes)


def read_dump(text: str | bytes, *, strict: bool = False, lenient: bool = False
              ) -> tuple[MotnFile, PackOptions]:
    """The model a dump given as JSON text describes, as :func:`pack_dump` would write it,
    and the options with the warnings and notes found (``motn pack --into``)."""
    opts = PackOptions(strict, lenient)
    with bulk_objects():
        doc = _parsed(text, opts)
        model = _model(doc, opts)[0]
        _in_words(opts.notes, doc)
        del doc
    return model, opts


def _shared_edits(doc: dict, edited: set[int]) -> list[str]:
    """A note for each edited record that several sequences share: the edit reaches all."""
    users: dict[Any, list[str]] = {}
    for s in doc.get("sequences") or []:
        if isinstance(s, dict):
            users.setdefault(s.get("record"), []).append(str(s.get("name")))
    notes = []
    for k in sorted(edited):
        names = users.get(doc["records"][k].get("id"), [])
        if len(names) > 1:
            others = ", ".join(names[1:7]) + (f" and {len(names) - 7} more" if len(names) > 7 else "")
            notes.append(f"records[{k}]: {names[0]}'s record is shared with {others}: "
                         f"the edit changes all {len(names)} (motn pack --into ... --unalias gives "
                         f"one its own copy)")
    return notes


def _in_words(notes: list[str], doc: dict) -> None:
    """Each note (``PATH: text``) with the place its path names, in words."""
    for i, note in enumerate(notes):
        path = note.split(": ", 1)[0]
        words = describe(doc, path)
        if words:
            notes[i] = f"{note} ({words})"


def _parsed(text: str | bytes, opts: PackOptions) -> dict:
    """The document in ``text``, its fields given twice reported (an error, or warnings
    with ``lenient``): orjson keeps the last silently, so the colons of the text are
    counted against the members parsed, and only on a difference is the text parsed again
    to find them."""
    doc = parse_json(text)
    colons = text.count(":") if isinstance(text, str) else bytes(text).count(b":")
    if colons != members_of_dump(doc):
        for path, name in find_duplicates(text):
            opts.issues.report(path, f"duplicate field {name!r}", "the last one is used")
    if not isinstance(doc, dict):
        raise DumpError("", f"expected an object, got {_type_name(doc)}")
    return doc
