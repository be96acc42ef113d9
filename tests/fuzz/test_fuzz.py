"""Structured fuzzing of the public API (fixed seed; see conftest.fuzz_settings).

Each case mutates an intact file (small ones built by code, and the real
file read by path), then loads it, lists the names, decodes and samples the
damaged sequences. Properties:

- only MotnError comes out, and every case ends (the harness watchdog);
- damage confined to records or entries never stops the file loading;
- sequences the damage cannot reach decode exactly as in the intact file;
- a damaged sequence's error names the sequence;
- what loads is written back byte for byte (to_bytes(strict=False));
- load() with the numpy path and with parser="kaitai" agree (the differential).
"""
from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

import harness
import mutators
import properties
import seeds
from budget import fuzz_settings

SMALL = seeds.small_files()


class DrawChooser:
    """The mutators' Chooser on hypothesis draws, so failing cases shrink."""

    def __init__(self, data: st.DataObject) -> None:
        self._data = data

    def choice(self, seq):
        return self._data.draw(st.sampled_from(list(seq)))

    def randint(self, a: int, b: int) -> int:
        return self._data.draw(st.integers(a, b))


#: Peak traced memory allowed for one case: sample() may return up to 64 MiB
#: (evaluate.MAX_SAMPLE_VALUES) and works in small chunks beside it.
PEAK_LIMIT = 160 << 20
#: tracemalloc slows a case several times over: measure one case in this many.
MEMORY_EVERY = 8
_CASES = 0


def check_case(label: str, m: mutators.Mutation, measure_memory: bool = False) -> None:
    out, broken = properties.check(label, m, measure_memory=measure_memory)
    assert not broken, properties.explain(m, out, broken)
    if measure_memory:
        assert out.peak_bytes < PEAK_LIMIT, f"{m.description}: peak {out.peak_bytes:,} bytes"


@fuzz_settings(600)
@given(st.data())
def test_mutated_small_files(data):
    label = data.draw(st.sampled_from([label for label, _ in SMALL]), label="base")
    name = data.draw(st.sampled_from(sorted(mutators.MUTATORS)), label="mutator")
    m = mutators.MUTATORS[name](properties.file_map(label), DrawChooser(data))
    global _CASES
    _CASES += 1
    check_case(label, m, measure_memory=_CASES % MEMORY_EVERY == 0)


@fuzz_settings(150)
@given(st.data())
def test_generated_parser_layers_only_raise_motn_error(data):
    """The same mutations through load(parser="kaitai") and through the generated parser
    alone (spec.parse + entries, records, channels, keys, wrapped by spec.wrap_kaitai_error)."""
    label = data.draw(st.sampled_from([label for label, _ in SMALL]), label="base")
    name = data.draw(st.sampled_from(sorted(mutators.MUTATORS)), label="mutator")
    m = mutators.MUTATORS[name](properties.file_map(label), DrawChooser(data))
    # The differential: the numpy path and parser="kaitai" accept and reject the same
    # files and give the same names, damaged entries, decoded content and rebuilt bytes.
    out, disagree = properties.differential(label, m)
    assert not disagree, properties.explain(m, out, disagree)
    out = harness.exercise(m.data, layer="spec")
    assert out.ok, f"spec: {m.description}: escape {out.signature}: {out.escape!r}"
    for err in out.damaged.values():
        assert err.sequence is not None, f"spec: {m.description}: {err}"


@fuzz_settings(16)
@given(st.data())
def test_parsers_agree_on_the_mutated_real_file(real_path, data):
    name = data.draw(st.sampled_from(sorted(mutators.MUTATORS)), label="mutator")
    m = mutators.MUTATORS[name](properties.file_map("real"), DrawChooser(data))
    out, disagree = properties.differential("real", m)
    assert not disagree, properties.explain(m, out, disagree)


@fuzz_settings(60)
@given(st.data())
def test_mutated_real_file(real_path, data):
    name = data.draw(st.sampled_from(sorted(mutators.MUTATORS)), label="mutator")
    m = mutators.MUTATORS[name](properties.file_map("real"), DrawChooser(data))
    check_case("real", m)


def _major_boundaries(fm: mutators.FileMap) -> list[int]:
    """Region, record and block boundaries (not every field inside a block)."""
    minor = {"keyframed.block1_word", "name", "entry.ofs_extra", "name_pointer"}
    return sorted({0, 32, fm.layout.table_end, fm.layout.ofs_names, fm.layout.strings_start,
                   fm.layout.ofs_data, fm.layout.size}
                  | {f.start for f in fm.fields if f.name not in minor})


@pytest.mark.parametrize("label", [label for label, _ in SMALL])
def test_truncation_at_every_boundary_of_small_files(label):
    """Every structure boundary as is; the major ones also +-1 and with len_file
    patched to the new length (so the header still agrees and the loader must cope
    with records cut short)."""
    fm = properties.file_map(label)
    major = _major_boundaries(fm)
    cases = {(b, False) for b in fm.boundaries} | {
        (b + d, patch) for b in major for d in (-1, 0, 1) for patch in (False, True)}
    for cut, patch in sorted(cases):
        if not 0 <= cut < fm.layout.size:
            continue
        buf = bytearray(fm.data[:cut])
        if patch and len(buf) >= 20:
            buf[16:20] = len(buf).to_bytes(4, "little")
        out = harness.exercise(bytes(buf), [])
        assert out.ok, f"cut at {cut} (len_file patched: {patch}): {out.signature}"


def test_truncation_at_real_file_boundaries(real_path):
    fm = properties.file_map("real")
    # Every region boundary, and every 200th record or block boundary, len_file patched.
    region = sorted({0, 32, fm.layout.table_end, fm.layout.ofs_names, fm.layout.strings_start,
                     fm.layout.ofs_data, fm.layout.size - 32})
    record = [b for b in _major_boundaries(fm) if b >= fm.layout.ofs_data][::200]
    for cut in region + record:
        for d in (-1, 0, 1):
            buf = bytearray(fm.data[:cut + d])
            if len(buf) >= 20:
                buf[16:20] = len(buf).to_bytes(4, "little")
            out = harness.exercise(bytes(buf), [])
            assert out.ok, f"cut at {cut + d}: {out.signature}"
