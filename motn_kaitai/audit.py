"""Byte coverage of a MOTN file: which structure of motn.ksy explains each byte.

>>> from motn_kaitai import sample_path
>>> report = audit(sample_path().read_bytes())  # report.format() prints it
>>> report.ok  # False if any byte is unexplained or claimed inconsistently
True

The audit walks the two tiled regions, the extra-data blocks and the data
section, as chains: each structure is parsed where the previous one ended,
so blocks and records that no entry references ("orphans") are found. A
structure that fails to parse is reported as damaged, with the reason, and
the walk resumes at the next referenced offset, so the rest of the file is
still accounted for.
"""
from __future__ import annotations

import bisect
from dataclasses import dataclass, field
from collections.abc import Callable
from typing import Any

from kaitaistruct import KaitaiStruct

from . import checks
from .errors import MotnError
from .layout import ENTRY_SIZE, HEADER_SIZE, TRAILER_LEN
from .spec import Motn, parse, parse_record, wrap_kaitai_error

__all__ = ["audit", "AuditReport", "Claim", "Damage"]

#: Structure names, in file order; every claimed byte belongs to one of them.
STRUCTURES = (
    "header", "header padding", "sequence table",
    "extra: block headers", "extra: commands", "extra: events", "extra: opaque tails",
    "name pointers", "names", "name padding",
    "keyframed records", "sampled records", "prop records", "alignment bytes",
    "trailer",
)
#: Bytes of overlapping records the audit parses, as a multiple of the file's size.
OVERLAP_BUDGET_FACTOR = 4
_KIND_STRUCTURE = {"keyframed": "keyframed records", "sampled": "sampled records",
                   "prop": "prop records"}


@dataclass(frozen=True)
class Claim:
    """Bytes ``[start, end)`` explained as ``structure``; ``owner`` says which item."""

    start: int
    end: int
    structure: str
    owner: str


@dataclass(frozen=True)
class Damage:
    """A structure at ``[start, end)`` that does not parse, and why."""

    start: int
    end: int
    structure: str
    reason: str


@dataclass
class AuditReport:
    """The result of :func:`audit`.

    Attributes:
        size:          file length in bytes.
        by_structure:  bytes claimed per structure name (see ``STRUCTURES``).
        items:         number of items per structure (entries, blocks, records...).
        unexplained:   ``(start, end, why)`` of every byte range no structure claims
                       (damaged structures and non-zero padding included).
        conflicts:     ``(start, end, first, second)`` ranges claimed by two
                       structures that disagree.
        damaged:       structures that do not parse, with the reason.
        orphan_records: data-relative offsets of records no entry references.
        orphan_blocks: absolute offsets of extra blocks no entry references.
        extra_complete / extra_with_tail: extra blocks fully decoded / ending
                       in an opaque tail.
        tail_types:    event types or opcodes that started an opaque tail.
        trailer_text:  the build stamp.
        data_base:     absolute offset of the data section (``header.ofs_data``).
    """

    size: int
    by_structure: dict[str, int] = field(default_factory=dict)
    items: dict[str, int] = field(default_factory=dict)
    unexplained: list[tuple[int, int, str]] = field(default_factory=list)
    conflicts: list[tuple[int, int, str, str]] = field(default_factory=list)
    damaged: list[Damage] = field(default_factory=list)
    orphan_records: list[int] = field(default_factory=list)
    orphan_blocks: list[int] = field(default_factory=list)
    extra_complete: int = 0
    extra_with_tail: int = 0
    tail_types: dict[str, int] = field(default_factory=dict)
    trailer_text: str | None = None
    data_base: int | None = None

    @property
    def unexplained_bytes(self) -> int:
        """Total length of the unexplained ranges."""
        return sum(end - start for start, end, _ in self.unexplained)

    @property
    def explained_bytes(self) -> int:
        """Bytes claimed by exactly one consistent structure."""
        return self.size - self.unexplained_bytes - sum(e - s for s, e, _, _ in self.conflicts)

    @property
    def coverage(self) -> float:
        """Explained share of the file, 0.0-1.0."""
        return self.explained_bytes / self.size if self.size else 1.0

    @property
    def ok(self) -> bool:
        """Every byte is explained exactly once and nothing is damaged."""
        return not self.unexplained and not self.conflicts and not self.damaged

    def to_dict(self) -> dict[str, Any]:
        """The report as JSON-ready data."""
        return {
            "ok": self.ok, "size": self.size, "explained_bytes": self.explained_bytes,
            "unexplained_bytes": self.unexplained_bytes, "coverage": self.coverage,
            "by_structure": dict(self.by_structure), "items": dict(self.items),
            "unexplained": [{"start": s, "end": e, "why": w} for s, e, w in self.unexplained],
            "conflicts": [{"start": s, "end": e, "first": a, "second": b}
                          for s, e, a, b in self.conflicts],
            "damaged": [{"start": d.start, "end": d.end, "structure": d.structure,
                         "reason": d.reason} for d in self.damaged],
            "orphan_records": list(self.orphan_records), "orphan_blocks": list(self.orphan_blocks),
            "extra_blocks": {"complete": self.extra_complete, "with_tail": self.extra_with_tail,
                             "tail_types": dict(self.tail_types)},
            "trailer_text": self.trailer_text, "data_base": self.data_base,
        }

    def format(self) -> str:
        """A human-readable report."""
        lines = [f"{self.size:,} bytes: {100 * self.coverage:.2f} % explained, "
                 f"{self.unexplained_bytes:,} unexplained, "
                 f"{len(self.conflicts)} conflicting claim(s), {len(self.damaged)} damaged"]
        lines.append(f"{'structure':<22} {'bytes':>10}  items")
        for name in STRUCTURES:
            if name in self.by_structure:
                count = self.items.get(name)
                lines.append(f"{name:<22} {self.by_structure[name]:>10,}  {count if count else ''}")
        lines.append(f"{'total explained':<22} {self.explained_bytes:>10,}")
        total = self.extra_complete + self.extra_with_tail
        tails = ", ".join(f"{k} x{v}" for k, v in sorted(self.tail_types.items()))
        lines.append(f"extra blocks: {total}, {self.extra_complete} parse completely, "
                     f"{self.extra_with_tail} end in an opaque tail" + (f" ({tails})" if tails else ""))
        base = self.data_base or 0
        lines.append(f"orphan records ({len(self.orphan_records)}): "
                     + (", ".join(f"data+0x{o:x} (0x{base + o:x})" for o in self.orphan_records) or "none"))
        if self.orphan_blocks:
            lines.append(f"orphan extra blocks ({len(self.orphan_blocks)}): "
                         + ", ".join(f"0x{o:x}" for o in self.orphan_blocks))
        if self.trailer_text is not None:
            lines.append(f"trailer: {self.trailer_text!r}")
        for d in self.damaged:
            lines.append(f"DAMAGED {d.structure} 0x{d.start:x}-0x{d.end:x}: {d.reason}")
        for s, e, why in self.unexplained:
            lines.append(f"UNEXPLAINED 0x{s:x}-0x{e:x} ({e - s:,} bytes): {why}")
        for s, e, a, b in self.conflicts:
            lines.append(f"CONFLICT 0x{s:x}-0x{e:x}: {a} / {b}")
        lines.append("ok" if self.ok else "NOT ok")
        return "\n".join(lines)


class _Builder:
    """Collects claims and damage while the file is walked."""

    def __init__(self, data: bytes) -> None:
        self.data = data
        self.claims: list[Claim] = []
        self.damaged: list[Damage] = []
        self.items: dict[str, int] = {}
        self.odd: list[tuple[int, int, str]] = []  # claimed but not as the format says (non-zero padding)

    def claim(self, start: int, end: int, structure: str, owner: str) -> None:
        if end > start:
            self.claims.append(Claim(start, end, structure, owner))

    def count(self, structure: str, n: int = 1) -> None:
        self.items[structure] = self.items.get(structure, 0) + n

    def padding(self, start: int, end: int, structure: str, owner: str) -> None:
        """Claim padding; non-zero bytes in it are reported as unexplained."""
        self.claim(start, end, structure, owner)
        if any(self.data[start:end]):
            self.odd.append((start, end, f"{structure} is not all zero"))


def _walk(start: int, end: int, refs: list[int], parse_at: Callable[[int], Any],
          on_item: Callable[[int, int, Any, bool], None], structure: str, b: _Builder) -> None:
    """Walk a tiled region: parse at ``start``, then where each item ends, up to ``end``.

    ``parse_at(pos)`` returns ``(item, end)`` or raises MotnError. A failure is
    damage up to the next referenced offset, where the walk resumes.
    """
    ref_set = set(refs)
    pos = start
    while pos < end:
        i = bisect.bisect_right(refs, pos)
        next_ref = refs[i] if i < len(refs) else end
        try:
            item, item_end = parse_at(pos)
            if item_end <= pos:
                raise MotnError("structure has no length", offset=pos)
        except MotnError as exc:
            b.damaged.append(Damage(pos, next_ref, structure, exc.reason))
            pos = next_ref
            continue
        if not _safe_on_item(on_item, pos, item_end, item, pos in ref_set, structure, b):
            item_end = next_ref
        pos = item_end if item_end <= next_ref else next_ref
    # Referenced offsets the chain did not reach (inside another item): parse them too,
    # so an inconsistent overlap shows up as a conflict.
    seen_starts = {c.start for c in b.claims} | {d.start for d in b.damaged}
    for ref in refs:
        if ref not in seen_starts and start <= ref < end:
            try:
                item, item_end = parse_at(ref)
            except MotnError as exc:
                b.damaged.append(Damage(ref, ref + 1, structure, exc.reason))
                continue
            _safe_on_item(on_item, ref, item_end, item, True, structure, b)


def _safe_on_item(on_item: Callable[[int, int, Any, bool], None], pos: int, end: int, item: Any,
                  referenced: bool, structure: str, b: _Builder) -> bool:
    """Run ``on_item``; a lazy field that fails to parse there makes the item damaged."""
    n_claims, n_items = len(b.claims), dict(b.items)
    try:
        on_item(pos, end, item, referenced)
        return True
    except Exception as exc:  # noqa: BLE001 - every parser failure becomes MotnError
        del b.claims[n_claims:]
        b.items = n_items
        b.damaged.append(Damage(pos, max(end, pos + 1), structure, str(wrap_kaitai_error(exc))))
        return False


def _parse_extra_block(root: Motn, ofs: int, next_block: int) -> tuple[Any, int]:
    """Parse the extra block at ``ofs``; ``next_block`` is the spec's ``ofs_next_block``
    (the smallest entry ``ofs_extra`` above ``ofs``, or the name table), given by the
    caller: the spec finds it by scanning the whole sequence table, once per block with
    a tail, which is quadratic in a file of many such blocks."""
    io = root._io
    saved = io.pos()
    try:
        io.seek(ofs)
        block = Motn.ExtraBlock.__new__(Motn.ExtraBlock)
        KaitaiStruct.__init__(block, io)
        block._parent, block._root, block.ofs_block = root, root, ofs
        block._m_ofs_next_block = next_block
        block._read()
        return block, block.ofs_end
    except Exception as exc:
        err = wrap_kaitai_error(exc)
        raise MotnError(f"extra block at 0x{ofs:x}: {err}", offset=ofs, field=err.field) from exc
    finally:
        io.seek(saved)


def _extra_region(root: Motn, b: _Builder, report: AuditReport) -> None:
    h = root.header
    start = root.ofs_extra_region
    refs = sorted({e.ofs_extra for e in root.entries})

    def on_block(pos: int, end: int, block: Any, referenced: bool) -> None:
        owner = f"extra block 0x{pos:x}"
        b.count("extra: block headers")
        b.claim(pos, pos + 12, "extra: block headers", owner)
        last = pos + 12
        for command in block.commands:
            last = command.ofs_end
        b.claim(pos + 12, last, "extra: commands", owner)
        b.count("extra: commands", len(block.commands))
        if block.commands[-1].is_event_list:
            events_end = block.events[-1].ofs_end
            b.count("extra: events", len(block.events) - (1 if block.events[-1].is_terminator else 0))
            b.claim(last, events_end, "extra: events", owner)
            last = events_end
        if block.has_tail:
            b.claim(last, end, "extra: opaque tails", owner)
            report.extra_with_tail += 1
            culprit = (f"opcode 0x{block.commands[-1].opcode:02x}" if not block.commands[-1].is_known
                       else f"event type 0x{block.events[-1].event_type:02x}")
            report.tail_types[culprit] = report.tail_types.get(culprit, 0) + 1
        else:
            report.extra_complete += 1
        if not referenced:
            report.orphan_blocks.append(pos)

    def next_block(pos: int) -> int:
        i = bisect.bisect_right(refs, pos)
        return refs[i] if i < len(refs) else h.ofs_name_table

    _walk(start, h.ofs_name_table, refs,
          lambda pos: _parse_extra_block(root, pos, next_block(pos)), on_block, "extra block", b)


def _names(root: Motn, b: _Builder) -> None:
    h = root.header
    n = h.num_entries
    b.claim(h.ofs_name_table, h.ofs_name_table + 4 * n, "name pointers", "name pointer table")
    b.count("name pointers", n)
    data = b.data
    last = h.ofs_name_table + 4 * n
    for i, ptr in enumerate(root.ofs_names):
        nul = data.find(b"\0", ptr, h.ofs_data)
        if ptr >= len(data) or nul < 0:
            b.damaged.append(Damage(min(ptr, len(data)), min(ptr + 1, len(data)), "name",
                                    f"name #{i} at 0x{ptr:x} has no NUL before the data section"))
            continue
        b.claim(ptr, nul + 1, "names", f"name #{i}")
        if not data[ptr:nul].isascii():
            b.odd.append((ptr, nul + 1, f"name #{i} is not ASCII"))
        last = max(last, nul + 1)
    b.count("names", n)
    if last <= h.ofs_data:
        b.padding(last, h.ofs_data, "name padding", "name table")


def _entry_name(entry: Any) -> str | int:
    """The entry's name, or its table index when the name does not read."""
    try:
        return entry.name
    except Exception:  # noqa: BLE001 - a damaged name is reported by _names
        return entry.index


def _data_section(root: Motn, b: _Builder, report: AuditReport, end: int) -> None:
    base = root.header.ofs_data
    refs = sorted({e.ofs_record for e in root.entries})

    names: dict[int, str | int] = {}
    for e in root.entries:
        names.setdefault(e.ofs_record, _entry_name(e))

    # Records that overlap the next referenced one are parsed (and reported as conflicts)
    # until they have cost this many bytes of reading; after that, as in a hostile file
    # of thousands of entries inside one run of overlapping records, they are reported
    # damaged without parsing, so the audit's work stays linear in the file's size.
    budget = [OVERLAP_BUDGET_FACTOR * len(b.data)]

    def parse_at(pos: int) -> tuple[Any, int]:
        i = bisect.bisect_right(refs, pos)
        if i < len(refs):
            try:
                shape_end = checks.check_record(b.data, pos).end
            except MotnError:
                shape_end = pos
            if shape_end > refs[i]:
                budget[0] -= shape_end - pos
                if budget[0] < 0:
                    raise MotnError(f"record at 0x{pos:x} runs to 0x{shape_end:x}, over the record "
                                    f"at 0x{refs[i]:x} (not parsed: overlapping records used up "
                                    f"the audit's reading budget of {OVERLAP_BUDGET_FACTOR} x the "
                                    f"file)", offset=pos, field="record")
        try:
            return parse_record(root, pos)
        except Exception as exc:
            err = wrap_kaitai_error(exc, sequence=names.get(pos))
            where = f"record at 0x{pos:x} (data+0x{pos - base:x})"
            raise MotnError(f"{where}: {err}", offset=pos, field=err.field, sequence=err.sequence) from exc

    def on_record(pos: int, rec_end: int, record: Any, referenced: bool) -> None:
        kind = record.kind.name
        structure = _KIND_STRUCTURE[kind]
        owner = f"record data+0x{pos - base:x}"
        b.count(structure)
        pads = []
        if kind == "keyframed":
            body = record.body
            if getattr(body, "pad_block3", None) is not None:
                pads.append(pos + body.ofs_block3 - 1)
            if getattr(body, "pad_block5", None) is not None:
                pads.append(pos + body.ofs_block5 - 1)
        cursor = pos
        for pad in pads:
            b.claim(cursor, pad, structure, owner)
            b.claim(pad, pad + 1, "alignment bytes", owner)
            b.count("alignment bytes")
            cursor = pad + 1
        b.claim(cursor, rec_end, structure, owner)
        if not referenced:
            report.orphan_records.append(pos - base)

    _walk(base, end, refs, parse_at, on_record, "record", b)
    _entries_in_trailer(refs, names, end, b)


def _entries_in_trailer(refs: list[int], names: dict, end: int, b: _Builder) -> None:
    """An entry pointing at or into the trailer: the walk stops at the trailer, but the
    loader still reads a record there (damaged), so the audit judges it too."""
    for ref in refs:
        if ref >= end:
            b.damaged.append(Damage(ref, min(ref + 4, len(b.data)), "record",
                                    f"entry {names.get(ref)!r} points at 0x{ref:x}, inside the "
                                    f"{len(b.data) - end}-byte trailer at 0x{end:x}"))


def _sweep(size: int, b: _Builder, report: AuditReport) -> None:
    """Total the claims; find unclaimed bytes and inconsistent overlaps."""
    claims = sorted(set(b.claims), key=lambda c: (c.start, c.end))
    by_structure: dict[str, int] = {}
    for c in claims:
        by_structure[c.structure] = by_structure.get(c.structure, 0) + (c.end - c.start)
    gaps: list[tuple[int, int, str]] = []
    pos = 0
    reach_claim: Claim | None = None
    for c in claims:
        if reach_claim is not None and c.start < reach_claim.end:
            overlap_end = min(c.end, reach_claim.end)
            report.conflicts.append((c.start, overlap_end,
                                     f"{reach_claim.structure} ({reach_claim.owner})",
                                     f"{c.structure} ({c.owner})"))
        elif c.start > pos:
            gaps.append((pos, c.start, "no structure claims these bytes"))
        if c.end > pos:
            pos = c.end
            reach_claim = c
    if pos < size:
        gaps.append((pos, size, "no structure claims these bytes"))
    damaged_ranges = [(d.start, d.end, f"damaged {d.structure}: {d.reason}") for d in b.damaged]
    report.unexplained = sorted(_subtract_damage(gaps, b.damaged) + damaged_ranges + b.odd)
    report.by_structure = {name: by_structure[name] for name in STRUCTURES if name in by_structure}


def _subtract_damage(gaps: list[tuple[int, int, str]], damaged: list[Damage]) -> list[tuple[int, int, str]]:
    """Gaps minus the damaged ranges, which are reported with their own reason."""
    out: list[tuple[int, int, str]] = []
    for s, e, why in gaps:
        pieces = [(s, e)]
        for d in damaged:
            pieces = [p for a, z in pieces for p in ((a, min(z, d.start)), (max(a, d.end), z)) if p[0] < p[1]]
        out.extend((a, z, why) for a, z in pieces)
    return out


def audit(data: bytes) -> AuditReport:
    """Attribute every byte of a MOTN file to a structure of motn.ksy.

    Never raises for malformed data: what cannot be parsed is reported as
    damaged or unexplained, and ``ok`` is False.
    """
    data = bytes(data)
    report = AuditReport(size=len(data))
    b = _Builder(data)
    try:
        checks.check_header(data)  # the loader's words for a bad header (`motn list` says the same)
        root = parse(data)
        h = root.header
        n = h.num_entries
        entries = list(root.entries)
        if h.ofs_sequence_table + 8 * n > h.ofs_name_table or h.ofs_name_table + 4 * n > h.ofs_data:
            raise MotnError("the sequence or name table overruns the next region",
                            offset=h.ofs_sequence_table, field="file_header")
        for e in entries:
            if not h.ofs_data <= e.ofs_record < len(data) \
                    or not root.ofs_extra_region <= e.ofs_extra < h.ofs_name_table:
                raise MotnError(f"entry #{e.index} points outside its regions (record 0x{e.ofs_record:x}, "
                                f"extra 0x{e.ofs_extra:x})", offset=h.ofs_sequence_table + 8 * e.index,
                                field="entry")
        list(root.ofs_names)
    except Exception as exc:  # noqa: BLE001 - every parser failure becomes MotnError
        err = exc if isinstance(exc, MotnError) else wrap_kaitai_error(exc)
        report.damaged.append(Damage(0, len(data), "file", str(err)))
        report.unexplained = [(0, len(data), f"damaged file: {err}")]
        return report
    report.data_base = h.ofs_data
    b.claim(0, 0x14, "header", "file header")
    b.padding(0x14, HEADER_SIZE, "header padding", "file header")
    b.claim(h.ofs_sequence_table, h.ofs_sequence_table + ENTRY_SIZE * n, "sequence table",
            "sequence table")
    b.count("sequence table", n)
    _extra_region(root, b, report)
    _names(root, b)
    trailer_start = len(data) - TRAILER_LEN if len(data) >= TRAILER_LEN + h.ofs_data else len(data)
    _data_section(root, b, report, trailer_start)
    if trailer_start < len(data):
        stamp = data[trailer_start:]
        text, _, rest = stamp.partition(b"\0")
        b.claim(trailer_start, len(data), "trailer", "build stamp")
        b.count("trailer")
        report.trailer_text = text.decode("ascii", "replace")
        if any(rest):
            b.odd.append((trailer_start, len(data), "trailer has non-zero bytes after its text"))
    report.items = dict(b.items)
    report.damaged = list(b.damaged)
    _sweep(len(data), b, report)
    return report

