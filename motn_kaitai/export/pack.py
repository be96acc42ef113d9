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
import math
from dataclasses import dataclass, field
from itertools import chain
from operator import itemgetter
from typing import Any

import numpy as np
import orjson

from .document import DUMP_FORMAT, DUMP_FORMAT_VERSION, bulk_objects
from ..encode import encode_key
from ..errors import MotnError
from ..decode import KeyTable, decode_keyframed
from ..layout import SLOT_INDEX
from ..model import AXES, CHANNELS, KINDS, MotnFile, Record, Sequence, rotation_scale
from .pack_fields import (DumpError, FieldIssues, check_keys, check_known, describe,
                          find_duplicates, members_of_dump, with_place)
from .pack_frames import frame_record_raw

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


# --- small typed getters ------------------------------------------------------------------------

def _type_name(value: Any) -> str:
    return "null" if value is None else {bool: "boolean", int: "integer", float: "number",
                                         str: "string", list: "array", dict: "object"}.get(
        type(value), type(value).__name__)


def _field(obj: dict, key: str, path: str, kind: type | tuple, *, what: str,
           optional: bool = False, default: Any = None) -> Any:
    if key not in obj:
        if optional:
            return default
        raise DumpError(path, f"missing field {key!r}")
    value = obj[key]
    if not isinstance(value, kind) or (isinstance(value, bool) and kind is not bool):
        raise DumpError(f"{path}.{key}" if path else key, f"expected {what}, got {_type_name(value)}")
    return value


def _int(obj: dict, key: str, path: str, lo: int, hi: int, **kw) -> int:
    value = _field(obj, key, path, int, what="an integer", **kw)
    if value is not None and not lo <= value <= hi:
        raise DumpError(f"{path}.{key}" if path else key, f"{value} is outside {lo}..{hi}")
    return value


def _hex_opt(obj: dict, key: str, path: str) -> bytes | None:
    """The bytes of an optional hex field (None when absent or null)."""
    if obj.get(key) is None:
        return None
    return _hex(obj, key, path)


def _hex(obj: dict, key: str, path: str) -> bytes:
    value = _field(obj, key, path, str, what="a hex string")
    try:
        return bytes.fromhex(value)
    except ValueError:
        raise DumpError(f"{path}.{key}" if path else key,
                        "expected bytes as hex digits, two per byte") from None


def _object(value: Any, path: str) -> dict:
    if not isinstance(value, dict):
        raise DumpError(path, f"expected an object, got {_type_name(value)}")
    return value


def _array(obj: dict, key: str, path: str) -> list:
    return _field(obj, key, path, list, what="an array")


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
        for n, event in enumerate(b.get("events") or []):
            check_known(event, "event", f"{path}.events[{n}]", issues)
        bid = _int(b, "id", path, 0, 1 << 62)
        if bid in block_by_id:
            raise DumpError(f"{path}.id", f"id {bid} is used twice")
        blocks.append(_hex(b, "bytes", path))
        block_by_id[bid] = blocks[-1]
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
            records.append(Record(kind, frame_count, rig_info=rig_info, raw=raw,
                                  error=MotnError(error) if error is not None else None))
        else:
            wide = _field(r, "wide_key_counts", path, bool, what="a boolean", optional=True,
                          default=False)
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
        sequences.append(Sequence(name, records[k], block_by_id[bid], i))
    return sequences, used


def _realigned(padding: bytes, sequences: list[Sequence], blocks: list[bytes]) -> bytes | None:
    """Zero name padding as given if it still ends on a 4-byte boundary, else None (the
    writer's zeros up to the boundary): renaming an entry moves where the names end."""
    from ..layout import HEADER_SIZE
    n = len(sequences)
    names_end = (HEADER_SIZE + 12 * n + sum(map(len, blocks))
                 + sum(len(s.name) + 1 for s in sequences))
    return padding if (names_end + len(padding)) % 4 == 0 else None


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
    from ..writer import to_bytes
    model, paths, conventions = _model(doc, opts)
    try:
        data = to_bytes(model, strict=conventions)
    except MotnError as exc:
        raise with_place(_writer_error(exc, model, paths), doc) from None
    file = doc["file"]
    original = file.get("original")
    if isinstance(original, str) and file.get("layout_sha256") == hashlib.sha256(data).hexdigest():
        return _hex(file, "original", "file")  # unedited: the dumped file, table details included
    return data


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
    """Whether ``raw`` decodes to exactly the keys of ``rec`` (as packed: its key table)."""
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
