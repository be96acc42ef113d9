"""The realistic profile against the game's file, by measures it was never fitted to.

A two-sample classifier (motn_kaitai.synth.realism; tools/realism prints the full table that
docs/REALISM.md quotes) must not tell the real file's keyframed records from generated ones
much better than chance, while it does tell the coverage profile's, and two halves of the real
file stay near chance (the test has power, and no leak). A modest sample keeps it quick: a
few hundred records a side, a smaller model. And no generated track equals or closely follows
a real one: the profile holds statistics, not motion.
"""
from __future__ import annotations

import os

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai import evaluate, generate, to_bytes
from motn_kaitai.synth import realism

try:
    import sklearn  # noqa: F401  (the classifier of realism.two_sample_auc)
except ImportError:
    if os.environ.get("CI"):
        raise  # CI installs the realism extra (.ci/run): never skip there
    pytest.skip("the realism extra: pip install -e '.[realism]'", allow_module_level=True)

#: Records drawn from each side, and the classifier's size (quick, still telling).
SAMPLE = 320
MODEL = {"max_iter": 80, "learning_rate": 0.1}
#: The goal of issue 27 (docs/REALISM.md): AUC at record level and at track level.
RECORD_GOAL, TRACK_GOAL = 0.75, 0.70


@pytest.fixture(scope="module")
def real_features(real_path) -> realism.Features:
    return realism.features(motn_kaitai.load(real_path), limit=SAMPLE, seed=1)


def _generated(profile: str, **kwargs) -> motn_kaitai.MotnFile:
    return motn_kaitai.load(to_bytes(generate(5, profile=profile, **kwargs)))


@pytest.fixture(scope="module")
def realistic_features() -> realism.Features:
    return realism.features(_generated("realistic", sequences=int(SAMPLE * 1.25)), limit=SAMPLE,
                            seed=1)


def _auc(a: realism.Features, b: realism.Features, level: str) -> float:
    groups = "record_groups" if level == "records" else "track_groups"
    return realism.two_sample_auc(getattr(a, level), getattr(b, level), getattr(a, groups),
                                  getattr(b, groups), **MODEL)


@pytest.fixture(scope="module")
def realistic_auc(real_features, realistic_features) -> tuple[float, float]:
    """(record AUC, track AUC) of real against realistic records."""
    return (_auc(real_features, realistic_features, "records"),
            _auc(real_features, realistic_features, "tracks"))


#: What the profile reaches now on this sample (docs/REALISM.md: 0.887 and 0.786; before
#: round three's sixth session 0.904 and 0.793, before its fifth 0.944 and 0.826 on its
#: features, 0.944 and 0.811 on the fourth's; 0.961 and 0.884 before the fourth, 0.952 and
#: 0.892 before the third, 0.975 and 0.906 before the second; a sample this small moves by
#: about 0.02 with the draw): a guard against sliding back while the goal is open.
RECORD_TODAY, TRACK_TODAY = 0.91, 0.81


def test_realistic_records_are_no_easier_to_tell_than_today(realistic_auc):
    record, track = realistic_auc
    assert record <= RECORD_TODAY and track <= TRACK_TODAY, realistic_auc


@pytest.mark.xfail(strict=True, reason="issue 27 open: the profile is at record AUC 0.887, "
                   "track 0.786 on this sample (docs/REALISM.md); strict, so reaching the "
                   "goal fails here until this mark goes")
def test_realistic_records_reach_the_goal(realistic_auc):
    record, track = realistic_auc
    assert record <= RECORD_GOAL and track <= TRACK_GOAL, realistic_auc


def test_the_classifier_tells_the_coverage_profile_and_not_the_real_file_from_itself(
        real_features):
    coverage = realism.features(_generated("coverage", sequences=SAMPLE), limit=SAMPLE)
    assert _auc(real_features, coverage, "records") > 0.9
    half_a, half_b = realism.split_halves(real_features, seed=2)
    assert _auc(half_a, half_b, "records") < 0.65


def test_groups_keep_mirrored_names_together():
    """An _L/_R pair naming two records is one group (the split never separates them)."""
    m = _generated("realistic", sequences=60)
    f = realism.features(m)
    assert len(f.records) == len(f.record_groups) == len(f.names)
    assert f.tracks.shape[1] == len(realism.TRACK_FEATURES)
    assert f.records.shape[1] == len(realism.RECORD_FEATURES)
    assert np.isfinite(f.records).all() and np.isfinite(f.tracks).all()
    a = m.sequences[0]
    twin = motn_kaitai.Sequence(name=a.name + "_L", record=a.record.copy(), extra=a.extra)
    other = motn_kaitai.Sequence(name=a.name + "_R", record=a.record.copy(), extra=a.extra)
    m2 = motn_kaitai.MotnFile(sequences=[twin, other], records=[twin.record, other.record],
                              extra_blocks=[a.extra], trailer=m.trailer)
    if a.kind == "keyframed":
        g = realism.features(m2)
        assert len(g.records) == 2 and g.record_groups[0] == g.record_groups[1]


def _moving_curves(motn: motn_kaitai.MotnFile) -> dict[tuple[int, int], np.ndarray]:
    """Every moving track's curve, by (frame count, slot): rows normalised to their range."""
    records = list({id(s.record): s.record for s in motn.sequences if s.kind == "keyframed"}.values())
    out: dict[tuple[int, int], list[np.ndarray]] = {}
    for rec, values in zip(records, evaluate.sample_many(records)):
        slots = np.asarray(rec.key_table.slot)
        for slot, row in zip(slots.tolist(), values):
            if rec.frame_count >= 8 and np.ptp(row) > 1e-6:
                out.setdefault((rec.frame_count, slot), []).append(row)
    return {k: np.asarray(v) for k, v in out.items()}


def test_no_generated_track_follows_a_real_one(real_path):
    """For every moving generated track (8 frames or more), the nearest real track of the same
    frame count and channel is at least 1 % of its range away at some frame. (Measured at the
    merge of issue 27's generator: the nearest pair was 1.8 % apart, a 17-frame ease-in, the
    generic shape any smooth generator draws; after round three's second session the nearest
    were 3.2 %, 4.5 % and 4.7 %, after its third 1.6 %, 3.6 % and 5.0 %, after its fourth
    1.25 %, 1.25 % and 2.0 %: eases between two values, the generic shape.)"""
    real = _moving_curves(motn_kaitai.load(real_path))
    made = _moving_curves(_generated("realistic", sequences=400))
    nearest = []
    for key, rows in made.items():
        if key not in real:
            continue
        ref = real[key]
        scale = np.maximum(np.ptp(rows, axis=1), 1e-9)[:, None]
        for start in range(0, len(ref), 256):  # bounded temporaries
            block = ref[start:start + 256]
            gap = np.abs(rows[:, None, :] - block[None, :, :]).max(axis=2) / scale
            nearest.append(gap.min(axis=1))
    closest = np.concatenate(nearest)
    assert len(closest) > 1000  # the comparison had something to compare
    assert closest.min() > 0.01, f"a generated track within {closest.min():.4f} of a real one"
