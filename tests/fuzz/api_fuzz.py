"""The editing-API fuzzer (issue 26): random sequences of edits through the public API,
some with hostile arguments, then write, load back and compare.

Properties of one case (:func:`check`):

- **no escape**: an edit raises nothing but TypeError, ValueError (MotnError included),
  IndexError or KeyError, and a refused edit leaves the model as it was;
- **checked when set**: after edits that were all accepted, ``to_bytes(strict=False)``
  does not refuse (a refusal at write time is a check the edit should have made);
- **no silent loss or invention**: ``load(to_bytes(f))`` is exactly the edited model
  (:func:`model_canon`: names, which record and extra block each entry uses, the records
  in data-section order with their kind, frame count, rig word and keys or bytes, the
  file-level fields), through both parsers (the differential), and so is
  ``pack(dump_dict(f))`` (the provenance in ``file.original`` never undoes an edit);
- the written file rebuilds byte for byte.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache
from collections.abc import Callable
from typing import Any

import numpy as np

import motn_kaitai
from motn_kaitai import MotnError, export

import harness
import seeds
import surfaces

#: What a refused edit may raise.
REFUSALS = (TypeError, ValueError, IndexError, KeyError)
#: Whole-file rules the writer checks, which no single edit decides: an orphan record after
#: the last record an entry uses would be read back as trailer bytes (writer.py).
WRITE_TIME_RULES = {"data_section.records"}


@cache
def bases() -> tuple[tuple[str, bytes], ...]:
    return (*seeds.small_files(), ("swapped_names", surfaces.swapped_names_file()),
            ("orphan_record", surfaces.orphan_record_file()),
            ("own_blocks", surfaces.own_blocks_file()))


# --- what a model says ----------------------------------------------------------------------------

def _record_content(rec: motn_kaitai.Record) -> tuple:
    try:
        return _content(rec)
    except Exception as exc:  # noqa: BLE001 - an accepted edit left a record no one can encode
        return ("unencodable", type(exc).__name__)


def _content(rec: motn_kaitai.Record) -> tuple:
    if rec.error is not None:
        return ("damaged", bytes(rec.raw or b""))
    if rec.kind == "keyframed":
        parts: list[Any] = []
        for t in rec.tracks:
            parts.append((int(t.bone_id), t.channel, t.axis, np.asarray(t.frames, np.int64).tobytes(),
                          np.asarray(t.flags, np.uint8).tobytes(),
                          np.asarray(t.words, np.uint16).tobytes()))
        counts = [max(0, t.num_keys - 2) for t in rec.tracks]
        wide = bool(rec.wide_key_counts) or any(c > 255 for c in counts)
        return ("keyframed", wide, tuple(parts))
    from motn_kaitai.kinds import encode_kind
    view = rec.sampled if rec.kind == "sampled" else rec.prop
    return (rec.kind, encode_kind(view))


def model_canon(f: motn_kaitai.MotnFile) -> tuple:
    """What the model says about its file (see the module docstring)."""
    from motn_kaitai import writer
    order = writer.record_order(f)
    position = {id(r): n for n, r in enumerate(order)}
    pad = _safe(bytes, f.name_padding) if f.name_padding is not None else None
    return (tuple((s.name, position[id(s.record)], _safe(bytes, s.extra)) for s in f.sequences),
            tuple((r.kind, _safe(int, r.frame_count), _safe(int, r.rig_info), _record_content(r))
                  for r in order),
            _safe(bytes, f.trailer), _safe(int, f.attributes_high), _safe(bytes, f.header_padding),
            pad if isinstance(pad, bytes) and pad.strip(b"\0") else None)


def _safe(kind: type, value: Any) -> Any:
    """``kind(value)``, or a marker when an accepted edit left a value of the wrong kind."""
    if kind is bytes and isinstance(value, int) and not isinstance(value, bool):
        return ("not bytes", repr(value))  # bytes(5) would be five zero bytes
    try:
        return kind(value)
    except Exception:  # noqa: BLE001
        return ("not " + kind.__name__, repr(value)[:40])


def canon_differences(a: tuple, b: tuple) -> list[str]:
    names = ["entries", "records", "trailer", "attributes_high", "header_padding", "name_padding"]
    return [n for n, x, y in zip(names, a, b) if x != y]


# --- the edits ------------------------------------------------------------------------------------

def _hostile(rng, good: Any) -> Any:
    """Usually ``good``; sometimes a wrong type or value."""
    if rng.randint(0, 4):
        return good
    return rng.choice([None, "1", 1.5, b"x", [1], -1, 2 ** 70, -(2 ** 70), math.nan, math.inf,
                       True, 0x8000, 0x10000, np.float64(2.0)])


def _keyframed(f) -> list:
    out = []
    for s in f.sequences:
        try:
            if s.kind == "keyframed" and s.record.tracks:
                out.append(s)
        except MotnError:
            pass
    return out


def _of_kind(f, kind: str) -> list:
    out = []
    for s in f.sequences:
        try:
            if s.kind == kind and getattr(s, kind) is not None:
                out.append(s)
        except MotnError:
            pass
    return out


def e_rename(f, rng):
    s = rng.choice(f.sequences)
    old = s.name
    name = _hostile(rng, rng.choice([f"N{rng.randint(0, 999)}", s.name + "_B", "x" * 40]))
    f.rename_sequence(old, name)
    return f"rename {old!r} -> {name!r}"


def e_remove(f, rng):
    s = rng.choice(f.sequences)
    f.remove_sequence(s.name)
    return f"remove {s.name!r}"


def e_add(f, rng):
    s = rng.choice(f.sequences)
    rec = s.record if rng.randint(0, 1) else s.record.copy()
    name = _hostile(rng, f"ADD{rng.randint(0, 999)}")
    index = rng.randint(0, len(f.sequences))
    f.add_sequence(name, rec, index=index)
    return f"add {name!r} at {index} (record of {s.name!r}{', copied' if rec is not s.record else ''})"


def e_alias(f, rng):
    a, b = rng.choice(f.sequences), rng.choice(f.sequences)
    f.alias(a.name, b.name)
    return f"alias {a.name!r} -> {b.name!r}"


def e_unalias(f, rng):
    s = rng.choice(f.sequences)
    f.unalias(s.name)
    return f"unalias {s.name!r}"


def e_replace_record(f, rng):
    a, b = rng.choice(f.sequences), rng.choice(f.sequences)
    f.replace_record(a.name, b.record.copy())
    return f"replace_record {a.name!r} with a copy of {b.name!r}'s"


def e_assign(f, rng):
    a, b = rng.choice(f.sequences), rng.choice(f.sequences)
    a.record = b.record.copy()
    return f"{a.name!r}.record = copy of {b.name!r}'s"


def e_file_field(f, rng):
    name = rng.choice(["trailer", "attributes_high", "header_padding", "name_padding"])
    good = {"trailer": b"edited".ljust(32, b"\0"), "attributes_high": rng.randint(0, 0xFFFFF),
            "header_padding": bytes([rng.randint(0, 255)]) * 12,
            "name_padding": rng.choice([None, b"\0" * 4, b"\0\0"])}[name]
    value = _hostile(rng, good)
    setattr(f, name, value)
    return f"file.{name} = {value!r}"


def e_key(f, rng):
    seqs = _keyframed(f)
    if not seqs:
        return "no keyframed record"
    s = rng.choice(seqs)
    rec = s.record
    i = rng.randint(0, len(rec.tracks) - 1)
    t = rec.tracks[i]
    how = rng.choice(["value", "slopes", "frame", "insert", "remove"])
    n = t.num_keys
    if how == "value":
        j = rng.randint(0, n - 1)
        new = t.with_key(j, value=_hostile(rng, rng.choice([0.0, 0.5, -2.0, 100.0])))
    elif how == "slopes":
        j = rng.randint(0, n - 1)
        new = t.with_key(j, slope_in=_hostile(rng, 1.0), slope_out=_hostile(rng, -0.5))
    elif how == "frame":
        j = rng.randint(1, n - 2) if n > 2 else 0
        new = t.with_key(j, frame=_hostile(rng, int(t.frames[j]) + rng.choice([-1, 0, 1])))
    elif how == "insert":
        j = rng.randint(1, n - 1)
        frame = _hostile(rng, int(t.frames[j - 1]))
        new = t.insert_key(j, frame=frame, value=_hostile(rng, 0.25))
    else:
        j = rng.randint(0, n - 1)
        new = t.remove_key(j)
    rec.replace_track(i, new)
    return f"{how} key {j} of track {i} of {s.name!r}"


def e_track(f, rng):
    seqs = _keyframed(f)
    if not seqs:
        return "no keyframed record"
    s, other = rng.choice(seqs), rng.choice(seqs)
    rec = s.record
    if rng.randint(0, 1) and len(rec.tracks) > 1:
        t = rec.tracks[rng.randint(0, len(rec.tracks) - 1)]
        rec.remove_track((int(t.bone_id), t.channel, t.axis))
        return f"remove track {t} of {s.name!r}"
    t = rng.choice(other.record.tracks)
    rec.add_track(t)
    return f"add track {t} of {other.name!r} to {s.name!r}"


def e_sampled(f, rng):
    seqs = _of_kind(f, "sampled")
    if not seqs:
        return "no sampled record"
    s = rng.choice(seqs)
    view = s.sampled
    if rng.randint(0, 2) == 0:
        name = rng.choice(["rig", "unknown_0c", "mask", "frame_count"])
        value = _hostile(rng, rng.randint(0, 0x7FFF) if name != "mask" else view.mask)
        setattr(view, name, value)
        return f"{s.name!r}.sampled.{name} = {value!r}"
    col = rng.randint(0, view.words.shape[1] - 1)
    values = np.linspace(-1.0, 1.0, view.frame_count)
    if not rng.randint(0, 3):
        values[rng.randint(0, len(values) - 1)] = rng.choice([math.nan, math.inf, 1e9])
    view.set_values(col, values)
    return f"{s.name!r}.sampled.set_values({col})"


def e_prop(f, rng):
    seqs = _of_kind(f, "prop")
    if not seqs:
        return "no prop record"
    s = rng.choice(seqs)
    view = s.prop
    if rng.randint(0, 2) == 0 or not view.nodes:
        name = rng.choice(["unknown_04", "unknown_06", "unknown_0a", "frame_count"])
        value = _hostile(rng, rng.randint(0, 0xFFFF) if name != "frame_count" else view.frame_count)
        setattr(view, name, value)
        return f"{s.name!r}.prop.{name} = {value!r}"
    node = rng.randint(0, len(view.nodes) - 1)
    channel = rng.choice(["rot", "scale", "pos"])
    values = np.full(1 if channel == "pos" else view.num_samples, 0.5)
    if not rng.randint(0, 3):
        values[0] = rng.choice([math.nan, math.inf, 1e9])
    view.set_values(node, channel, rng.choice("xyz"), values)
    return f"{s.name!r}.prop.set_values({node}, {channel})"


def e_events(f, rng):
    s = rng.choice(f.sequences)
    block = s.extra_data
    if block.events:
        ev = rng.choice(block.events)
        ev.frame = _hostile(rng, ev.frame + 1)
    else:
        block.flags = _hostile(rng, block.flags ^ 1) if hasattr(block, "flags") else 0
    s.set_extra(block)
    return f"edit the extra block of {s.name!r}"


EDITS: dict[str, Callable] = {
    "rename": e_rename, "remove": e_remove, "add": e_add, "alias": e_alias, "unalias": e_unalias,
    "replace_record": e_replace_record, "assign": e_assign, "file_field": e_file_field,
    "key": e_key, "track": e_track, "sampled": e_sampled, "prop": e_prop, "events": e_events}


# --- one case -------------------------------------------------------------------------------------

@dataclass
class ApiOutcome:
    steps: list[str] = field(default_factory=list)
    refused: int = 0
    escape: BaseException | None = None
    signature: str | None = None
    written: bool = False


def run(label: str, rng, *, length: int | None = None, differential: bool = True
        ) -> tuple[ApiOutcome, list[str]]:
    """Apply ``length`` (default 1-6) random edits to the base ``label`` and judge."""
    data = dict(bases())[label]
    f = motn_kaitai.load(data)
    out = ApiOutcome()
    broken: list[str] = []
    all_accepted = True
    for _ in range(length if length is not None else rng.randint(1, 6)):
        if not f.sequences:
            break
        name = rng.choice(sorted(EDITS))
        before = model_canon(f)
        try:
            out.steps.append(EDITS[name](f, rng))
        except REFUSALS as exc:
            out.refused += 1
            all_accepted = False
            out.steps.append(f"{name}: refused ({type(exc).__name__}: {str(exc)[:80]})")
            after = model_canon(f)
            if after != before:
                broken.append(f"refused edit changed the model: {name}: "
                              + ",".join(canon_differences(before, after)))
                return out, broken
        except Exception as exc:  # noqa: BLE001 - the finding
            out.escape, out.signature = exc, harness.signature(exc)
            return out, [f"escape: {out.signature} ({name})"]
    return out, broken + _judge(f, out, all_accepted, differential)


def _judge(f, out: ApiOutcome, all_accepted: bool, differential: bool) -> list[str]:
    want = model_canon(f)
    try:
        data = motn_kaitai.to_bytes(f, strict=False)
    except MotnError as exc:
        if all_accepted and exc.field not in WRITE_TIME_RULES:
            return [f"write refused accepted edits: {exc.field}"]
        return []
    except Exception as exc:  # noqa: BLE001
        out.escape, out.signature = exc, harness.signature(exc)
        return [f"escape: {out.signature} (to_bytes)"]
    out.written = True
    broken = []
    parsers = ("numpy", "kaitai") if differential else ("numpy",)
    for parser in parsers:
        try:
            back = motn_kaitai.load(data, parser=parser)
            got = model_canon(back)
        except MotnError as exc:
            broken.append(f"written file does not load ({parser}): {exc.field}")
            continue
        broken += [f"silent change ({parser}): {d}" for d in canon_differences(want, got)]
        if parser == "numpy" and motn_kaitai.to_bytes(back, strict=False) != data:
            broken.append("written file does not rebuild byte for byte")
    try:
        packed = surfaces.pack_dict(export.dump_dict(f))
    except MotnError as exc:
        broken.append(f"pack refused the dump of the edited model: {str(exc)[:60]}")
    else:
        try:
            broken += [f"dump/pack changed: {d}" for d in
                       canon_differences(want, model_canon(motn_kaitai.load(packed)))]
        except MotnError as exc:
            broken.append(f"pack of the dump does not load: {exc.field}")
    return sorted(set(broken))


def explain(label: str, out: ApiOutcome, broken: list[str]) -> str:
    lines = [f"base {label}", *[f"  {s}" for s in out.steps], *broken]
    if out.escape is not None:
        lines.append(repr(out.escape))
    return "\n".join(lines)
