"""The conformance suite (`motn corpus DIR`): its manifest describes its files, its expected
dumps and samples are what the library computes, every file round-trips, and the JavaScript
parser generated from motn.ksy passes the whole suite (tools/dump.js)."""
from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai import export, generate, to_bytes
from motn_kaitai.cli import main
from motn_kaitai.synth.conformance import DAMAGES, write_suite
from motn_kaitai.output import OutputError
from motn_kaitai.writer import rebuild

from spec_model import model_from_spec
from test_js import ERROR_FIELD, assert_same, js_dump, node, per_entry  # noqa: F401 (node: a fixture)


@pytest.fixture(scope="module")
def suite(tmp_path_factory) -> tuple[Path, dict]:
    """The suite as `motn corpus` writes it."""
    root = tmp_path_factory.mktemp("conformance") / "suite"
    assert main(["corpus", str(root)]) == 0
    return root, json.loads((root / "manifest.json").read_text())


def test_manifest_describes_every_file(suite):
    root, manifest = suite
    files = manifest["files"]
    assert {f["profile"] for f in files} == {"coverage", "realistic", "damaged"}
    listed = {f["file"] for f in files} | {f["dump"] for f in files} \
        | {f["samples"] for f in files if "samples" in f} | {"manifest.json", "README.md"}
    assert listed == {p.name for p in root.iterdir()}
    for f in files:
        data = (root / f["file"]).read_bytes()
        assert f["bytes"] == len(data) and f["sha256"] == hashlib.sha256(data).hexdigest()
        dump_text = (root / f["dump"]).read_bytes()
        assert f["dump_sha256"] == hashlib.sha256(dump_text).hexdigest()
        motn = motn_kaitai.load(data)
        assert f["sequences"] == len(motn.sequences)
        with np.errstate(invalid="ignore", over="ignore"):
            assert json.loads(dump_text) == json.loads(export.to_json(export.dump_dict(motn)))
        assert f["exercises"]
    cov = next(f for f in files if f["file"] == "coverage-0.motn")
    assert "63 distinct channel masks" in cov["exercises"]
    assert any(e.startswith("frame counts 1..32767") for e in cov["exercises"])
    real = next(f for f in files if f["file"] == "realistic-3.motn")
    assert any("mirrored" in e for e in real["exercises"]) and real["seed"] == 3
    assert {tuple(f["damaged_sequences"].items()) for f in files if f["profile"] == "damaged"} \
        == {(("DAMAGED", spec_field),) for _, spec_field, _ in DAMAGES}
    assert "Checking a reader" in (root / "README.md").read_text()


def test_suite_is_reproducible(suite):
    _, manifest = suite
    entry = next(f for f in manifest["files"] if f["file"] == "realistic-1.motn")
    data = to_bytes(generate(1, profile="realistic", sequences=entry["arguments"]["sequences"]))
    assert hashlib.sha256(data).hexdigest() == entry["sha256"]


def test_samples_are_the_librarys_curves(suite):
    root, manifest = suite
    with_samples = [f for f in manifest["files"] if "samples" in f]
    assert {f["profile"] for f in with_samples} == {"coverage", "realistic"}
    for f in with_samples:
        motn = motn_kaitai.load(root / f["file"])
        doc = json.loads((root / f["samples"]).read_text())
        assert doc["code0"] == "zero" and doc["unit"] == "rad" and doc["sequences"]
        for s in doc["sequences"]:
            seq = motn[s["name"]]
            assert s["index"] == seq.index and s["frame_count"] == seq.frame_count
            values = np.array([t["values"] for t in s["tracks"]])
            assert values.shape == (len(seq.tracks), seq.frame_count)
            np.testing.assert_array_equal(values, seq.sample())


def test_every_file_round_trips(suite):
    """Valid files: writer from the library's model and from the generated parser's model;
    damaged files: the lenient rebuild."""
    root, manifest = suite
    for f in manifest["files"]:
        data = (root / f["file"]).read_bytes()
        if f["damaged_sequences"]:
            assert rebuild(data, root.parent / "rebuilt.motn") == data, f["file"]
        else:
            assert to_bytes(motn_kaitai.load(data)) == data, f["file"]
            assert to_bytes(model_from_spec(data)) == data, f["file"]


def test_every_dump_packs_back_to_its_file(suite):
    """`motn pack` of each expected dump gives the file's bytes (dump -> writer round trip)."""
    from motn_kaitai.export.pack import pack_text
    root, manifest = suite
    for f in manifest["files"]:
        assert pack_text((root / f["dump"]).read_bytes()) == (root / f["file"]).read_bytes(), \
            f["file"]


def test_javascript_parser_passes_the_suite(node, suite):
    root, manifest = suite
    for f in manifest["files"]:
        js = js_dump(node, root / f["file"])
        expected = json.loads((root / f["dump"]).read_text())
        assert_same(js, per_entry(expected))
        failed = {s["name"]: ERROR_FIELD.search(s["error"]).group(1)
                  for s in js["sequences"] if "error" in s}
        assert failed == f["damaged_sequences"], f["file"]


def test_corpus_refuses_a_non_empty_directory(tmp_path, capsys):
    (tmp_path / "keep.txt").write_text("mine")
    assert main(["corpus", str(tmp_path)]) == 2
    assert "not empty" in capsys.readouterr().err
    assert [p.name for p in tmp_path.iterdir()] == ["keep.txt"]
    with pytest.raises(OutputError, match="not a directory"):  # an output problem, not bad data
        write_suite(tmp_path / "keep.txt")
