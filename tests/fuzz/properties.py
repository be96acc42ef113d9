"""The fuzz properties, as a function both the tests and tools/fuzz run on each case."""
from __future__ import annotations

from functools import cache

import harness
import mutators
import seeds


@cache
def file_map(label: str) -> mutators.FileMap:
    """The FileMap of a base: a small file's label, or ``"real"``."""
    data = seeds.real_file() if label == "real" else dict(seeds.small_files())[label]
    return mutators.FileMap.of(data)


_REFERENCE: dict[tuple[str, int], tuple] = {}


def reference(label: str, indices: list[int]) -> dict[int, tuple]:
    """Decoded content of the intact base's entries (cached per entry)."""
    missing = [i for i in indices if (label, i) not in _REFERENCE]
    if missing:
        out = harness.exercise(file_map(label).data, missing)
        if not (out.ok and out.loaded and not out.damaged):
            raise AssertionError(f"intact base {label} does not decode: {out.signature} "
                                 f"{out.load_error} {out.damaged}")
        for i, digest in out.digests.items():
            _REFERENCE[(label, i)] = digest
    return {i: _REFERENCE[(label, i)] for i in indices}


def reached_entries(fm: mutators.FileMap, m: mutators.Mutation) -> set[int]:
    """Entries whose table slot, name or record bytes the mutation changed."""
    reached = set(m.entries)
    for r in m.records:
        reached.update(fm.entries_of(r))
    return reached


def witnesses(fm: mutators.FileMap, m: mutators.Mutation, reached: set[int]) -> set[int]:
    """Untouched entries most at risk: those using the records just before and after
    each damaged record, and the records entries were pointed at."""
    starts = fm.record_starts
    near: set[int] = set()
    touched = set(m.records) | {fm.entry_records[i] for i in reached}
    for r in touched:
        k = starts.index(r) if r in starts else -1
        for j in (k - 1, k + 1):
            if 0 <= j < len(starts):
                near.update(fm.entries_of(starts[j])[:1])
    return near - reached


def check(label: str, m: mutators.Mutation, *, differential: bool = False,
          **exercise_args) -> tuple[harness.Outcome, list[str]]:
    """Run the case; return its outcome and the properties it broke, as
    signature-like strings (empty when all hold):

    - ``escape: <Type at file:function:line>``: something other than MotnError;
    - ``local damage stopped the load: <field>``;
    - ``untouched entry broke: <field>`` / ``untouched entry changed``;
    - ``error names no sequence: <field>``;
    - ``rebuild not byte-identical`` / ``rebuild refused a loaded file``;
    - ``audit says ok but a sequence is damaged`` (small files);
    - with ``differential``, ``parsers disagree: ...`` (see :func:`disagreement`) when
      load(parser="kaitai") on the same entries differs from the numpy path.
    """
    fm = file_map(label)
    reached = reached_entries(fm, m)
    wanted = sorted(reached | witnesses(fm, m, reached))
    out = harness.exercise(m.data, wanted, **exercise_args)
    if not out.ok:
        return out, [f"escape: {out.signature}"]
    broken = []
    if differential:
        other = harness.exercise(m.data, wanted, parser="kaitai", **exercise_args)
        broken += disagreement(out, other)
    if out.loaded and out.damaged and label != "real":
        # audit must judge every entry: a damaged sequence means a damaged file
        from motn_kaitai.audit import audit
        if audit(m.data).ok:
            broken.append("audit says ok but a sequence is damaged")
    if m.local and not out.loaded:
        broken.append(f"local damage stopped the load: {out.load_error.field}")
    if out.loaded:
        if not m.structural:
            untouched = [i for i in out.digests.keys() | out.damaged.keys() if i not in reached]
            ref = reference(label, untouched)
            for i in untouched:
                if i in out.damaged:
                    broken.append(f"untouched entry broke: {out.damaged[i].field}")
                elif out.digests[i] != ref[i]:
                    broken.append("untouched entry changed")
        for err in out.damaged.values():
            if err.sequence is None:
                broken.append(f"error names no sequence: {err.field}")
        if out.rebuild_difference is not None:
            broken.append("rebuild not byte-identical" if not out.rebuild_difference.startswith(
                "refused") else "rebuild refused a loaded file")
    return out, sorted(set(broken))


def disagreement(a: harness.Outcome, b: harness.Outcome) -> list[str]:
    """How two parsers' outcomes on one input differ (empty when they agree): accept or
    reject, names, which entries are damaged, decoded content, rebuilt bytes."""
    if not a.ok or not b.ok:
        return [f"escape: {(a if not a.ok else b).signature}"]
    if a.loaded != b.loaded:
        return [f"parsers disagree: accept/reject ({a.load_error or b.load_error})"]
    out = []
    if a.names != b.names:
        out.append("parsers disagree: names")
    if a.damaged.keys() != b.damaged.keys():
        out.append("parsers disagree: damaged entries")
    if any(a.digests[i] != b.digests[i] for i in a.digests.keys() & b.digests.keys()):
        out.append("parsers disagree: decoded content")
    if a.rebuild_difference != b.rebuild_difference:
        out.append("parsers disagree: rebuilt bytes")
    out += [f"error names no sequence: {e.field}" for e in b.damaged.values() if e.sequence is None]
    return out


def differential(label: str, m: mutators.Mutation, **exercise_args) -> tuple[harness.Outcome, list[str]]:
    """Run the case through load() with the numpy path and with parser="kaitai"; return
    the numpy outcome and the disagreements."""
    fm = file_map(label)
    reached = reached_entries(fm, m)
    wanted = sorted(reached | witnesses(fm, m, reached))
    a = harness.exercise(m.data, wanted, **exercise_args)
    b = harness.exercise(m.data, wanted, parser="kaitai", **exercise_args)
    return a, disagreement(a, b)


def explain(m: mutators.Mutation, out: harness.Outcome, broken: list[str]) -> str:
    """A readable account of a failing case."""
    lines = [m.description] + broken
    if out.escape is not None:
        lines.append(repr(out.escape))
    if out.load_error is not None:
        lines.append(f"load error: {out.load_error}")
    if out.rebuild_difference is not None:
        lines.append(f"rebuild: {out.rebuild_difference}")
    lines += [f"entry {i}: {e}" for i, e in sorted(out.damaged.items())]
    return "\n".join(lines)
