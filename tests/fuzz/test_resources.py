"""Work grows with the file, not with what it claims: hostile files from hostile.py.

No timings are asserted; the tests count the work (record checks, table scans) or
bound the memory with tracemalloc. tools/fuzz --resources prints time and peak RSS
of every command on each case (figures in docs/FUZZING.md).
"""
from __future__ import annotations

import motn_kaitai
from motn_kaitai import checks
from motn_kaitai.audit import audit

import hostile


def test_overlapping_run_checks_each_start_a_bounded_number_of_times(monkeypatch):
    # Issue 15 point 3: check_record_spans judged coherence for both records of every
    # overlapping pair (2 million record checks at 256 entries; load took 861 s at 4,094).
    data = hostile.overlapping_sampled_run()
    assert len(data) < 2 << 20
    calls = 0
    real = checks.check_record

    def counting(*args, **kwargs):
        nonlocal calls
        calls += 1
        return real(*args, **kwargs)

    monkeypatch.setattr(checks, "check_record", counting)
    f = motn_kaitai.load(data)
    starts = hostile.MAX_ENTRIES
    assert calls <= (checks.MAX_CHAIN + 1) * starts
    assert len(f) == starts
    # Few of the overlapping sampled records are provably sound (a chain that reaches the
    # data's end); an entry pointing inside one of those is the damaged one.
    sound = [s for s in f.sequences if s.record.error is None]
    assert 0 < len(sound) < starts // 2
    for s in sound:
        inner = [t for t in f.sequences if s.record.data_ofs < t.record.data_ofs < s.record.data_ofs + 1_120_014]
        assert inner and all("middle" in t.record.error.reason for t in inner)


def test_tailed_extra_blocks_are_audited_without_a_table_scan_per_block(monkeypatch):
    # Issue 15 point 4: the spec finds a tail's end by scanning the whole sequence table;
    # audit gives each block its next block from one sorted list (21.6 s before).
    data = hostile.tailed_extra_blocks()
    scans = 0
    real = motn_kaitai.spec.Motn.NextBlockScan.__init__

    def counting(self, *args, **kwargs):
        nonlocal scans
        scans += 1
        real(self, *args, **kwargs)

    monkeypatch.setattr(motn_kaitai.spec.Motn.NextBlockScan, "__init__", counting)
    report = audit(data)
    assert scans == 0
    assert report.ok and report.extra_with_tail == hostile.MAX_ENTRIES
    assert report.tail_types == {"opcode 0x1d": hostile.MAX_ENTRIES}
    # The blocks end where the spec says (its own scan, on a few entries).
    root = motn_kaitai.spec.parse(data)
    for i in (0, 1, hostile.MAX_ENTRIES - 1):
        block = root.entries[i].extra
        assert block.ofs_end == block.ofs_block + 16
