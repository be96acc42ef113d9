"""The synthetic generator: determinism, branch coverage seen through the generated parser,
round trips (property tests), and the bundled sample."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import motn_kaitai
from motn_kaitai import MotnFile, Sequence, generate, spec, to_bytes
from motn_kaitai.authoring import encoded, keyframed_record, track_from_values
from motn_kaitai.synth.generator import SAMPLE_RANDOM, SAMPLE_SEED, sample_model, sample_path
from motn_kaitai.spec import Motn

from spec_model import model_from_spec


def canonical(model: MotnFile):
    """Everything the bytes hold, as plain values (records by identity, in first-use order)."""
    rec_ids: dict[int, int] = {}
    out = []
    for seq in model.sequences:
        rec = seq.record
        ref = rec_ids.setdefault(id(rec), len(rec_ids))
        if rec.kind == "keyframed":
            tracks = [(t.bone_id, t.channel, t.axis, list(map(int, t.frames)), list(map(int, t.flags)),
                       list(map(int, t.words))) for t in rec.tracks]
            wide = bool(rec.wide_key_counts) or any(len(t[3]) - 2 > 255 for t in tracks)
            body = (tracks, wide)
        else:
            body = bytes(rec.raw)
        out.append((seq.name, ref, rec.kind, rec.frame_count, rec.rig_info, bytes(seq.extra), body))
    return out


@pytest.fixture(scope="module")
def full():
    model = generate(3)
    return model, to_bytes(model)


def test_same_seed_same_bytes():
    assert to_bytes(generate(11)) == to_bytes(generate(11))
    assert to_bytes(generate(11)) != to_bytes(generate(12))
    assert to_bytes(generate(11, num_random=2)) != to_bytes(generate(11))


def _keyframed(root):
    seen = {}
    for e in root.entries:
        if e.ofs_record not in seen:
            seen[e.ofs_record] = spec.parse_record(root, e.ofs_record)[0]
    return seen


@pytest.mark.parametrize("seed, num_random", [(3, 24), (0, 0), (SAMPLE_SEED, SAMPLE_RANDOM)])
def test_generated_file_covers_every_branch(seed, num_random):
    model = generate(seed, num_random=num_random)
    data = to_bytes(model)
    root = spec.parse(data)
    records = _keyframed(root)
    kinds = {r.kind for r in records.values()}
    assert kinds == {Motn.RecordKind.keyframed, Motn.RecordKind.sampled, Motn.RecordKind.prop}
    key = [r for r in records.values() if r.kind == Motn.RecordKind.keyframed]
    assert {1, 2, 255, 256, 32767} <= {r.num_frames for r in key}
    assert any(r.has_wide_key_counts and max(r.body.num_inner_keys) > 255 for r in key)
    assert any(r.has_wide_key_counts and max(r.body.num_inner_keys) <= 255 for r in key)
    u2 = [r for r in key if r.body.has_u2_frames]
    assert {getattr(r.body, "pad_block3", None) for r in u2} == {None, 0}
    assert {getattr(r.body, "pad_block5", None) for r in key} == {None, 0}
    assert any(r.body.num_tracks == 0 for r in key)
    assert {0, 0xD, 0x14} <= {r.rig_id for r in key}
    masks, bones, positions, firsts, lasts, inner_counts = set(), set(), set(), set(), set(), set()
    steps = 0
    for r in key:
        for cs in r.body.block1.channel_sets[:-1]:
            masks.add(cs.raw >> 3 & 0x3F)
            bones.add(cs.bone_id)
            for ch in cs.channels:
                codes = [k.code for k in ch.keys]
                positions |= {(j % 4, c) for j, c in enumerate(codes)}
                firsts.add(codes[0])
                lasts.add(codes[-1])
                inner_counts.add(ch.num_keys - 2)
                frames = [k.frame for k in ch.keys]
                steps += sum(a == b for a, b in zip(frames[1:-2], frames[2:-1]))
    assert masks == set(range(1, 64))
    assert {0, 127} <= bones
    assert positions == {(p, c) for p in range(4) for c in range(4)}
    assert firsts == lasts == {0, 1, 2, 3}
    assert 0 in inner_counts and max(inner_counts) > 255
    assert steps > 0
    sampled = [r for r in records.values() if r.kind == Motn.RecordKind.sampled]
    assert {r.rig_info for r in sampled} == {0x8000, 0x800D}
    assert all(2 * r.body.num_words == r.body.len_frame for r in sampled)
    per_record = {}
    for e in root.entries:
        per_record.setdefault(e.ofs_record, set()).add(e.ofs_extra)
    uses = [sum(e.ofs_record == o for e in root.entries) for o in per_record]
    assert max(uses) >= 3 and len(root.entries) >= 25
    assert any(len(extras) > 1 for extras in per_record.values())   # one record, several blocks
    extra_uses = [sum(e.ofs_extra == o for e in root.entries) for o in {e.ofs_extra for e in root.entries}]
    assert max(extra_uses) > 1                                       # one block, several entries
    assert max(len(e.name) for e in root.entries) >= 200
    back = model_from_spec(data)
    assert len(back.orphans) == 1
    blocks = back.extra_blocks
    assert bytes(16) in blocks and any(b[12:16] == b"\x08\0\0\0" for b in blocks)
    assert any(b[12] == 0x14 for b in blocks)
    assert len(blocks) != len(set(blocks))                           # equal blocks kept apart


def test_generated_file_passes_the_full_spec_walk_and_audit(full):
    from motn_kaitai.audit import audit
    model, data = full
    root = spec.parse(data)
    # the spec's own walks of the data section and the extra region find exactly the model's parts
    assert len(root.data_section.records) == len(model.records)
    assert [r.kind.name for r in root.data_section.records] == [r.kind for r in model.records]
    blocks = root.extra_data.blocks
    assert len(blocks) == len(model.extra_blocks) and all(b.is_complete for b in blocks)
    assert root.data_section.trailer.text == model.trailer.rstrip(b"\0").decode()
    report = audit(data)
    assert report.ok, report.format()
    assert report.unexplained_bytes == 0


def test_generated_prop_layout(full):
    model, _ = full
    prop = next(s.record for s in model.sequences if s.kind == "prop")
    import struct
    fc, rig, one, _, n_nodes, _ = struct.unpack_from("<6H", prop.raw)
    assert (rig, one) == (0xFFFF, 0x3C00)
    arrays = 0
    for k in range(n_nodes):
        node = struct.unpack_from("<16H", prop.raw, 12 + 32 * k)
        if node[0]:
            arrays += 3 * (fc + 1) * 2
        arrays += sum((fc + 1) * 2 for ofs in node[4:10:2] if ofs)
    assert len(prop.raw) == 12 + 32 * n_nodes + arrays


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_generated_files_rebuild_exactly_through_the_parser(seed):
    model = generate(seed, num_random=6)
    data = to_bytes(model)
    back = model_from_spec(data)
    assert canonical(back) == canonical(model)
    assert to_bytes(back) == data


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2 ** 32 - 1), num_random=st.integers(0, 4))
def test_property_generated_round_trip(seed, num_random):
    model = generate(seed, num_random=num_random)
    data = to_bytes(model)
    assert to_bytes(model_from_spec(data)) == data      # through the generated parser
    loaded = motn_kaitai.load(data)                        # through the library's loader
    assert canonical(loaded) == canonical(model)
    assert to_bytes(loaded) == data


# --- random authored models -------------------------------------------------------------------

CHANNELS = [(c, a) for c in ("pos", "rot") for a in "xyz"]
finite_halfable = st.floats(-60000, 60000, allow_nan=False, allow_infinity=False)


@st.composite
def tracks_for(draw, fc: int, bone: int, channel: str, axis: str):
    n_inner = draw(st.integers(0, 6))
    inner = sorted(draw(st.lists(st.integers(0, fc - 1), min_size=n_inner, max_size=n_inner)))
    frames = [0, *inner, fc - 1]
    n = len(frames)
    values = draw(st.lists(finite_halfable, min_size=n, max_size=n))
    s_in = draw(st.lists(st.one_of(st.just(0.0), finite_halfable), min_size=n, max_size=n))
    s_out = draw(st.lists(st.one_of(st.just(0.0), finite_halfable), min_size=n, max_size=n))
    if channel == "rot":  # keep radians inside binary16 once divided by 2 pi
        values = [v / 10 for v in values]
    return track_from_values(bone, channel, axis, frames, values, s_in, s_out), values, s_in, s_out


@st.composite
def authored_models(draw):
    sequences = []
    records = []
    expected = {}
    for i in range(draw(st.integers(1, 4))):
        fc = draw(st.sampled_from([1, 2, 7, 255, 256, 400]))
        bones = sorted(draw(st.sets(st.integers(0, 127), min_size=0, max_size=3)))
        tracks = []
        for bone in bones:
            chosen = draw(st.lists(st.sampled_from(CHANNELS), min_size=1, max_size=6, unique=True))
            for channel, axis in chosen:
                track, values, s_in, s_out = draw(tracks_for(fc, bone, channel, axis))
                tracks.append(track)
                expected[(i, bone, channel, axis)] = (values, s_in, s_out)
        rec = keyframed_record(fc, draw(st.permutations(tracks)), rig=draw(st.sampled_from([0, 0xD])))
        records.append(rec)
        name = draw(st.text(st.characters(min_codepoint=0x21, max_codepoint=0x7E), min_size=1,
                            max_size=40))
        sequences.append(Sequence(f"{i}_{name}", rec))
        if draw(st.booleans()):
            sequences.append(Sequence(f"{i}_{name}_ALIAS", rec))
    return MotnFile(sequences=sequences), expected


def _decoded(track):
    """Per key (value, slope_in, slope_out) in API units, read from the words like the spec says."""
    rot = track.channel == "rot"
    half = np.asarray(track.words, dtype=np.uint16).view(np.float16).astype(np.float64)
    scale = 2 * np.pi if rot else 1.0
    out = []
    pos = 0
    for c in track.flags:
        w = half[pos:pos + c] * scale
        pos += c
        if c == 0:
            out.append((0.0, 0.0, 0.0))          # no words: value 0, flat
        elif c == 1:
            out.append((w[0], 0.0, 0.0))          # [value], flat
        elif c == 2:
            out.append((w[1], w[0], w[0]))        # [slope, value]
        else:
            out.append((w[2], w[0], w[1]))        # [in, out, value]
    return np.array(out).reshape(-1, 3)


@settings(max_examples=40, deadline=None)
@given(authored_models())
def test_property_authored_model_round_trip(drawn):
    model, expected = drawn
    data = to_bytes(model)
    back = model_from_spec(data)
    assert canonical(back) == canonical(model)
    assert to_bytes(back) == data
    loaded = motn_kaitai.load(data)
    assert canonical(loaded) == canonical(model)
    assert to_bytes(loaded) == data
    for seq in loaded.sequences:  # the library's values are the encoded values given
        i = int(seq.name.split("_", 1)[0])
        for t in seq.tracks:
            values, s_in, s_out = expected[(i, t.bone_id, t.channel, t.axis)]
            rot = t.channel == "rot"
            curved = t.flags >= 2
            assert np.array_equal(t.values, encoded(values, rotation=rot))
            assert np.array_equal(t.slope_in[curved], encoded(s_in, rotation=rot)[curved])
            assert np.array_equal(t.slope_out[curved], encoded(s_out, rotation=rot)[curved])
            assert not np.any(t.slope_in[~curved]) and not np.any(t.slope_out[~curved])
    seen = set()
    for seq in back.sequences:
        i = int(seq.name.split("_", 1)[0])
        if i in seen:
            continue
        seen.add(i)
        for t in seq.tracks:
            values, s_in, s_out = expected[(i, t.bone_id, t.channel, t.axis)]
            rot = t.channel == "rot"
            got = _decoded(t)
            assert np.array_equal(got[:, 0], encoded(values, rotation=rot))
            flat = t.flags < 2
            assert np.array_equal(got[~flat, 1], encoded(s_in, rotation=rot)[~flat])
            assert np.array_equal(got[~flat, 2], encoded(s_out, rotation=rot)[~flat])
            assert np.all(encoded(s_in, rotation=rot)[flat] == 0)


# --- the bundled sample -------------------------------------------------------------------------

def test_sample_is_the_generators_output():
    path = sample_path()
    assert path.is_file() and path.name == "sample.motn"
    assert motn_kaitai.sample_path() == path
    data = path.read_bytes()
    assert data == to_bytes(generate(SAMPLE_SEED, num_random=SAMPLE_RANDOM)) == to_bytes(sample_model())
    assert 2_000 < len(data) < 10_000
    assert to_bytes(model_from_spec(data)) == data
