"""The realistic profile: its package data is fresh, its files look like the game's (the
figures of motn_kaitai.synth.stats within 20 % of the real file's), use only the real file's bone
ids per rig, close their loops, and round-trip exactly through the writer and the parser."""
from __future__ import annotations

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai import MotnError, generate, to_bytes
from motn_kaitai.synth import stats
from motn_kaitai.layout import FPS
from motn_kaitai.cli import main
from motn_kaitai.synth.realistic import generate_realistic

from spec_model import model_from_spec


@pytest.fixture(scope="module")
def corpus() -> list[bytes]:
    """Two realistic files of 150 entries (their bytes, measured through the loader)."""
    return [to_bytes(generate(seed, profile="realistic", sequences=150)) for seed in (1, 2)]


@pytest.fixture(scope="module")
def real_model(real_path):
    real = motn_kaitai.load(real_path)
    motn_kaitai.decode_all(real)
    return real


def test_profile_file_is_fresh(real_model, real_bytes):
    """motn_kaitai/data/realistic-profile.json is what tools/corpus-stats computes now."""
    from importlib import resources
    text = resources.files("motn_kaitai").joinpath("data", stats.PROFILE_FILE).read_text("utf-8")
    assert text == stats.profile_json(stats.build_profile(real_model, len(real_bytes))), \
        "stale: run tools/corpus-stats"


def test_profile_holds_statistics_only(real_bytes):
    """The data file is JSON numbers and keys (plain ASCII): none of the game's names, and
    no text the game's file holds (its trailer stamp) occur in it."""
    from importlib import resources
    raw = resources.files("motn_kaitai").joinpath("data", stats.PROFILE_FILE).read_bytes()
    assert raw.isascii()
    names = {s.name for s in motn_kaitai.load(real_bytes).sequences}
    assert not [n for n in names if len(n) > 4 and n.encode() in raw]
    assert real_bytes[-32:].rstrip(b"\0\n") not in raw


#: The figures that must be within 20 % of the real file's (relative), median of 2 seeds.
CLOSE = ("frames_median", "tracks_median", "bones_median", "code1", "code2", "zero_tracks",
         "keys_median", "density_median", "slope_ratio", "lerp_ratio", "entries_per_record",
         "event_lists", "events_median")
#: Small shares compared in percentage points instead.
POINTS = {"code0": 2.0, "code3": 1.0}


def test_realistic_figures_match_the_real_file(real_model):
    """On files of 300 entries: code-3 keys cluster in a few records, so 150 entries give a
    share that moves by two points from seed to seed."""
    real = stats.measure(real_model)
    runs = [stats.measure(motn_kaitai.load(to_bytes(generate(seed, profile="realistic", sequences=300))))
            for seed in (1, 2)]
    far = {}
    for key in CLOSE:
        got = float(np.median([r[key] for r in runs]))
        if abs(got - real[key]) > 0.2 * abs(real[key]):
            far[key] = (got, real[key])
    for key, tol in POINTS.items():
        got = float(np.median([r[key] for r in runs]))
        if abs(got - real[key]) > tol:
            far[key] = (got, real[key])
    assert not far, f"(generated, real) off by more than allowed: {far}"
    # the coverage profile is the contrast: far off on the same figures
    cov = stats.measure(motn_kaitai.load(to_bytes(generate(1))))
    assert abs(cov["tracks_median"] - real["tracks_median"]) > 0.5 * real["tracks_median"]


def _keyframed_records(motn: motn_kaitai.MotnFile) -> list[motn_kaitai.Record]:
    """Each keyframed record its sequences name, once (mirrors and aliases share one)."""
    return list({id(s.record): s.record for s in motn.sequences if s.kind == "keyframed"}.values())


def _whole_record_figures(motn: motn_kaitai.MotnFile) -> tuple[list[int], list[float]]:
    """Frame counts of the records whose every moving track is keyed only at its two ends,
    and per record (five such tracks or more) the share of moving tracks with nonzero end
    codes that end on their first value."""
    ends_only, returns = [], []
    for rec in _keyframed_records(motn):
        moving = [t for t in rec.tracks if np.ptp(np.asarray(t.values)) > 0]
        if moving and all(len(t.frames) == 2 for t in moving):
            ends_only.append(rec.frame_count)
        ended = [t for t in moving if t.flags[0] and t.flags[-1]]
        if len(ended) >= 5:
            returns.append(float(np.mean([t.values[0] == t.values[-1] for t in ended])))
    return ends_only, returns


def test_records_return_and_key_short_clips_as_wholes(corpus, real_model):
    """As in the game's file, a record returns to its first pose in most of its tracks or in
    hardly any, and some short clips key every track only at its ends (none from 26 frames,
    where the profile's share is 0)."""
    profile = stats.load_profile()
    generated = [_whole_record_figures(motn_kaitai.load(data)) for data in corpus]
    for ends_only, returns in (_whole_record_figures(real_model),
                               ([n for e, _ in generated for n in e],
                                [r for _, rs in generated for r in rs])):
        assert np.quantile(returns, 0.5) <= 0.2 and np.quantile(returns, 0.9) >= 0.6, \
            np.quantile(returns, (0.5, 0.9))
        assert len(ends_only) >= 2 and max(ends_only) < 26, ends_only
    bands, shares = profile["ends_only_by_length"]["bands"], profile["ends_only_by_length"]["share"]
    assert shares[-1] == 0.0 and bands[-1] == 26 and shares[0] > 0.3


def _secant_shares(motn: motn_kaitai.MotnFile) -> tuple[float, list[float]]:
    """Among inner code-2 keys whose neighbours differ, the share whose slope is the secant
    from the previous key to the next (within 1 %), over the file and per record (records of
    five such keys or more)."""
    exact_all, per_record = [], []
    for rec in _keyframed_records(motn):
        exact = []
        for t in rec.tracks:
            frames, values = np.asarray(t.frames, float), np.asarray(t.values, float)
            slopes, codes = np.asarray(t.slope_in, float) / FPS, np.asarray(t.flags)
            for j in range(1, len(frames) - 1):
                if codes[j] != 2 or frames[j + 1] == frames[j - 1]:
                    continue
                secant = (values[j + 1] - values[j - 1]) / (frames[j + 1] - frames[j - 1])
                if abs(secant) > 1e-9:
                    exact.append(abs(slopes[j] / secant - 1.0) < 0.01)
        exact_all += exact
        if len(exact) >= 5:
            per_record.append(float(np.mean(exact)))
    return float(np.mean(exact_all)), per_record


def test_inner_tangents_are_the_keys_secant_record_by_record(corpus, real_model):
    """As in the game's file, about a third of the inner one-slope keys take the secant from
    the key before to the key after as their tangent, and records do so as wholes: a quarter
    of them hardly ever, a quarter mostly."""
    for motn in (real_model, *map(motn_kaitai.load, corpus)):
        share, per_record = _secant_shares(motn)
        q25, q75 = np.quantile(per_record, (0.25, 0.75))
        assert 0.2 <= share <= 0.45 and q25 <= 0.12 and q75 >= 0.4, (share, q25, q75)


def _bones_per_rig(data: bytes) -> dict[int, set[int]]:
    out: dict[int, set[int]] = {}
    for seq in motn_kaitai.load(data).sequences:
        if seq.kind == "keyframed":
            out.setdefault(seq.rig, set()).update(t.bone_id for t in seq.tracks)
    return out


def test_only_the_real_files_bone_ids_per_rig(corpus, real_bytes):
    real = _bones_per_rig(real_bytes)
    rigs = set()
    for data in corpus:
        for rig, bones in _bones_per_rig(data).items():
            assert rig in real and bones <= real[rig], (rig, sorted(bones - real.get(rig, set())))
            rigs.add(rig)
    assert {0, 13} <= rigs  # the two rigs of most of the game's records


def test_loops_close_and_mirrors_share(corpus):
    loops = mirrors = 0
    for data in corpus:
        m = motn_kaitai.load(data)
        for seq in m.sequences:
            if seq.name.endswith("_LP") and seq.kind == "keyframed":
                values = seq.sample(unit="deg")
                rot = [i for i, t in enumerate(seq.tracks) if t.channel == "rot"]
                assert np.all(np.abs(values[rot, -1] - values[rot, 0]) <= 1.0), seq.name
                loops += 1
            if seq.name.endswith("_L"):
                other = m[seq.name[:-1] + "R"]
                assert other.record is seq.record
                mirrors += 1
    assert loops >= 5 and mirrors >= 1


def _key_curve_gaps(motn: motn_kaitai.MotnFile, sequences: int | None = None) -> list[float]:
    """At inner code-2 keys, |the sampled curve's central difference per frame - the stored
    slope / 30| relative to that slope (slopes are per second at 30 fps)."""
    errors = []
    for seq in [s for s in motn.sequences if s.kind == "keyframed"][:sequences]:
        values = seq.sample()
        for t, row in zip(seq.tracks, values):
            for j in range(1, t.num_keys - 1):
                f = int(t.frames[j])
                slope = t.slope_in[j] / FPS
                if t.flags[j] == 2 and 0 < f < seq.frame_count - 1 and abs(slope) > 1e-4:
                    errors.append(abs((row[f + 1] - row[f - 1]) / 2 - slope) / abs(slope))
    return errors


def test_curves_are_smooth_and_slopes_per_second(corpus):
    """At code-2 keys the sampled curve's central difference per frame agrees with the stored
    slope / 30 (per-frame slopes would miss by 29 times): median relative error small; and no
    frame moves further than twice the steepest slope or key-to-key rate of its track allows."""
    m = motn_kaitai.load(corpus[0])
    for seq in m.sequences[:60]:
        if seq.kind != "keyframed":
            continue
        values = seq.sample()
        for t, row in zip(seq.tracks, values):
            frames = np.asarray(t.frames)
            if not np.any(np.diff(frames) == 0):  # no steps: no frame jumps past what the
                rate = max(np.max(np.abs(t.slope_in)), np.max(np.abs(t.slope_out))) / 30.0
                rate = max(rate, np.max(np.abs(np.diff(t.values)) / np.diff(frames)))
                assert np.max(np.abs(np.diff(row))) <= 2.0 * rate + 1e-6, (seq.name, t)
    errors = _key_curve_gaps(m)
    assert len(errors) > 200
    assert np.median(errors) < 0.3 and np.percentile(errors, 75) < 0.7


def test_keys_agree_with_their_curves_as_the_games_do(corpus, real_model):
    """The same relative error, median and 75th percentile, within 0.1 of the real file's
    (0.12 and 0.52: the game's keys are not all a sampled curve's, docs/REALISM.md)."""
    real = _key_curve_gaps(real_model)
    for data in corpus:
        ours = _key_curve_gaps(motn_kaitai.load(data))
        for q in (50, 75):
            assert abs(np.percentile(ours, q) - np.percentile(real, q)) <= 0.1, \
                (q, np.percentile(ours, q), np.percentile(real, q))


def test_sampled_and_prop_records_are_smooth(corpus):
    """Their decoded arrays move little from frame to frame compared with their range (the
    coverage profile's sampled angles are noise)."""
    m = motn_kaitai.load(corpus[0])
    sampled = [s.sampled for s in m.sequences if s.kind == "sampled"]
    props = [s.prop for s in m.sequences if s.kind == "prop"]
    assert sampled and props
    for view in sampled:
        words = view.words[:, 3:].astype(np.int16).astype(np.float64)  # the int16 angles
        step = np.abs(np.diff(words, axis=0)).max(axis=0)
        assert np.all(step <= 0.5 * np.ptp(words, axis=0) + 64)
        root = view.root_position
        # knots at least 6 frames apart: a segment's steepest frame rises at most about
        # 1.5 x its rise / 6 = a quarter of the range, plus a binary16 step (noise: ~1)
        assert np.all(np.abs(np.diff(root, axis=0)) <= 0.3 * np.ptp(root, axis=0) + 2e-3)
    for view in props:
        for node in view.nodes:
            rot = np.asarray(node.rotations)
            assert np.all(np.abs(np.diff(rot, axis=0)) <= 0.5 * np.ptp(rot, axis=0) + 1e-3)


def test_round_trip_through_writer_and_generated_parser(corpus):
    for data in corpus:
        assert to_bytes(motn_kaitai.load(data)) == data
    small = to_bytes(generate(9, profile="realistic", sequences=40))
    assert to_bytes(model_from_spec(small)) == small
    from motn_kaitai.audit import audit
    report = audit(small)
    assert report.ok and report.unexplained_bytes == 0, report.format()


def test_same_arguments_same_bytes_and_options():
    a = to_bytes(generate_realistic(4, sequences=12))
    assert a == to_bytes(generate(4, profile="realistic", sequences=12))
    assert a != to_bytes(generate_realistic(5, sequences=12))
    sized = to_bytes(generate_realistic(4, target_size=30_000))
    assert 30_000 <= len(sized) < 30_000 + 20_000  # stops at the first record past the target
    with pytest.raises(MotnError, match="at least 1"):
        generate_realistic(1, sequences=0)
    with pytest.raises(MotnError, match="profile must be one of"):
        generate(1, profile="pretty")


def test_every_file_of_five_records_has_a_pair_a_loop_and_both_rare_kinds():
    """What the module doc promises, whatever the seed draws (a seed once made the sampled
    record's slot a loop, and the file had no sampled record)."""
    for seed in range(12):
        m = generate_realistic(seed, sequences=8)
        kinds = {s.kind for s in m.sequences}
        names = [s.name for s in m.sequences]
        assert {"keyframed", "sampled", "prop"} <= kinds, (seed, kinds)
        assert any(n.endswith("_LP") for n in names), seed
        assert any(n.endswith(("_L", "_L_LP")) for n in names), seed
        assert any(n.endswith(("_R", "_R_LP")) for n in names), seed


def test_coverage_profile_options_keep_every_branch():
    from motn_kaitai.synth.generator import COVERAGE_FIXED
    assert len(generate(0, num_random=0).sequences) == COVERAGE_FIXED
    assert len(generate(0, sequences=40).sequences) == 40
    assert len(to_bytes(generate(0, target_size=30_000))) >= 30_000
    with pytest.raises(MotnError, match="fixed sequences"):
        generate(0, sequences=COVERAGE_FIXED - 1)


def test_cli_generate_profiles(tmp_path, capsys):
    out = tmp_path / "r.motn"
    assert main(["generate", "--profile", "realistic", "--seed", "3", "--sequences", "12",
                 "-o", str(out)]) == 0
    assert "realistic profile" in capsys.readouterr().err
    assert len(motn_kaitai.load(out).sequences) == 12
    assert out.read_bytes() == to_bytes(generate(3, profile="realistic", sequences=12))
    big = tmp_path / "big.motn"
    assert main(["generate", "--profile", "realistic", "--seed", "3", "--target-size", "40k",
                 "-o", str(big)]) == 0
    assert big.stat().st_size >= 40 * 1024
    cov = tmp_path / "c.motn"
    assert main(["generate", "--seed", "3", "-o", str(cov)]) == 0
    assert cov.read_bytes() == to_bytes(generate(3))
    with pytest.raises(SystemExit):
        main(["generate", "--seed", "3", "--target-size", "lots", "-o", str(cov)])
