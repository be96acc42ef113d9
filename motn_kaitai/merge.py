"""Patching sequences into a file: :meth:`motn_kaitai.MotnFile.merge` (``motn pack --into``).

The sequences of a *part* (a dump of a few sequences, another file) replace their
namesakes in a loaded file: record and extra data. An edit to a record that other
entries share reaches them too (the record is one object), which the report says;
``unalias`` gives the replaced entry its own copy instead. A name the file lacks is
refused unless ``add``. The file keeps every other record and block as they are, so
``to_bytes`` writes them back byte for byte (docs/DUMP-JSON.md, "Patching a file").
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from .records import Record

if TYPE_CHECKING:
    from .model import MotnFile, Sequence

__all__ = ["MergeChange", "MergeReport", "merge", "same_record"]


@dataclass
class MergeChange:
    """What merging did to one sequence of the part."""

    name: str
    added: bool = False
    record_changed: bool = False
    extra_changed: bool = False
    #: the other entries that share the record (they change too, unless ``unaliased``)
    aliases: list[str] = field(default_factory=list)
    unaliased: bool = False
    #: the record before and after (None for an added sequence)
    old_record: Record | None = None
    new_record: Record | None = None
    #: the extra block before and after, and where the old one was in the loaded file
    old_extra: bytes | None = None
    new_extra: bytes | None = None
    extra_ofs: int | None = None

    def __str__(self) -> str:
        if self.added:
            return f"added {self.name}"
        what = []
        if self.record_changed:
            what.append("record changed" + (" (now its own copy)" if self.unaliased else ""))
        if self.extra_changed:
            what.append("extra data changed")
        return f"replaced {self.name}: " + (", ".join(what) if what else "identical, nothing changed")

    def alias_note(self) -> str | None:
        """The sentence about the aliases an edit reaches, or None."""
        if not (self.record_changed and self.aliases) or self.unaliased:
            return None
        n = len(self.aliases) + 1
        count = {2: "both", 3: "all three", 4: "all four"}.get(n, f"all {n}")
        names = ", ".join(self.aliases[:6]) + (f" and {len(self.aliases) - 6} more"
                                                if len(self.aliases) > 6 else "")
        return (f"{self.name}'s record is shared with {names}: {count} change "
                f"(--unalias gives {self.name} its own copy)")


@dataclass
class MergeReport:
    """The changes :func:`merge` made, one per sequence of the part."""

    changes: list[MergeChange]

    @property
    def changed(self) -> list[MergeChange]:
        return [c for c in self.changes if c.added or c.record_changed or c.extra_changed]

    def __str__(self) -> str:
        lines = []
        for c in self.changes:
            lines.append(str(c))
            note = c.alias_note()
            if note:
                lines.append(note)
        return "\n".join(lines)


def same_record(a: Record, b: Record) -> bool:
    """Whether two records say the same bytes: kind, frame word, rig word, and the same keys
    (keyframed) or the same bytes (the other kinds, damaged records, records kept as raw)."""
    if (a.kind, a.frame_count, a.rig_info) != (b.kind, b.frame_count, b.rig_info):
        return False
    if _keyed(a) and _keyed(b):
        if bool(a.wide_key_counts) != bool(b.wide_key_counts):
            return False
        ta, tb = a.key_table, b.key_table
        return all(np.array_equal(getattr(ta, n), getattr(tb, n))
                   for n in ("bone", "slot", "key_offsets", "frames", "flags", "words"))
    ba, bb = _written_as(a), _written_as(b)
    return ba is not None and ba == bb


def _keyed(r: Record) -> bool:
    """Whether a record is laid out from its keys (not written from raw bytes)."""
    return r.kind == "keyframed" and r.error is None


def _written_as(r: Record) -> bytes | None:
    """The bytes a record is written as, where they are known without laying it out: its raw
    bytes, or a loaded record's own bytes while unedited."""
    if not _keyed(r) and r.raw is not None:
        return bytes(r.raw)
    original = r.unchanged_original()
    return bytes(original) if original is not None else None


def merge(target: MotnFile, part: MotnFile, *, add: bool = False, unalias: bool = False
          ) -> MergeReport:
    """Put the sequences of ``part`` into ``target`` by name (see the module's docstring).
    ValueError, before anything changes, for a name ``target`` lacks (unless ``add``)."""
    by_name: dict[str, Sequence] = {}
    for s in target.sequences:
        by_name.setdefault(s.name, s)
    missing = [s.name for s in part.sequences if s.name not in by_name]
    if missing and not add:
        more = f" (and {len(missing) - 1} more)" if len(missing) > 1 else ""
        raise ValueError(f"sequence {missing[0]!r}{more} is not in the file; add=True (motn pack "
                         f"--add) appends it")
    mapped: dict[int, Record] = {}  # the part's records, one new record each (sharing kept)
    changes = []
    for ps in part.sequences:
        if ps.name not in by_name:
            rec = mapped.setdefault(id(ps.record), ps.record)
            target.add_sequence(ps.name, rec, extra=bytes(ps.extra))
            changes.append(MergeChange(ps.name, added=True, new_record=rec))
            continue
        seq = by_name[ps.name]
        change = MergeChange(ps.name, aliases=[a.name for a in target.aliases(seq)],
                             old_record=seq.record)
        if not same_record(seq.record, ps.record):
            change.record_changed = True
            new = mapped.setdefault(id(ps.record), ps.record)
            if unalias and change.aliases:
                target.repoint(seq, new)
                change.unaliased = True
            elif seq.record is not new:
                target.replace_record(seq, new)
            change.new_record = new
        if bytes(seq.extra) != bytes(ps.extra):
            change.extra_changed = True
            change.old_extra, change.new_extra = bytes(seq.extra), bytes(ps.extra)
            change.extra_ofs = seq.extra_ofs
            _replace_extra(target, seq, bytes(ps.extra), alone=unalias)
        changes.append(change)
    return MergeReport(changes)


def _replace_extra(target: MotnFile, seq: Sequence, block: bytes, *, alone: bool) -> None:
    """Give ``seq`` the extra block ``block``: in place of its block in ``extra_blocks`` (so
    every entry sharing it sees it), or (``alone``, when shared) as a block of its own."""
    old = seq.extra
    users = [s for s in target.sequences if s.extra is old]
    at = next((i for i, b in enumerate(target.extra_blocks) if b is old), None)
    if at is None or (alone and len(users) > 1):
        target.extra_blocks.append(block)
        object.__setattr__(seq, "extra", block)
        return
    target.extra_blocks[at] = block
    for s in users:
        object.__setattr__(s, "extra", block)
