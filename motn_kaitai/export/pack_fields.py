"""What ``motn pack`` accepts of a dump's fields, and how it names a place in the dump.

A field pack does not know is most likely a misspelt edit (``"vlaue": -75.0``), and a
field given twice leaves one of its values unused: both would be edits lost without a
word, so both are errors naming the JSON path, or warnings with ``lenient``
(docs/DUMP-JSON.md, "Packing a dump"). :func:`describe` puts a JSON path into words:
the record's sequences, the track's bone and the key's frame.
"""
from __future__ import annotations

import difflib
import json
import re
from collections.abc import Iterable
from typing import Any

from ..errors import MotnError

__all__ = ["DumpError", "FieldIssues", "KNOWN", "KEY_FIELDS", "check_known", "find_duplicates",
           "count_members", "describe"]

#: The fields of each object of a version-2 dump (docs/DUMP-JSON.md), by where it sits.
KNOWN: dict[str, frozenset[str]] = {
    "": frozenset({"format", "dump_format_version", "tool", "source", "frame_rate", "units",
                   "complete", "retail_conventions", "file", "sequences", "extra_blocks",
                   "records"}),
    "tool": frozenset({"name", "version"}),
    "source": frozenset({"file", "size", "sha256"}),
    "units": frozenset({"position", "rotation", "slope", "frame"}),
    "file": frozenset({"attributes_high", "header_padding", "name_padding", "trailer", "original",
                       "layout_sha256"}),
    "sequence": frozenset({"index", "name", "record", "extra", "error"}),
    "extra_block": frozenset({"id", "bytes", "events"}),
    "event": frozenset({"frame", "type", "param", "args"}),
    "record": frozenset({"id", "kind", "frame_count", "rig_info", "data_ofs", "orphan",
                         "wide_key_counts", "tracks", "raw", "error", "sampled", "prop",
                         "frame_tracks"}),
    "track": frozenset({"bone_id", "bone_name", "channel", "axis", "keyframes"}),
    "frame_track": frozenset({"bone_id", "bone_name", "channel", "axis", "keyframes", "encoding",
                              "node_index", "hinge"}),
}
#: The fields of a key object (keyframed and per-frame tracks alike).
KEY_FIELDS = frozenset({"frame", "flags", "words", "value", "slope_in", "slope_out"})
KNOWN["key"] = KEY_FIELDS


class DumpError(MotnError):
    """A dump that cannot be packed. ``path`` is the JSON path of the bad value
    (e.g. ``records[12].tracks[3].keyframes[5].frame``), "" for the whole document."""

    def __init__(self, path: str, reason: str) -> None:
        self.path = path
        super().__init__(reason)

    def _describe(self) -> str:
        return f"{self.path}: {self.reason}" if getattr(self, "path", "") else self.reason

    def with_context(self, **_: Any) -> DumpError:
        return self


class FieldIssues:
    """Unknown and duplicate fields found: raised at once as DumpError, or (``lenient``)
    kept as warning texts."""

    def __init__(self, lenient: bool) -> None:
        self.lenient = lenient
        self.warnings: list[str] = []

    def report(self, path: str, reason: str, lenient_note: str) -> None:
        if not self.lenient:
            raise DumpError(path, reason + " (--lenient: warn and go on)")
        self.warnings.append(f"{path}: {reason}; {lenient_note} (--lenient)")


def _suggestion(name: str, known: Iterable[str]) -> str:
    close = difflib.get_close_matches(name, sorted(known), n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


def check_known(obj: Any, where: str, path: str, issues: FieldIssues) -> None:
    """Report each field of ``obj`` (a dict) that a ``where`` object does not have."""
    if type(obj) is not dict:
        return  # the type is checked where the object is read
    known = KNOWN[where]
    if obj.keys() <= known:
        return
    for name in obj.keys() - known:
        issues.report(f"{path}.{name}" if path else name,
                      f"unknown field {name!r}{_suggestion(name, known)}", "ignored")


def check_keys(keys: list, path_of, issues: FieldIssues, *, all_present: bool) -> None:
    """:func:`check_known` for every key object of a list, fast when each has exactly the six
    fields (``all_present``: every key has all six, so a count says there are no others)."""
    if all_present and sum(map(len, keys)) == 6 * len(keys):
        return
    for j, key in enumerate(keys):
        if type(key) is dict and not key.keys() <= KEY_FIELDS:
            check_known(key, "key", path_of(j), issues)


# --- duplicates -----------------------------------------------------------------------------------

def count_members(value: Any) -> int:
    """Members of every object in ``value`` plus the colons inside its strings: what
    ``text.count(b":")`` is for the JSON text of ``value`` when no object repeats a field."""
    if type(value) is dict:
        return len(value) + sum(k.count(":") + count_members(v) for k, v in value.items())
    if type(value) is list:
        return sum(map(count_members, value)) if value and type(value[0]) in (dict, list, str) \
            else sum(count_members(v) for v in value if type(v) in (dict, list, str))
    if type(value) is str:
        return value.count(":")
    return 0


def members_of_dump(doc: Any) -> int:
    """:func:`count_members` of a dump, with its tracks and keys counted in bulk (their
    strings, bone names and channels, hold no colons in a dump as written; one that does
    only sends the caller to the slow :func:`find_duplicates`)."""
    if type(doc) is not dict:
        return count_members(doc)
    total = 0
    for name, value in doc.items():
        total += 1 + name.count(":")
        if name != "records" or type(value) is not list:
            total += count_members(value)
            continue
        for r in value:
            if type(r) is not dict:
                total += count_members(r)
                continue
            for rk, rv in r.items():
                total += 1 + rk.count(":")
                total += _members_of_tracks(rv) if rk in ("tracks", "frame_tracks") \
                    else count_members(rv)
    return total


def _members_of_tracks(tracks: Any) -> int:
    try:
        return sum(map(len, tracks)) + sum(sum(map(len, t["keyframes"])) for t in tracks)
    except (TypeError, KeyError):
        return count_members(tracks)


def find_duplicates(text: str | bytes) -> list[tuple[str, str]]:
    """(JSON path of the object, field) for every field given twice in ``text``; slow (the
    standard library's parser with a hook), so called only when the fast count says so."""
    dup_of: dict[int, list[str]] = {}

    def pairs(items: list[tuple[str, Any]]) -> dict:
        out: dict = {}
        for k, v in items:
            if k in out:
                dup_of.setdefault(id(out), []).append(k)
            out[k] = v
        return out

    doc = json.loads(text, object_pairs_hook=pairs)
    found: list[tuple[str, str]] = []
    stack: list[tuple[Any, str]] = [(doc, "")]
    while stack and dup_of:
        value, path = stack.pop()
        if type(value) is dict:
            for name in dup_of.pop(id(value), []):
                found.append((path, name))
            stack.extend((v, f"{path}.{k}" if path else k) for k, v in value.items()
                         if type(v) in (dict, list))
        elif type(value) is list:
            stack.extend((v, f"{path}[{i}]") for i, v in enumerate(value) if type(v) in (dict, list))
    return sorted(found)


# --- a JSON path in words ---------------------------------------------------------------------------

_PATH = re.compile(r"^(?:records\[(\d+)\](?:\.(tracks|frame_tracks)\[(\d+)\]"
                   r"(?:\.keyframes\[(\d+)\])?)?|sequences\[(\d+)\]|extra_blocks\[(\d+)\])")


def _get(seq: Any, i: int) -> Any:
    return seq[i] if type(seq) is list and 0 <= i < len(seq) else None


def _users(doc: dict, record: dict) -> list[str]:
    rid = record.get("id")
    seqs = doc.get("sequences")
    if type(seqs) is not list:
        return []
    return [str(s.get("name")) for s in seqs if type(s) is dict and s.get("record") == rid]


def _track_words(i: int, track: Any) -> str:
    if type(track) is not dict:
        return f"track {i}"
    who = track.get("bone_name") or (f"node {track['node_index']}" if track.get("node_index")
                                     is not None else f"bone {track.get('bone_id')}")
    return f"track {i} {who} {track.get('channel')} {track.get('axis')}"


def describe(doc: Any, path: str) -> str:
    """The place ``path`` names, in words: ``record 0: A_WALK_L_02, ...; track 15 RightFoot
    rot x; key 1 (frame 3)``, as far as the document says; "" when it says nothing more."""
    m = _PATH.match(path)
    if m is None or type(doc) is not dict:
        return ""
    try:
        if m[5] is not None:
            seq = _get(doc.get("sequences"), int(m[5]))
            return f"sequence {seq['name']}" if type(seq) is dict and "name" in seq else ""
        if m[6] is not None:
            block = _get(doc.get("extra_blocks"), int(m[6]))
            if type(block) is not dict:
                return ""
            users = [str(s.get("name")) for s in doc.get("sequences") or []
                     if type(s) is dict and s.get("extra") == block.get("id")]
            return f"extra block of {_names(users)}" if users else ""
        record = _get(doc.get("records"), int(m[1]))
        if type(record) is not dict:
            return ""
        users = _users(doc, record)
        parts = [f"record {m[1]}: {_names(users)}" if users else f"record {m[1]} (no sequence uses it)"]
        if m[3] is not None:
            track = _get(record.get(m[2]), int(m[3]))
            parts.append(_track_words(int(m[3]), track))
            if m[4] is not None and type(track) is dict:
                key = _get(track.get("keyframes"), int(m[4]))
                frame = key.get("frame") if type(key) is dict else None
                parts.append(f"key {m[4]}" + (f" (frame {frame})" if type(frame) is int else ""))
        return "; ".join(parts)
    except (TypeError, KeyError, AttributeError):  # a broken document says less
        return ""


def _names(names: list[str]) -> str:
    return ", ".join(names[:4]) + (f" and {len(names) - 4} more" if len(names) > 4 else "")


def with_place(exc: DumpError, doc: Any) -> DumpError:
    """``exc`` with the place its path names added to its reason, in words."""
    words = describe(doc, exc.path) if exc.path else ""
    if not words or words in exc.reason:
        return exc
    return DumpError(exc.path, f"{exc.reason} ({words})")


# ---- reading one field of a JSON object, with its path for errors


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


_HEX_TEXT = re.compile(r"(?:[0-9a-f]{2})*")


def _hex(obj: dict, key: str, path: str) -> bytes:
    """Bytes given as lowercase hex, two digits per byte, nothing else (no spaces, no
    prefix, no capitals): exactly what the schema of ``motn schema`` accepts."""
    value = _field(obj, key, path, str, what="a hex string")
    if _HEX_TEXT.fullmatch(value) is None:
        raise DumpError(f"{path}.{key}" if path else key,
                        "expected bytes as lowercase hex digits, two per byte, nothing else")
    return bytes.fromhex(value)


def _object(value: Any, path: str) -> dict:
    if not isinstance(value, dict):
        raise DumpError(path, f"expected an object, got {_type_name(value)}")
    return value


def _array(obj: dict, key: str, path: str) -> list:
    return _field(obj, key, path, list, what="an array")
