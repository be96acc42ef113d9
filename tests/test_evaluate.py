"""Curve evaluation (evaluate.py, Sequence.sample) on struct-built records and the real file."""
from __future__ import annotations

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai import evaluate

from motn_struct import keyframed_record, motn_file

H = {0.0: 0x0000, 0.5: 0x3800, 1.0: 0x3C00, 2.0: 0x4000, -1.0: 0xBC00, 0.25: 0x3400, 3.0: 0x4200,
     -0.5: 0xB800, 1.5: 0x3E00}


def _hermite_ref(t, f0, f1, v0, v1, m0, m1):
    """Scalar reference: cubic Hermite with slopes per second at 30 fps."""
    d = f1 - f0
    u = (t - f0) / d
    return ((2 * u**3 - 3 * u**2 + 1) * v0 + (u**3 - 2 * u**2 + u) * m0 * d / 30
            + (-2 * u**3 + 3 * u**2) * v1 + (u**3 - u**2) * m1 * d / 30)


def _one(frame_count, tracks, bones=((0, 0x1C0),)):
    data = motn_file([("S", 0)], [keyframed_record(frame_count, list(bones), tracks)])
    return motn_kaitai.load(data)["S"]


def test_hermite_segments_steps_and_hold():
    # pos x: keys at 0 (code 3: in 1, out 2, v 0), 6 (code 2: slope -1, v 3), 6 again (step to
    # code 1: v 1), last at 11 (code 1: v 0.5).
    px = ([6, 6], [3, 2, 1, 1], [[H[1.0], H[2.0], H[0.0]], [H[-1.0], H[3.0]], [H[1.0]], [H[0.5]]])
    flat = ([], [1, 1], [[H[0.25]], [H[0.25]]])
    seq = _one(12, [px, flat, flat])
    x = seq.sample()
    assert x.shape == (3, 12)
    expect = [_hermite_ref(t, 0, 6, 0.0, 3.0, 2.0, -1.0) for t in range(6)]
    expect += [1.0] + [_hermite_ref(t, 6, 11, 1.0, 0.5, 0.0, 0.0) for t in range(7, 11)] + [0.5]
    assert np.allclose(x[0], expect, rtol=0, atol=1e-12)
    assert x[0, 6] == 1.0                  # the later key of a repeated frame wins (a step)
    assert np.all(x[1] == 0.25)            # two equal flat keys: constant
    lin = evaluate.sample_record(seq.record, method="linear")
    assert np.allclose(lin[0, :6], np.linspace(0, 3, 7)[:6])


def test_passes_exactly_through_stored_values_and_units():
    rot = ([3, 7], [2, 3, 2, 1], [[H[0.5], H[0.25]], [H[1.0], H[-1.0], H[0.5]], [H[0.0], H[-0.5]],
                                  [H[0.25]]])
    seq = _one(10, [rot, rot, rot], bones=((1, 0x38),))
    x = seq.sample()
    tr = seq.tracks[0]
    assert x[0, tr.frames].tolist() == tr.values.tolist()
    assert np.allclose(seq.sample(unit="deg"), np.degrees(x), rtol=1e-15)
    assert np.allclose(seq.sample(unit="rev"), x / (2 * np.pi), rtol=1e-15)
    with pytest.raises(ValueError):
        seq.sample(unit="grad")


def test_slopes_are_per_second_at_30_fps():
    # Slope = dv/dt per second = 3 * 30 / 9 = 10 at both keys: the Hermite curve is the line.
    line = ([], [2, 2], [[0x4900, H[0.0]], [0x4900, H[3.0]]])
    x = _one(10, [line, line, line]).sample()
    assert np.allclose(x[0], np.linspace(0.0, 3.0, 10), rtol=0, atol=1e-12)


def test_code0_rules():
    # Keys: code 0, code 1 (v 2) at frame 4, code 0 at the end (frame 9).
    tr = ([4], [0, 1, 0], [[], [H[2.0]], []])
    none = ([], [0, 0], [[], []])
    seq = _one(10, [tr, none, none])
    zero = seq.sample()
    skip = seq.sample(code0="skip")
    # "zero": code-0 keys are value 0 with flat tangents.
    assert zero[0, 0] == 0.0 and zero[0, 4] == 2.0 and zero[0, 9] == 0.0
    assert np.allclose(zero[0, :5], [_hermite_ref(t, 0, 4, 0, 2, 0, 0) for t in range(5)])
    # "skip": code-0 keys are ignored; the curve holds the valued key on both sides.
    assert np.all(skip[0] == 2.0)
    assert np.all(zero[1:] == 0) and np.all(skip[1:] == 0)
    with pytest.raises(ValueError):
        seq.sample(code0="hold")


def test_edited_tracks_are_evaluated_as_edited():
    flat = ([], [1, 1], [[H[0.25]], [H[0.25]]])
    seq = _one(5, [flat, flat, flat])
    assert seq.sample()[0, 2] == 0.25
    seq.tracks[0].words = np.array([H[1.0], H[1.0]], dtype=np.uint16)
    assert seq.sample()[0, 2] == 1.0


def test_real_file_samples_pass_through_every_stored_value(real_bytes):
    """Every record: at each key's frame (the last key of a repeated frame) the curve is the value."""
    f = motn_kaitai.load(real_bytes)
    checked = 0
    for rec in f.records:
        if rec.kind != "keyframed":
            continue
        x = evaluate.sample_record(rec)
        table = evaluate.record_table(rec)
        values = table.values()
        track = np.repeat(np.arange(table.n_tracks), np.diff(table.key_offsets))
        later = np.ones(len(values), dtype=bool)
        same = (track[1:] == track[:-1]) & (table.frames[1:] == table.frames[:-1])
        later[:-1] = ~same
        assert np.array_equal(x[track[later], table.frames[later]], values[later])
        checked += 1
    assert checked == 1300


def test_real_loops_close_and_hermite_is_smoother_than_linear(real_bytes):
    """*_LP sequences: the last frame matches the first; the Hermite curve's velocity matches
    across the seam better than linear interpolation's."""
    f = motn_kaitai.load(real_bytes)
    loops = [s for s in f.sequences if s.name.endswith("_LP") and s.kind == "keyframed"]
    assert len(loops) == 82
    wrap = lambda d: np.abs((d + np.pi) % (2 * np.pi) - np.pi)
    closed = 0
    seam = {"hermite": [], "linear": []}
    for s in loops:
        rot = np.array([t.channel == "rot" for t in s.tracks])
        for method in seam:
            x = evaluate.sample_record(s.record, method=method)[rot]
            moving = np.ptp(x, axis=1) > 1e-9
            seam[method].append(wrap((x[moving, 1] - x[moving, 0]) - (x[moving, -1] - x[moving, -2])))
        closed += np.degrees(wrap(x[:, -1] - x[:, 0]).max()) < 1.0
    assert closed / len(loops) > 0.8
    herm, lin = np.concatenate(seam["hermite"]), np.concatenate(seam["linear"])
    assert herm.mean() < lin.mean()


def test_semantics_doc_quotes_current_evidence_output(real_path):
    """docs/SEMANTICS.md quotes tools/evidence verbatim; rerun it and compare."""
    import subprocess
    import sys
    from pathlib import Path
    root = Path(__file__).resolve().parent.parent
    out = subprocess.run([sys.executable, str(root / "tools" / "evidence"), str(real_path)],
                         check=True, capture_output=True, text=True).stdout.rstrip()
    doc = (root / "docs" / "SEMANTICS.md").read_text(encoding="utf-8")
    assert out in doc


def test_sampling_a_huge_record_is_refused_not_allocated():
    # 6 tracks x 32767 frames is fine; the cap is on tracks x frames.
    flat = ([], [1, 1], [[H[1.0]], [H[1.0]]])
    seq = _one(32767, [flat] * 3)
    assert seq.sample().shape == (3, 32767)
    old = evaluate.MAX_SAMPLE_VALUES
    evaluate.MAX_SAMPLE_VALUES = 3 * 32767 - 1
    try:
        with pytest.raises(motn_kaitai.MotnError, match="more than the") as info:
            seq.sample()
        assert info.value.sequence == "S" and info.value.offset == seq.record.span[0]
    finally:
        evaluate.MAX_SAMPLE_VALUES = old


def test_segment_path_equals_search_path_on_the_real_file(real_bytes):
    """The fast segment-wise evaluation (np.repeat of coefficients) and the general one
    (searchsorted per frame, also used for the "skip" rule) agree on every record."""
    f = motn_kaitai.load(real_bytes)
    motn_kaitai.decode_all(f)
    recs = [r for r in f.records if r.kind == "keyframed"]
    for method in evaluate.METHODS:
        fast = evaluate.sample_many(recs, method=method)
        for r, x in zip(recs, fast):
            ref = evaluate._sample_general(r.key_table, r.frame_count, "zero", "rad", method)
            assert np.allclose(x, ref, rtol=0, atol=1e-12)
