"""The docs' examples run, so they cannot go stale (issue 25, points 15-17).

Every line of a ```sh block in docs/*.md that runs ``motn`` (or ``python -m motn_kaitai``)
is run in a scratch directory with ``motion.bin`` standing for the real file; a line that
runs a tool or a test names one that exists (they rewrite files or run for minutes, so
they are not run here: tools/ have their own tests). Every ```python block runs. The
figures and names the docs state about the real file are checked against it."""
from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from motn_kaitai import load, sample_path

from cli_files import ROOT, motn

DOCS = sorted((ROOT / "docs").glob("*.md"))
REAL_NAMES = ("../shared/corpus/motion.bin", "motion.bin")


def _blocks(lang: str) -> list[tuple[str, int, str]]:
    """(doc name, block number, text) of each fenced block of ``lang`` in docs/."""
    out = []
    for doc in DOCS:
        text = doc.read_text()
        for n, block in enumerate(text.split(f"```{lang}\n")[1:]):
            out.append((doc.name, n, block.split("```", 1)[0]))
    return out


def _sh_lines() -> list[tuple[str, str]]:
    lines = []
    for doc, _, block in _blocks("sh"):
        for line in block.splitlines():
            command = re.sub(r"\s+#(?![^']*'\)).*$", "", line).strip()  # a trailing comment
            if command:
                lines.append((doc, command))
    return lines


def _runs_motn(command: str) -> bool:
    first = shlex.split(command)[0]
    return first == "motn" or command.startswith("python -m motn_kaitai")


_SCRATCH: dict[str, tuple[Path, dict]] = {}


@pytest.fixture()
def scratch(tmp_path_factory, doc) -> tuple[Path, dict]:
    """A scratch directory with ``motn`` on PATH (this checkout's), one per doc and shared
    by its examples, so that a later line can read what an earlier one wrote."""
    if doc in _SCRATCH:
        return _SCRATCH[doc]
    d = tmp_path_factory.mktemp("examples")
    bin_dir = d / "bin"
    bin_dir.mkdir()
    wrapper = bin_dir / "motn"
    wrapper.write_text(f"#!/bin/sh\nexec {sys.executable} -m motn_kaitai \"$@\"\n")
    wrapper.chmod(0o755)
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PATH": f"{bin_dir}:{os.environ['PATH']}"}
    env.pop("MOTN_PROGRESS", None)
    work = d / "work"
    work.mkdir()
    _SCRATCH[doc] = work, env
    return work, env


def _with_real_file(command: str, real: str) -> str:
    for name in REAL_NAMES:
        command = re.sub(rf"(?<![\w/.-]){re.escape(name)}\b", real, command)
    return command.replace("python ", f"{sys.executable} ", 1) if command.startswith("python ") \
        else command


@pytest.mark.parametrize("doc,command", [c for c in _sh_lines() if _runs_motn(c[1])],
                         ids=[f"{d}: {c}" for d, c in _sh_lines() if _runs_motn(c)])
def test_motn_examples_run(doc, command, scratch, request):
    work, env = scratch
    if "plot" in command.split():
        pytest.importorskip("matplotlib")
    real = str(request.getfixturevalue("real_path")) if any(n in command for n in REAL_NAMES) else ""
    r = subprocess.run(["/bin/bash", "-o", "pipefail", "-c", _with_real_file(command, real)],
                       cwd=work, env=env, capture_output=True, text=True, timeout=300,
                       stdin=subprocess.DEVNULL)
    # `| head` may stop a writer early (SIGPIPE, 141), which is the point of the example
    ok = r.returncode == 0 or (r.returncode == 141 and "| head" in command)
    assert ok, f"{doc}: `{command}` exited {r.returncode}: {r.stderr[-2000:]}"
    assert "Traceback" not in r.stderr


@pytest.mark.parametrize("doc,command", [c for c in _sh_lines() if not _runs_motn(c[1])],
                         ids=[f"{d}: {c}" for d, c in _sh_lines() if not _runs_motn(c)])
def test_other_examples_name_what_exists(doc, command):
    words = shlex.split(command)
    if words[0].startswith("tools/"):
        tool = ROOT / words[0]
        assert tool.is_file() and os.access(tool, os.X_OK), f"{doc}: {words[0]} is not a tool"
    elif words[:3] == ["python", "-m", "pytest"]:
        for w in words[3:]:
            if not w.startswith("-"):
                assert (ROOT / w.split("::")[0]).is_file(), f"{doc}: no test file {w}"
    elif words[:2] == ["pip", "install"]:  # the extras it names are the package's
        import tomllib
        extras = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
                     ["optional-dependencies"])
        for w in words[2:]:
            if w.startswith(".["):
                named = set(w[2:].rstrip("]").split(","))
                assert named <= extras, f"{doc}: no extra {sorted(named - extras)} in pyproject.toml"
    else:
        pytest.fail(f"{doc}: `{command}` is neither a motn command, a tool, a test run nor an install")


@pytest.mark.parametrize("doc,n,code", _blocks("python"), ids=[f"{d} #{n}" for d, n, _ in _blocks("python")])
def test_python_examples_run(doc, n, code, tmp_path, request):
    if "motion.bin" in code:
        real = str(request.getfixturevalue("real_path"))
        code = re.sub(r"(?<![\w/.-])motion\.bin\b", real, code)
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                       env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=300)
    assert r.returncode == 0, f"{doc} python block {n}: {r.stderr[-2000:]}"


# ------------------------------------------------------------------------- facts the docs state

def test_sequence_names_in_the_docs_exist(real_path):
    names = set(load(real_path).names) | set(load(sample_path()).names)
    for doc in [*DOCS, ROOT / "README.md"]:
        text = doc.read_text()
        for m in re.finditer(r"\b(?:A|AKI)_[A-Z0-9_]*[A-Z0-9]\b", text):
            # a prefix: --grep '^A_WALK', or a family AKI_AKI_YS{00,45,90}_R_ST, AKI_AKI_TURN045/090_L
            name, pattern = m[0], text[m.start() - 1] == "^" or text[m.end():m.end() + 1] in "{*/"
            ok = any(n.startswith(name) for n in names) if pattern else name in names
            assert ok, f"{doc.name} names {name}, which no file has"


def test_aliases_the_docs_state_are_the_files(real_path):
    f = load(real_path)
    aliases = sorted(s.name for s in f.aliases("A_WALK_L_02"))
    for doc in ("WRITING.md", "DUMP-JSON.md"):
        text = (ROOT / "docs" / doc).read_text()
        assert "A_WALK_R_02" not in text
        for line in text.splitlines():
            if "A_WALK_L_02" in line and "shared with" in line:
                assert all(a in line for a in aliases), f"{doc}: {line}"


def _stated_sizes() -> dict[str, float]:
    text = (ROOT / "docs" / "CLI.md").read_text()
    m = re.search(r"JSON dump is about ([\d.]+) MB.*?CSV ([\d.]+) MB.*?`--dashgl` ([\d.]+) MB", text,
                  re.S)
    assert m, "docs/CLI.md states the dump sizes"
    json_mb = re.search(r"whole-file dump is\s+([\d.]+) MB of compact JSON",
                        (ROOT / "docs" / "DUMP-JSON.md").read_text())
    assert json_mb, "docs/DUMP-JSON.md states the dump size"
    return {"json": float(m[1]), "csv": float(m[2]), "dashgl": float(m[3]),
            "dump-json": float(json_mb[1])}


def test_stated_dump_sizes_are_the_real_ones(real_path, tmp_path):
    stated = _stated_sizes()
    for fmt, args in (("json", []), ("csv", ["--format", "csv"]), ("dashgl", ["--dashgl"])):
        out = tmp_path / f"all.{fmt}"
        # not through motn(): it would check the 57 MB dump against the schema (test_pack does)
        r = subprocess.run([sys.executable, "-m", "motn_kaitai", "dump", str(real_path), *args,
                            "-o", str(out)], cwd=ROOT, capture_output=True, text=True, timeout=300,
                           env={**os.environ, "PYTHONPATH": str(ROOT)})
        assert r.returncode == (1 if fmt == "dashgl" else 0), r.stderr  # dashgl: per-frame kinds left out
        assert stated[fmt] == pytest.approx(out.stat().st_size / 1e6, abs=0.1), fmt
        if fmt == "json":
            assert stated["dump-json"] == pytest.approx(out.stat().st_size / 1e6, abs=0.1)


def test_csv_holds_every_kind_as_the_help_and_docs_say(tmp_path):
    sampled = next(s.name for s in load(sample_path()).sequences if s.kind == "sampled")
    r = motn("dump", sampled, "--format", "csv")
    assert r.returncode == 0 and r.stderr == ""
    assert len(r.stdout.splitlines()) > 1
    assert "sampled and prop records in CSV" not in motn("dump", "--help").stdout
    cli_md = (ROOT / "docs" / "CLI.md").read_text()
    assert "CSV and `--dashgl` hold keyframed" not in cli_md and "no csv form" not in cli_md


def test_list_tracks_of_per_frame_records_are_what_the_docs_say():
    sampled = next(s for s in load(sample_path()).sequences if s.kind == "sampled")
    row = next(line.split() for line in motn("list", "--no-header").stdout.splitlines()
               if line.split()[1] == sampled.name)
    assert int(row[5]) == len(sampled.tracks) > 0
    assert "0 for the other kinds" not in (ROOT / "docs" / "CLI.md").read_text()


# ------------------------------------------------------------------------- 16. no litter, 17. dump.js

def _untracked() -> set[str]:
    r = subprocess.run(["git", "status", "--porcelain", "--ignored", "--untracked-files=all"],
                       cwd=ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip("not a git checkout")
    return {line[3:] for line in r.stdout.splitlines() if line[:2] in ("??", "!!")}


def test_the_readme_tour_leaves_nothing_in_the_checkout(real_path):
    before = _untracked()
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "readme-tour"), "--check"], cwd=ROOT,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode in (0, 1), r.stderr
    new = {p for p in _untracked() - before if "__pycache__" not in p and ".pytest_cache" not in p}
    assert not new


def test_building_a_wheel_leaves_no_build_folder(tmp_path):
    """As ``pip install .`` builds it (in an isolated environment with the declared
    build requirements), in a copy of the checkout's tracked files."""
    copy = tmp_path / "src"
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True).stdout
    if not files:
        pytest.skip("not a git checkout")
    for name in files.splitlines():
        target = copy / name
        target.parent.mkdir(parents=True, exist_ok=True)
        if (ROOT / name).is_file():
            target.write_bytes((ROOT / name).read_bytes())
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w",
                        str(tmp_path / "wheels"), str(copy)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert list((tmp_path / "wheels").glob("*.whl"))
    assert not (copy / "build").exists()
    assert not list(copy.glob("*.egg-info"))


def test_dump_js_says_what_it_prints():
    header = (ROOT / "tools" / "dump.js").read_text().split('"use strict"', 1)[0]
    assert "as `motn dump" not in header
    assert "sequences" in header and "frame, flags, words" in header
