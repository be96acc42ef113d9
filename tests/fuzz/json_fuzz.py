"""The JSON-level fuzzer for ``motn pack`` (issue 26): mutate a dump document, pack it,
and judge the outcome.

A case is one mutant of a base dump (:func:`bases`). Properties (:func:`check`):

- **no escape**: pack raises nothing but ``DumpError`` (a MotnError with a JSON path);
  a refusal names a path, except for the few whole-document errors;
- **nothing written that does not load, or loads newly damaged**: the packed bytes load
  and every sequence decodes, unless the mutant itself said the record was damaged;
- **no silent loss or invention**: what the mutant asks for (:func:`canon`: the file
  fields, each entry's name, record and extra block, each written record's kind, frame
  count, rig word and keys or raw bytes, each block's events) is what a fresh dump of the
  packed file says, keys re-encoded within binary16 rounding; a sampled or prop record's
  per-frame values where they differ from its words (the unit changed under them), within
  what binary16 or 1/65536 turn holds;
- **the parsers agree**: ``load(parser="kaitai")`` of the packed bytes gives the same
  names, damaged entries, decoded content and rebuilt bytes as the numpy path
  (``properties.disagreement``), and the same dump.

Every field is mutated, ``frame_tracks`` (the first three keys of each) and the
``sampled``/``prop`` views too (issue 25 made per-frame values editable); unknown fields are
not added.
"""
from __future__ import annotations

import contextlib
import copy
import math
import re
import signal
from dataclasses import dataclass, field
from functools import cache
from typing import Any

import numpy as np
import orjson

import motn_kaitai
from motn_kaitai import MotnError, export

import harness
import properties
import seeds
import surfaces

#: Informative fields pack does not read (docs/DUMP-JSON.md "Packing a dump").
INFORMATIVE = re.compile(r"(^|\.)(index|data_ofs|bone_name|error|tool|source|frame_rate)\b")
#: Per-frame tracks and keys mutated: a record's first four tracks, a track's first three keys
#: (issue 25 made ``frame_tracks`` editable; their read-only parts and the ``sampled``/``prop``
#: views are refused by path), so they do not crowd out the other fields (all of them: 69 % of
#: a small file's leaves).
MUTATED_FRAME_TRACKS, MUTATED_FRAME_KEYS = 4, 3
_FRAME_PATH = re.compile(r"frame_tracks\[(\d+)\](?:\.keyframes\[(\d+)\])?")


def _mutated(path: str) -> bool:
    m = _FRAME_PATH.search(path)
    return m is None or (int(m[1]) < MUTATED_FRAME_TRACKS
                         and (m[2] is None or int(m[2]) < MUTATED_FRAME_KEYS))


#: Whole-document refusals that have no narrower path.
DOCUMENT_ERRORS = ("malformed JSON", "version-1 dump", "missing field")

INTERESTING = [0, 1, -1, 2, 3, 4, 0x7F, 0x80, 0xFF, 0x100, 0x7FFF, 0x8000, 0xFFFF, 0x10000,
               2 ** 31, 2 ** 32, 2 ** 62, 2 ** 63, 2 ** 64, -(2 ** 63) - 1, 0.5, -0.0, 1e300,
               65504.0, 65520.0, 1e-8, "", "zz", "ab cd", "AB", "00", "0x00", None, True, False,
               [], {}, [0], "rad", "deg", "rev", "pos", "rot", "x", "z", "keyframed", "sampled",
               "prop"]


@cache
def bases() -> tuple[tuple[str, bytes], ...]:
    """(label, file bytes) of the bases whose dumps are mutated."""
    return (("struct_built", seeds.struct_built()),
            *[(label, data) for label, data in seeds.small_files() if label != "struct_built"],
            ("swapped_names", surfaces.swapped_names_file()),
            ("orphan_record", surfaces.orphan_record_file()),
            ("own_blocks", surfaces.own_blocks_file()))


@cache
def _base_json(label: str) -> bytes:
    data = dict(bases())[label]
    return orjson.dumps(surfaces.dump(motn_kaitai.load(data), data, label))


def base_doc(label: str) -> dict:
    """A fresh copy of the base's dump (through orjson: ten times a deepcopy's speed)."""
    return orjson.loads(_base_json(label))


@cache
def _base_paths(label: str) -> tuple[tuple[str, Any], ...]:
    """(path, value) of every mutable value of the base's dump, computed once per base:
    a mutant's paths are the base's (a stacked mutation may find one gone: skipped)."""
    return tuple((p, v) for p, v in leaves(base_doc(label)) if _mutated(p))


_CURRENT: list[str] = [""]  # the base being mutated (its cached paths)


# --- paths ----------------------------------------------------------------------------------------

def leaves(obj: Any, path: str = "") -> list[tuple[str, Any]]:
    """(path, value) of every value in the document, containers included."""
    out = [(path, obj)] if path else []
    if isinstance(obj, dict):
        for k, v in obj.items():
            out += leaves(v, f"{path}.{k}" if path else k)
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            out += leaves(v, f"{path}[{i}]")
    return out


def _parts(path: str) -> list[str | int]:
    return [int(p[1:-1]) if p.startswith("[") else p for p in re.findall(r"[^.\[\]]+|\[\d+\]", path)]


def _parent(doc: Any, path: str) -> tuple[Any, str | int]:
    parts = _parts(path)
    node = doc
    for p in parts[:-1]:
        node = node[p]
    return node, parts[-1]


def get(doc: Any, path: str) -> Any:
    node, last = _parent(doc, path)
    return node[last]


def put(doc: Any, path: str, value: Any) -> None:
    node, last = _parent(doc, path)
    node[last] = value


# --- mutators -------------------------------------------------------------------------------------

@dataclass
class JsonMutation:
    doc: dict
    description: str
    label: str = ""
    steps: list[str] = field(default_factory=list)


def _targets(doc: dict, rng, want=None) -> list[str]:
    return [p for p, v in _base_paths(_CURRENT[0]) if want is None or want(p, v)]


def _pick(doc: dict, rng, want=None) -> str | None:
    """A path, weighted so file-level and record-level fields are not drowned by keys."""
    paths = _targets(doc, rng, want)
    if not paths:
        return None
    keys = [p for p in paths if ".keyframes[" in p]
    other = [p for p in paths if ".keyframes[" not in p]
    pool = keys if keys and (not other or rng.randint(0, 2) == 0) else other
    return rng.choice(pool)


def m_set(doc: dict, rng) -> str:
    path = _pick(doc, rng)
    if path is None:
        return "nothing to set"
    value = rng.choice(INTERESTING)
    put(doc, path, copy.deepcopy(value))
    return f"set {path} = {value!r}"


def m_nudge(doc: dict, rng) -> str:
    path = _pick(doc, rng, lambda p, v: type(v) in (int, float))
    if path is None:
        return "nothing to nudge"
    v = get(doc, path)
    new = v + rng.choice([-1, 1, 2, 255, 256]) if type(v) is int else \
        rng.choice([v * 1.5, v + 0.1, -v, v * 1e-3, v + 100.0])
    put(doc, path, new)
    return f"nudge {path}: {v!r} -> {new!r}"


def m_hex(doc: dict, rng) -> str:
    path = _pick(doc, rng, lambda p, v: isinstance(v, str) and len(v) >= 2
                 and re.fullmatch(r"[0-9a-f]*", v) is not None)
    if path is None:
        return "no hex"
    v = get(doc, path)
    how = rng.choice(["cut2", "cut4", "append00", "flip", "space", "upper", "zero", "ff", "prefix"])
    i = rng.randint(0, len(v) - 1)
    new = {"cut2": v[:-2], "cut4": v[:-4], "append00": v + "00",
           "flip": v[:i] + format(int(v[i], 16) ^ rng.randint(1, 15), "x") + v[i + 1:],
           "space": v[:2] + " " + v[2:], "upper": v.upper(), "zero": "0" * len(v),
           "ff": "f" * len(v), "prefix": "0x" + v}[how]
    put(doc, path, new)
    return f"hex {how} {path}" + (f" at {i}" if how == "flip" else "")


def m_delete(doc: dict, rng) -> str:
    path = _pick(doc, rng, lambda p, v: not p.endswith("]"))
    if path is None:
        return "nothing to delete"
    node, last = _parent(doc, path)
    del node[last]
    return f"delete {path}"


def m_list(doc: dict, rng) -> str:
    path = _pick(doc, rng, lambda p, v: isinstance(v, list) and len(v) > 0)
    if path is None:
        return "no list"
    lst = get(doc, path)
    how = rng.choice(["drop", "dup", "swap", "reverse", "clear"])
    i, j = rng.randint(0, len(lst) - 1), rng.randint(0, len(lst) - 1)
    if how == "drop":
        del lst[i]
    elif how == "dup":
        lst.insert(j, copy.deepcopy(lst[i]))
    elif how == "swap":
        lst[i], lst[j] = lst[j], lst[i]
    elif how == "reverse":
        lst.reverse()
    else:
        lst.clear()
    return f"list {how} {path}" + (f" {i},{j}" if how in ("dup", "swap") else f" {i}" if how == "drop" else "")


def m_reference(doc: dict, rng) -> str:
    """Re-point an entry at another record or block, or flip a record's orphan flag."""
    seqs, recs, blocks = doc.get("sequences"), doc.get("records"), doc.get("extra_blocks")
    if not (isinstance(seqs, list) and seqs and isinstance(recs, list) and recs
            and isinstance(blocks, list) and blocks):
        return "no references"
    how = rng.choice(["record", "extra", "orphan", "new-entry", "rename"])
    i = rng.randint(0, len(seqs) - 1)
    if not isinstance(seqs[i], dict):
        return "entry is not an object"
    if how == "record":
        seqs[i]["record"] = rng.choice(recs).get("id") if isinstance(rng.choice(recs), dict) else 0
    elif how == "extra":
        b = rng.choice(blocks)
        seqs[i]["extra"] = b.get("id") if isinstance(b, dict) else 0
    elif how == "orphan":
        k = rng.randint(0, len(recs) - 1)
        if isinstance(recs[k], dict):
            recs[k]["orphan"] = not recs[k].get("orphan", False)
        return f"flip orphan of records[{k}]"
    elif how == "new-entry":
        entry = copy.deepcopy(seqs[i])
        entry["name"] = f"NEW_{rng.randint(0, 99)}"
        seqs.insert(rng.randint(0, len(seqs)), entry)
        return f"new entry from sequences[{i}]"
    else:
        seqs[i]["name"] = rng.choice(["", "A" * 300, "X", "na\u00efve", "nul\0", str(seqs[i].get("name")) + "2"])
    return f"{how} of sequences[{i}]"


def m_key(doc: dict, rng) -> str:
    """Edit a key the way a user would: its value, slopes or frame."""
    path = _pick(doc, rng, lambda p, v: re.search(r"\.keyframes\[\d+\]$", p) is not None)
    if path is None:
        return "no keys"
    key = get(doc, path)
    if not isinstance(key, dict):
        return "key is not an object"
    f = rng.choice(["value", "slope_in", "slope_out", "frame", "all", "null"])
    if f == "frame":
        key["frame"] = key.get("frame", 0) + rng.choice([-1, 1]) if type(key.get("frame")) is int else 0
    elif f == "null":
        key["value"] = key["slope_in"] = key["slope_out"] = None
    else:
        for g in (["value", "slope_in", "slope_out"] if f == "all" else [f]):
            key[g] = rng.choice([0.0, 0.25, -1.5, 3.0, 1e-6, 700.0, 1e5])
    return f"key {f} {path}"


MUTATORS = {"set": m_set, "nudge": m_nudge, "hex": m_hex, "delete": m_delete, "list": m_list,
            "reference": m_reference, "key": m_key}


def mutate(label: str, rng, name: str | None = None) -> JsonMutation:
    """One mutant of the base ``label``'s dump (``name``: a mutator, or "havoc": 2-4)."""
    doc = base_doc(label)
    _CURRENT[0] = label
    name = name or rng.choice(sorted(MUTATORS) + ["havoc"])
    names = [rng.choice(sorted(MUTATORS)) for _ in range(rng.randint(2, 4))] \
        if name == "havoc" else [name]
    steps = []
    for n in names:
        try:
            steps.append(MUTATORS[n](doc, rng))
        except (KeyError, IndexError, TypeError, ValueError) as exc:  # path gone by an earlier step
            steps.append(f"{n}: skipped ({type(exc).__name__})")
    return JsonMutation(doc, f"{label}: {name}: " + "; ".join(steps), label, steps)


# --- the oracle -----------------------------------------------------------------------------------

_SCALES = {"rad": 2 * math.pi, "deg": 360.0, "rev": 1.0}


def _decoded(words: list[int], scale: float) -> tuple[float, float, float]:
    halves = np.array(words, dtype=np.uint16).view(np.float16).astype(np.float64) * scale
    n = len(words)
    value = float(halves[-1]) if n else 0.0
    s_in = float(halves[0]) if n >= 2 else 0.0
    s_out = float(halves[1]) if n == 3 else s_in
    return value, s_in, s_out


def _key_canon(key: dict, scale: float) -> tuple:
    if key.get("words") is None:  # a new key: encoded from its value and slopes (0 if absent)
        s_in, s_out = key.get("slope_in"), key.get("slope_out")
        s_in, s_out = (s_out if s_in is None else s_in), (s_in if s_out is None else s_out)
        return key["frame"], (float(key["value"]), float(s_in or 0), float(s_out or 0))
    decoded = _decoded(key["words"], scale)
    asked = tuple(decoded[i] if key.get(f) is None else float(key[f])
                  for i, f in enumerate(("value", "slope_in", "slope_out")))
    return key["frame"], asked


def _frame_value(word: int, encoding: str, turn: float) -> float:
    if encoding == "angle16":
        return float(np.int16(np.uint16(word))) / 65536.0 * turn
    return float(np.array([word], dtype=np.uint16).view(np.float16)[0])


def _frame_canon(r: dict, unit: str) -> tuple[bool, list] | None:
    """What a sampled or prop record's ``frame_tracks`` ask for (each key's value, else
    what its word decodes to, in the document's unit), and whether that differs from the
    words (a value edit, or the unit changed under the values: pack writes the values)."""
    tracks = r.get("frame_tracks")
    if not isinstance(tracks, list):
        return None
    edited, out = False, []
    for t in tracks:
        turn = _SCALES[unit] if t["encoding"] == "angle16" else 1.0
        values = []
        for key in t["keyframes"]:
            words, value = key.get("words"), key.get("value")
            decoded = None if words is None else _frame_value(words[0], t["encoding"], turn)
            asked = decoded if value is None else float(value)  # None: neither (the stored word)
            # a value that is not its words', or words alone (a word edit): pack writes them
            edited |= (value is not None and asked != decoded) or (value is None and words is not None)
            values.append(asked)
        out.append((t["encoding"], turn, values))
    return edited, out


def _frames_close(asked: list, got: list) -> bool:
    """Per-frame values equal within what their encoding can hold (1/65536 turn; binary16)."""
    if [len(a[2]) for a in asked] != [len(g[2]) for g in got]:
        return False
    for (encoding, turn, va), (_, _, vg) in zip(asked, got):
        keep = [x is not None for x in va]  # a key with neither value nor words: not asked
        a, g = np.asarray(va, dtype=object)[keep].astype(float), np.asarray(vg)[keep]
        if encoding == "angle16":
            step = turn / 65536.0  # wrapped: an angle past half a turn comes back negative
            diff = np.abs((a - g + turn / 2) % turn - turn / 2)
            ok = diff <= step / 2 + 1e-12 * turn
        else:
            ok = (a == g) | (np.abs(a - g) <= np.maximum(np.abs(a), 2.0 ** -14) * 2.0 ** -11)
        if not ok.all():
            return False
    return True


def canon(doc: dict, *, as_packed: bool) -> dict:
    """What a document says about the file (see the module docstring). ``as_packed``: the
    records pack keeps are the used ones and those flagged ``orphan``."""
    unit = doc["units"]["rotation"]
    records = doc["records"]
    used = {e["record"] for e in doc["sequences"]}
    kept = [r for r in records if r["id"] in used or (as_packed and r.get("orphan"))] \
        if as_packed else records
    position = {r["id"]: n for n, r in enumerate(kept)}
    blocks = {b["id"]: b["bytes"] for b in doc["extra_blocks"]}
    out_records = []
    for r in kept:
        item: dict[str, Any] = {"kind": r["kind"], "frame_count": r["frame_count"],
                                "rig_info": r["rig_info"]}
        if r["kind"] == "keyframed" and "error" not in r:
            # the writer widens the counts where a track has more than 255 inner keys
            item["wide"] = bool(r.get("wide_key_counts", False)) or any(
                len(t["keyframes"]) - 2 > 255 for t in r["tracks"])
            item["tracks"] = [(t["bone_id"], t["channel"], t["axis"],
                               [_key_canon(k, _SCALES[unit] if t["channel"] == "rot" else 1.0)
                                for k in t["keyframes"]]) for t in r["tracks"]]
        else:
            item["raw"] = r["raw"]
            frames = _frame_canon(r, unit) if r["kind"] in ("sampled", "prop") else None
            if frames is not None:
                edited, item["frames"] = frames
                if edited:  # the values win: raw's frame words follow them (a prop node's
                    item["raw"] = "(follows frame_tracks)"  # constant may become an array)
        out_records.append(item)
    file = doc["file"]
    pad = file.get("name_padding")
    return {"file": (file["attributes_high"], file["header_padding"], file["trailer"],
                     pad if pad and pad.strip("0") else None),
            "sequences": [(e["name"], position[e["record"]], blocks[e["extra"]])
                          for e in doc["sequences"]],
            "blocks": [b["bytes"] for b in doc["extra_blocks"]],
            "records": out_records}


def _close(a: float, b: float, scale: float) -> bool:
    return a == b or abs(a - b) <= max(abs(a), abs(b)) * 2.0 ** -10 + 2.0 ** -23 * scale


def differences(asked: dict, got: dict, unit: str) -> list[str]:
    """How the packed file (``got``) differs from what the mutant asked for."""
    out = []
    for part in ("file", "sequences", "blocks"):
        if asked[part] != got[part]:
            out.append(f"silent loss: {part}")
    if len(asked["records"]) != len(got["records"]):
        return out + ["silent loss: record count"]
    for a, g in zip(asked["records"], got["records"]):
        if a.get("raw") == "(follows frame_tracks)":
            g = {**g, "raw": a["raw"]}
        plain = ("tracks", "frames")
        if {k: v for k, v in a.items() if k not in plain} != {k: v for k, v in g.items() if k not in plain}:
            out.append(f"silent loss: record fields ({a['kind']})")
            continue
        if "frames" in a and not _frames_close(a["frames"], g.get("frames", [])):
            out.append(f"silent loss: frame values ({a['kind']})")
            continue
        if "tracks" not in a:
            continue
        ta, tg = a["tracks"], g["tracks"]
        if [t[:3] for t in ta] != [t[:3] for t in tg] or [len(t[3]) for t in ta] != [len(t[3]) for t in tg]:
            out.append("silent loss: tracks")
            continue
        for t_a, t_g in zip(ta, tg):
            scale = _SCALES[unit] if t_a[1] == "rot" else 1.0
            for (fa, va), (fg, vg) in zip(t_a[3], t_g[3]):
                if fa != fg or not all(_close(x, y, scale) for x, y in zip(va, vg)):
                    out.append("silent loss: key")
                    break
    return sorted(set(out))


def _events_agree(doc: dict) -> bool:
    """Whether every block's ``events`` (where given) says what its bytes decode to."""
    from motn_kaitai.extra import decode_extra
    for b in doc["extra_blocks"]:
        if "events" not in b:
            continue
        try:
            events = [e.to_dict() for e in decode_extra(bytes.fromhex(b["bytes"])).events or []]
        except MotnError:
            events = None
        if events != b["events"] and not (events == [] and b["events"] is None):
            return False
    return True


@dataclass
class JsonOutcome:
    refused: MotnError | None = None
    packed: bytes | None = None
    escape: BaseException | None = None
    signature: str | None = None


def _pack(doc: dict) -> JsonOutcome:
    out = JsonOutcome()
    try:
        out.packed = surfaces.pack_dict(doc)
    except MotnError as exc:
        out.refused = exc
    except Exception as exc:  # noqa: BLE001 - every other exception is the finding
        out.escape, out.signature = exc, harness.signature(exc)
    return out


@contextlib.contextmanager
def watchdog(seconds: float):
    """Turn a pack that runs past ``seconds`` into a :class:`harness.Hang` escape."""
    def _alarm(signum, frame):
        raise harness.Hang(f"pack ran past {seconds} s")
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def check(m: JsonMutation, *, differential: bool = True) -> tuple[JsonOutcome, list[str]]:
    """Pack the mutant and return the outcome and the properties it broke."""
    try:
        with watchdog(30):
            out = _pack(m.doc)
    except harness.Hang as exc:
        out = JsonOutcome(escape=exc, signature="Hang in pack")
    return _judge(m, out, differential)


def _judge(m: JsonMutation, out: JsonOutcome, differential: bool) -> tuple[JsonOutcome, list[str]]:
    if out.escape is not None:
        return out, [f"escape: {out.signature}"]
    if out.refused is not None:
        exc = out.refused
        if not isinstance(exc, surfaces.dump_error()):
            return out, [f"refusal is not a DumpError: {type(exc).__name__}"]
        if not exc.path and not any(s in str(exc) for s in DOCUMENT_ERRORS):
            return out, [f"refusal names no path: {re.sub(r'[0-9]+', 'N', str(exc))[:60]}"]
        if "\n" in str(exc):
            return out, ["refusal is more than one line"]
        return out, []
    data = out.packed
    assert data is not None
    broken: list[str] = []
    try:
        f = motn_kaitai.load(data)
    except MotnError as exc:
        return out, [f"pack wrote a file that does not load: {exc.field}"]
    said_damaged = {e["name"] for e in m.doc["sequences"] if "error" in e} | {
        e["name"] for e in m.doc["sequences"]
        if any(r["id"] == e["record"] and "error" in r for r in m.doc["records"])}
    new_damage = [s.name for s, _ in f.damaged() if s.name not in said_damaged]
    if new_damage:
        broken.append("pack wrote newly damaged sequences")
    if not _events_agree(m.doc):
        broken.append("silent loss: events edit dropped")
    unit = m.doc["units"]["rotation"]
    redump = export.dump_dict(f, unit=unit, source=export.Source("packed", data))
    if not said_damaged and not new_damage:
        try:
            asked = canon(m.doc, as_packed=True)
        except (KeyError, TypeError, ValueError) as exc:  # pack accepted what canon cannot read
            broken.append(f"pack accepted an incomplete document: {type(exc).__name__}")
        else:
            broken += differences(asked, canon(redump, as_packed=False), unit)
    if differential:
        indices = list(range(len(f.sequences)))
        a = harness.exercise(data, indices)
        b = harness.exercise(data, indices, parser="kaitai")
        broken += properties.disagreement(a, b)
        if a.rebuild_difference is not None:
            broken.append("packed file does not rebuild byte for byte")
        other = motn_kaitai.load(data, parser="kaitai")
        if b.ok and export.dump_dict(other, unit=unit, source=export.Source("packed", data)) != redump:
            broken.append("parsers disagree: dump")
    return out, sorted(set(broken))


def explain(m: JsonMutation, out: JsonOutcome, broken: list[str]) -> str:
    lines = [m.description, *broken]
    if out.escape is not None:
        lines.append(repr(out.escape))
    if out.refused is not None:
        lines.append(f"refused: {out.refused}")
    return "\n".join(lines)
