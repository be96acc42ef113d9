"""Work grows with the file, not with what it claims: hostile files from hostile.py.

No timings are asserted; the tests count the work (record checks, table scans) or
bound the memory with tracemalloc. tools/fuzz --resources prints time and peak RSS
of every command on each case (figures in docs/FUZZING.md).
"""
from __future__ import annotations

import pytest

import motn_kaitai
from motn_kaitai import MotnError, checks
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


def test_audit_of_an_overlapping_run_reads_a_bounded_number_of_bytes(monkeypatch):
    # The same file made audit parse every overlapping 1.1 MB record in full (a minute+).
    from motn_kaitai import audit as audit_mod
    data = hostile.overlapping_sampled_run()
    parsed = 0
    real = audit_mod.parse_record

    def counting(root, pos):
        nonlocal parsed
        rec, end = real(root, pos)
        parsed += end - pos
        return rec, end

    monkeypatch.setattr(audit_mod, "parse_record", counting)
    report = audit(data)
    assert not report.ok
    assert parsed <= (audit_mod.OVERLAP_BUDGET_FACTOR + 1) * len(data)
    assert any("reading budget" in d.reason for d in report.damaged)


def _cli(argv, tmp_path, capsys):
    from motn_kaitai import cli
    rc = cli.main(argv)
    err = capsys.readouterr().err
    return rc, err


def test_dumping_thousands_of_aliases_of_a_heavy_record_is_refused_up_front(tmp_path, capsys):
    # Issue 15 point 1: 4,094 entries on one heavy record: dump reached 8 GB (JSON) or ran
    # past 300 s (CSV, --dashgl). Refused, naming the limit, before any output. The JSON
    # (layout 2) writes the record once, so it is bounded by what it writes and is not
    # refused (issue 26 point 11: test_hostile_json.py).
    from motn_kaitai import limits
    path = tmp_path / "aliases.motn"
    path.write_bytes(hostile.aliased_heavy_record())
    assert path.stat().st_size < 2 << 20
    for extra in (["--format", "csv"], ["--dashgl"]):
        out = tmp_path / "out"
        rc, err = _cli(["dump", str(path), "-o", str(out)] + extra, tmp_path, capsys)
        assert rc == 2 and "MAX_EXPORT_KEYS" in err and f"{limits.MAX_EXPORT_KEYS:,}" in err
        assert not out.exists()
    # One of them is fine.
    rc, err = _cli(["dump", str(path), "A7", "--format", "csv", "-o", str(tmp_path / "one.csv")],
                   tmp_path, capsys)
    assert rc == 0 and (tmp_path / "one.csv").read_text().count("\n") == 1 + 36 * 602


def test_a_prop_record_that_expands_to_millions_of_values_is_refused(tmp_path, capsys):
    # Issue 15 point 2: 100 constant nodes x (0x7fff + 1) frames from a 3,308-byte file.
    path = tmp_path / "prop.motn"
    path.write_bytes(hostile.wide_prop_record())
    assert path.stat().st_size == 3308
    rc, err = _cli(["dump", str(path), "-o", str(tmp_path / "p.json")], tmp_path, capsys)
    # Each node is now also 9 per-frame tracks (pos/rot/scale x/y/z), so the key limit is met first.
    frames, nodes = 0x7FFF + 1, 100
    assert rc == 2 and not (tmp_path / "p.json").exists()
    assert ("MAX_EXPORT_KEYS" in err and f"{nodes * 9 * frames:,}" in err) or \
        ("MAX_EXPORT_VALUES" in err and f"{nodes * 6 * frames:,}" in err)


def test_sample_and_plot_refuse_what_the_frame_count_claims(tmp_path, capsys):
    # Issue 15 point 5: 254 tracks x 32,767 frames in 1.7 KB: sample printed 241.6 MB.
    path = tmp_path / "long.motn"
    path.write_bytes(hostile.many_long_tracks())
    rc, err = _cli(["sample", str(path), "LONG", "-o", str(tmp_path / "s.txt")], tmp_path, capsys)
    assert rc == 2 and "MAX_PRINTED_VALUES" in err and "8,322,818" in err
    rc, err = _cli(["sample", str(path), "LONG", "--bone", "0", "-o", str(tmp_path / "s.txt")],
                   tmp_path, capsys)
    assert rc == 0 and len((tmp_path / "s.txt").read_text().splitlines()) > 32767
    rc, err = _cli(["plot", str(path), "LONG", "-o", str(tmp_path / "p.png")], tmp_path, capsys)
    assert rc == 2 and "MAX_PLOT_PANELS" in err and "--bone" in err


def test_plot_titles_and_curves_stay_small():
    # A 1 MiB name made plot take 76.5 s; 32,767 frames are drawn at every n-th frame.
    from motn_kaitai import limits
    name = limits.short_name("N" * (1 << 20))
    assert len(name) == limits.MAX_TITLE_NAME and name.endswith("...")
    assert limits.short_name("A\x1b[31mB") == "A\\x1b[31mB"


def test_non_finite_values_are_json_null_and_one_warning(tmp_path, capsys):
    # Issue 15 point 10: NaN/inf in a sampled root position made dump print "internal
    # error"; NaN keys made sample print numpy's warnings.
    import json
    path = tmp_path / "nan.motn"
    path.write_bytes(hostile.non_finite_values())
    out = tmp_path / "d.json"
    rc, err = _cli(["dump", str(path), "-o", str(out)], tmp_path, capsys)
    assert rc == 0, err
    doc = json.loads(out.read_text())

    def found(obj, key):  # every value under ``key``, wherever the layout puts it
        if isinstance(obj, dict):
            for k, v in obj.items():
                yield from ([v] if k == key else []) + list(found(v, key))
        elif isinstance(obj, list):
            for v in obj:
                yield from found(v, key)

    # The sampled record's root position is its bone-0 "pos" per-frame tracks.
    root_pos = [k["value"] for tracks in found(doc, "frame_tracks") for t in tracks
                if t["bone_id"] == 0 and t["channel"] == "pos" for k in t["keyframes"][:1]]
    assert root_pos == [None, None, None]
    assert None in list(found(doc, "value"))
    rc, err = _cli(["sample", str(path), "K", "-o", str(tmp_path / "k.txt")], tmp_path, capsys)
    assert rc == 0 and err.count("\n") == 1 and "not finite" in err
    from motn_kaitai.export import finite, to_json
    assert to_json({"x": [float("nan"), {"y": float("inf")}, 1.5]}) == '{"x":[null,{"y":null},1.5]}\n'
    assert finite((1.0, float("-inf"))) == [1.0, None]


def test_prop_tracks_of_a_hostile_frame_count_cost_no_memory_per_frame():
    # 900 per-frame tracks x 32,768 samples from 3,308 bytes: constants are broadcasts and
    # the tracks share their frame arrays (535 MiB before), so making them is cheap.
    import tracemalloc
    seq = motn_kaitai.load(hostile.wide_prop_record()).sequences[0]
    tracemalloc.start()
    try:
        tracks = seq.tracks
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert len(tracks) == 900 and len(tracks[0].frames) == 0x7FFF + 1
    assert peak < 16 * 2**20, f"{peak / 2**20:.1f} MiB"
    assert all(t.constant for t in tracks)
    assert not tracks[0].words.flags.writeable and not tracks[0].frames.flags.writeable


def test_overlapping_keyframed_headers_are_loaded_without_reading_every_claimed_block():
    # A record whose block 5 starts past the next record runs into it whatever its block 4
    # says, so load does not read it: memory is bounded by the file, not entries x 64 KB.
    import tracemalloc
    data = hostile.overlapping_long_block4()
    assert len(data) < 2 << 20
    tracemalloc.start()
    try:
        f = motn_kaitai.load(data)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 32 * 2**20, f"{peak / 2**20:.1f} MiB"
    assert len(f) == hostile.MAX_ENTRIES
    with pytest.raises(MotnError) as err:
        f[0].tracks  # runs past the next record: its decode error, when touched
    assert err.value.field and err.value.offset is not None
