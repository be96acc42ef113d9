"""The issue-26 fuzzers at CI size (fixed seeds): JSON mutants of dumps through ``motn
pack`` (tests/fuzz/json_fuzz.py) and random edit sequences through the editing API
(tests/fuzz/api_fuzz.py), each with the differential through both parsers.
``MOTN_FUZZ_SCALE`` multiplies the case counts; ``tools/fuzz --json`` / ``--api`` runs
the long campaigns."""
from __future__ import annotations

import random

import api_fuzz
import json_fuzz
from budget import SCALE

#: Cases per run at scale 1 (each a pack, a load by both parsers and a dump or two).
JSON_CASES = 80
API_CASES = 60


def test_json_mutants_of_dumps_pack_or_are_refused_by_path():
    rng = random.Random(2026)
    labels = [label for label, _ in json_fuzz.bases()]
    refused = packed = 0
    for i in range(max(1, int(JSON_CASES * SCALE))):
        m = json_fuzz.mutate(labels[i % len(labels)], rng)
        out, broken = json_fuzz.check(m, differential=i % 2 == 0)
        assert not broken, json_fuzz.explain(m, out, broken)
        refused += out.refused is not None
        packed += out.packed is not None
    assert refused and packed  # both sides of the property were reached


def test_api_edit_sequences_write_back_exactly():
    rng = random.Random(2026)
    labels = [label for label, _ in api_fuzz.bases()]
    written = refused = 0
    for i in range(max(1, int(API_CASES * SCALE))):
        label = labels[i % len(labels)]
        out, broken = api_fuzz.run(label, rng, differential=i % 2 == 0)
        assert not broken, api_fuzz.explain(label, out, broken)
        written += out.written
        refused += out.refused
    assert written and refused


#: Mutants for the schema property (each a schema validation and a pack).
SCHEMA_CASES = 120


def test_pack_and_the_schema_agree_on_json_mutants():
    """Issue 26 point 9, both directions: every document pack accepts is valid under the
    schema `motn schema` prints, and every valid document packs or is refused by a
    DumpError naming its JSON path."""
    import jsonschema
    import surfaces
    validator = jsonschema.Draft202012Validator(surfaces.dump_schema())
    rng = random.Random(926)
    labels = [label for label, _ in json_fuzz.bases()]
    seen = {"valid": 0, "invalid": 0}
    for i in range(max(1, int(SCHEMA_CASES * SCALE))):
        m = json_fuzz.mutate(labels[i % len(labels)], rng)
        valid = validator.is_valid(m.doc)
        seen["valid" if valid else "invalid"] += 1
        out = json_fuzz._pack(m.doc)
        assert out.escape is None, json_fuzz.explain(m, out, ["escape"])
        if out.packed is not None:
            assert valid, f"{m.description}: packed, but the schema says " \
                          f"{next(validator.iter_errors(m.doc)).message[:200]}"
        elif valid:
            exc = out.refused
            assert isinstance(exc, surfaces.dump_error()) and (
                exc.path or any(s in str(exc) for s in json_fuzz.DOCUMENT_ERRORS)), \
                f"{m.description}: valid, refused without a path: {exc}"
    assert seen["valid"] and seen["invalid"]
