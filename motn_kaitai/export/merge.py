"""``motn pack PART --into ORIGINAL``: a dump's sequences patched into a file's bytes.

``MotnFile.merge`` (:func:`motn_kaitai.merge.merge`) puts the part's sequences into
the loaded original; this module makes the bytes. Where every changed record and extra
block is as long as before, they are written over the old ones and every other byte of
the original stays as it is (so even table details no model field holds are kept);
otherwise the writer lays the file out anew, every pointer updated and every other record
written as its loaded bytes. :class:`IntoResult` says what changed (docs/DUMP-JSON.md,
"Patching a file").
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import MotnError
from ..merge import MergeChange, MergeReport
from ..model import MotnFile
from ..records import Record
from .pack import read_dump

__all__ = ["IntoResult", "pack_into", "patch"]


@dataclass
class IntoResult:
    """The patched bytes and what changed."""

    data: bytes
    report: MergeReport
    in_place: bool
    original_size: int
    differing: int  # bytes that differ from the original (when the size is the same)
    sizes: dict[str, tuple[int, int]] = field(default_factory=dict)  # name -> record bytes before, after
    warnings: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def lines(self) -> list[str]:
        """What changed, in words: one line per sequence, the aliases an edit reaches."""
        out = []
        for c in self.report.changes:
            line = str(c)
            if c.name in self.sizes and c.record_changed:
                before, after = self.sizes[c.name]
                line += (f" ({after:,} bytes, as before)" if before == after
                         else f" ({before:,} -> {after:,} bytes)")
            out.append(line)
            note = c.alias_note()
            if note:
                out.append(note)
            elif c.unaliased:
                out.append(f"{c.name} now has its own copy of the record; "
                           f"{', '.join(c.aliases)} keep{'s' if len(c.aliases) == 1 else ''} the old one")
        return out

    def summary(self, original_name: str) -> str:
        changed = self.report.changed
        if not changed:
            return f"identical to {original_name}: the part changes nothing"
        records = sum(c.record_changed or c.added for c in changed)
        head = (f"{len(changed)} sequence{'s' if len(changed) != 1 else ''} replaced or added, "
                f"{records} record{'s' if records != 1 else ''} changed")
        if self.in_place:
            return f"{head}; in place: {self.differing:,} bytes differ from {original_name}"
        delta = len(self.data) - self.original_size
        return (f"{head}; laid out anew ({abs(delta):,} bytes {'longer' if delta >= 0 else 'shorter'}"
                f" than {original_name}, every other record and extra block as it was)")


def pack_into(text: str | bytes, original: bytes, *, add: bool = False, unalias: bool = False,
              strict: bool = False, lenient: bool = False) -> IntoResult:
    """Patch the sequences of the dump ``text`` into the MOTN bytes ``original``.
    DumpError for a bad dump, MotnError for a bad original, ValueError for a name the
    original lacks (unless ``add``); nothing is made then."""
    from ..loader import load
    part, opts = read_dump(text, strict=strict, lenient=lenient)
    target = load(original)
    result = patch(target, original, part, add=add, unalias=unalias)
    result.warnings, result.notes = opts.warnings, opts.notes
    return result


def patch(target: MotnFile, original: bytes, part: MotnFile, *, add: bool = False,
          unalias: bool = False) -> IntoResult:
    """Merge ``part`` into ``target`` (loaded from ``original``) and make the bytes."""
    from ..writer import encode_record, to_bytes
    report = target.merge(part, add=add, unalias=unalias)
    sizes: dict[str, tuple[int, int]] = {}
    encoded: dict[int, bytes] = {}
    for c in report.changes:
        if c.record_changed and c.new_record is not None and c.old_record is not None:
            new = encoded.setdefault(id(c.new_record), encode_record(c.new_record, sequence=c.name,
                                                                      strict=False))
            sizes[c.name] = (len(c.old_record.original or b""), len(new))
    if not report.changed:
        return IntoResult(bytes(original), report, True, len(original), 0, sizes)
    data = _in_place(original, report, encoded)
    in_place = data is not None
    if data is None:
        data = to_bytes(target, strict=False)
    differing = 0
    if len(data) == len(original):
        differing = int(np.count_nonzero(np.frombuffer(data, np.uint8)
                                         != np.frombuffer(original, np.uint8)))
    return IntoResult(data, report, in_place and len(data) == len(original), len(original),
                      differing, sizes)


def _in_place(original: bytes, report: MergeReport, encoded: dict[int, bytes]) -> bytes | None:
    """The original with each changed record and extra block written over the old one, when
    each is as long as before and nothing was added or given its own copy; else None."""
    out = bytearray(original)
    for c in report.changed:
        if c.added or c.unaliased:
            return None
        if c.record_changed and not _over(out, c.old_record, encoded.get(id(c.new_record))):
            return None
        if c.extra_changed and not _over_extra(out, c):
            return None
    return bytes(out)


def _over(out: bytearray, old: Record | None, new: bytes | None) -> bool:
    span = old.loaded_span if old is not None else None
    if span is None or new is None or span[1] - span[0] != len(new):
        return False
    out[span[0]:span[1]] = new
    return True


def _over_extra(out: bytearray, c: MergeChange) -> bool:
    if c.old_extra is None or c.extra_ofs is None or c.new_extra is None \
            or len(c.old_extra) != len(c.new_extra):
        return False
    if bytes(out[c.extra_ofs:c.extra_ofs + len(c.old_extra)]) != c.old_extra:
        raise MotnError("the loaded extra block is not where the file says")  # cannot happen
    out[c.extra_ofs:c.extra_ofs + len(c.new_extra)] = c.new_extra
    return True
