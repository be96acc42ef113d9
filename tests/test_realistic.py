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


@pytest.fixture(scope="module")
def wide() -> motn_kaitai.MotnFile:
    """One realistic file of 600 entries: figures per record or per frame count that 150
    entries leave too noisy."""
    return motn_kaitai.load(to_bytes(generate(3, profile="realistic", sequences=600)))


def _track_state(t: motn_kaitai.Track) -> int:
    """0 unused (every key code 0), 1 constant (one value), 2 moving."""
    if not np.any(np.asarray(t.flags)):
        return 0
    return 1 if np.ptp(np.asarray(t.values)) == 0 else 2


def _state_histograms(motn: motn_kaitai.MotnFile) -> tuple[np.ndarray, np.ndarray, float]:
    """In the file's most common layout (bone, channel and axis per track): per record the
    number of unused tracks and of constant ones (each as shares of records, 0 to 8, 9 for
    more), and the correlation of the two counts."""
    by_layout: dict[tuple, list[list[int]]] = {}
    for rec in _keyframed_records(motn):
        layout = tuple((t.bone_id, t.channel, t.axis) for t in rec.tracks)
        by_layout.setdefault(layout, []).append([_track_state(t) for t in rec.tracks])
    states = np.array(max(by_layout.values(), key=len))
    unused, constant = (states == 0).sum(axis=1), (states == 1).sum(axis=1)
    hist = [np.bincount(np.minimum(c, 9), minlength=10) / len(c) for c in (unused, constant)]
    return hist[0], hist[1], float(np.corrcoef(unused, constant)[0, 1])


def test_records_leave_tracks_unused_or_constant_in_groups(wide, real_model):
    """The game's records leave tracks unused or constant in groups (a hinge's other axes, a
    still arm), not one by one: in its most common layout the numbers per record spread as
    the game's (total variation of the histograms at most 0.15; a draw per track or bone
    gave 0.25 for the unused), few records leave no track unused, and the two numbers are
    hardly correlated (the profile's factor model, docs/REALISM.md)."""
    real_unused, real_constant, real_corr = _state_histograms(real_model)
    unused, constant, corr = _state_histograms(wide)
    assert 0.5 * np.abs(unused - real_unused).sum() <= 0.15, (unused.round(3), real_unused.round(3))
    assert 0.5 * np.abs(constant - real_constant).sum() <= 0.15, (constant.round(3),
                                                                  real_constant.round(3))
    assert unused[0] <= real_unused[0] + 0.05, (unused[0], real_unused[0])
    assert abs(corr - real_corr) <= 0.2, (corr, real_corr)


def test_state_factors_are_statistics_of_the_common_layouts():
    """The profile's factor model: per layout of enough records one row of loadings for the
    frame-count rank and two per track, each of STATE_FACTORS numbers, every row's
    communality below 1 (a uniqueness remains)."""
    profile = stats.load_profile()
    models = profile["state_factors"]
    assert models, "no layout has a factor model"
    for name, rows in models.items():
        rig, index = map(int, name.split("."))
        layout = next(r for r in profile["rigs"] if r["rig"] == rig)["layouts"][index]
        assert layout["records"] >= stats.STATE_FACTORS_MIN
        tracks = sum(bin(mask).count("1") for _, mask in layout["bones"])
        assert len(rows) == 1 + 2 * tracks and {len(r) for r in rows} == {stats.STATE_FACTORS}
        assert max(sum(x * x for x in r) for r in rows) < 1.0


def _last_segment_overshoot(motn: motn_kaitai.MotnFile) -> float:
    """Share of the moving tracks' last key segments (3 frames or longer, keys apart) where
    the sampled curve passes beyond both its keys by more than 1 % of the track's range."""
    over = []
    for seq in [s for s in motn.sequences if s.kind == "keyframed"]:
        values = seq.sample()
        for t, row in zip(seq.tracks, values):
            span = np.ptp(row)
            frames = np.asarray(t.frames)
            if span <= 0 or len(frames) < 2 or frames[-1] - frames[-2] < 2:
                continue
            a, b = row[frames[-2]], row[frames[-1]]
            if a == b:
                continue
            seg = row[frames[-2]:frames[-1] + 1]
            over.append(max(seg.max() - max(a, b), min(a, b) - seg.min()) > 0.01 * span)
    return float(np.mean(over))


def test_last_segments_overshoot_as_the_games_do(wide, real_model):
    """A sampled curve's keys overshoot their last key twice as often as the game's (0.25
    of last segments against 0.125): some segments keep their cubic between their keys."""
    real, ours = _last_segment_overshoot(real_model), _last_segment_overshoot(wide)
    assert abs(ours - real) <= 0.06, (ours, real)


def test_limit_overshoot_keeps_a_segment_between_its_keys():
    from motn_kaitai.evaluate import cubic_at, hermite_cubic
    from motn_kaitai.synth.realistic import limit_overshoot
    frames, values = [0, 10, 20], [0.0, 1.0, 1.5]
    s_in, s_out = [0.0, 30.0, 3.0], [0.0, 30.0, 3.0]  # 1 per frame: 10 steps per segment
    limit_overshoot(frames, values, s_in, s_out, [1, 2, 1], 0, 3.0)
    assert s_in[1] == s_out[1] and abs(s_in[1] / FPS * 10 - 3.0) < 1e-9  # one slope stays one
    u = np.linspace(0, 1, 101)
    curve = cubic_at(u, 0.0, *hermite_cubic(1.0, s_out[0] / FPS * 10, s_in[1] / FPS * 10))
    assert curve.min() >= -1e-12 and curve.max() <= 1.0 + 1e-12
    # a split key changes only the segment's side; a slope against the step is cut back
    s_in, s_out = [0.0, 30.0, -30.0], [0.0, -30.0, 0.0]
    limit_overshoot(frames, values, s_in, s_out, [1, 3, 3], 1, 3.0, against=0.3)
    assert s_in[1] == 30.0 and abs(s_out[1] / FPS * 10 / 0.5 + 0.3) < 1e-9 and s_in[2] == -30.0


def _out_and_back(rec: motn_kaitai.Record) -> bool:
    """Every moving track keys the first frame, the middle one and the last, nothing else."""
    mid = (rec.frame_count - 1) // 2
    moving = [t for t in rec.tracks if _track_state(t) == 2]
    return bool(moving) and all(np.asarray(t.frames).tolist() == [0, mid, rec.frame_count - 1]
                                for t in moving)


def test_out_and_back_records_as_in_the_games_60_frame_clips(wide, real_model):
    """Nearly half of the game's 60-frame clips go out to one pose and back, keyed at frames
    0, 29 and 59 only, mostly flat there, most of their tracks constant (none wholly
    static); other lengths hardly ever. The profile's ``middle_pose`` holds the shares, and generated files follow them
    (a file of 600 entries has about 25 such clips: a binomial bound)."""
    shares = stats.load_profile()["middle_pose"]
    assert shares["60"] > 0.3 and shares["rest"] < 0.01
    for motn in (real_model, wide):
        sixty = [r for r in _keyframed_records(motn) if r.frame_count == 60]
        found = [r for r in sixty if _out_and_back(r)]
        assert all(any(_track_state(t) == 2 for t in r.tracks) for r in sixty)  # all move
        share = shares["60"]  # within three binomial deviations of the profile's share
        assert len(sixty) >= 15 and len(found) >= 3 and abs(len(found) / len(sixty) - share) \
            <= 3 * (share * (1 - share) / len(sixty)) ** 0.5, (len(found), len(sixty))
        tracks = [t for r in found for t in r.tracks]
        moving = [t for t in tracks if _track_state(t) == 2]
        assert np.mean([t.flags[1] == 1 for t in moving]) >= 0.8
        assert len(moving) <= 0.4 * len(tracks), (len(moving), len(tracks))


def _split_constant_records(motn: motn_kaitai.MotnFile) -> tuple[float, float]:
    """Share of records with a constant track that starts on a code-3 key, and how many
    such tracks those records have on average."""
    counts = [sum(_track_state(t) == 1 and t.flags[0] == 3 for t in rec.tracks)
              for rec in _keyframed_records(motn)]
    having = [c for c in counts if c]
    return len(having) / len(counts), float(np.mean(having))


def test_constant_tracks_start_split_in_a_few_records(wide, real_model):
    """The game's constant tracks that start on a code-3 key (5 % of them) sit in a fifth
    of its records, three or so to a record; drawn per track they were in twice as many
    records, one or two to each."""
    real_share, real_mean = _split_constant_records(real_model)
    share, mean = _split_constant_records(wide)
    assert abs(share - real_share) <= 0.08 and mean >= 2.0, (share, mean, real_share, real_mean)


def test_flat_inner_keys_are_code_1(wide, real_model):
    """The game hardly ever stores a flat inner tangent as code 2: flat keys are code 1."""
    def flat_code2(motn: motn_kaitai.MotnFile) -> float:
        flags = [(t.flags[j], t.slope_in[j]) for rec in _keyframed_records(motn)
                 for t in rec.tracks for j in range(1, t.num_keys - 1)]
        two = [s for c, s in flags if c == 2]
        return float(np.mean([s == 0 for s in two]))
    assert flat_code2(wide) <= flat_code2(real_model) + 0.01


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
