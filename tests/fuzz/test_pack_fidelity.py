"""dump -> pack is byte-identical for damaged files the loader accepts: each small seed file
mutated by the fuzz mutators (fixed seed), then loaded, dumped and packed back."""
from __future__ import annotations

import random

import mutators
import seeds

from motn_kaitai import MotnError, export, load
from motn_kaitai.export import pack

#: Mutated files per seed file (each a load, a dump and a pack of a few KB).
CASES = 15


def test_dump_pack_of_damaged_files_is_byte_identical():
    rng = random.Random(1313)
    checked = damaged = 0
    for label, data in seeds.small_files()[:2]:
        fm = mutators.FileMap.of(data)
        for _ in range(CASES):
            m = mutators.MUTATORS[rng.choice(sorted(mutators.MUTATORS))](fm, rng)
            try:
                model = load(m.data)
            except MotnError:
                continue  # the loader refuses it: nothing to dump
            doc = export.dump_dict(model, source=export.Source(label, m.data))
            assert pack.pack_dict(doc) == m.data, f"{label}: {m.description}"
            checked += 1
            damaged += bool(export.damaged(doc)) or "original" in doc["file"]
    assert checked >= CASES and damaged >= CASES // 3, (checked, damaged)
