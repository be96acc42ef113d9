"""Build the conformance drivers of tools/parsers/ on first use (tools/parse, tools/spec-rebuild).

Everything built goes to tools/parsers/build/ (ignored by git): the JVM compiler's class
path, the Java and Go parsers generated from motn.ksy, the compiled drivers and the spec-path
table. A build is redone when motn.ksy, a driver's sources or its build files change (a
stamp of their sha256 beside it). Nothing generated is committed: generated/ holds the two
targets the library and its tests import (Python, JavaScript) and is checked fresh in CI;
the Java and Go parsers are made in seconds by the pinned compiler, so committing them would
only add two more files that could go stale.

The JVM build of the compiler (io.kaitai:kaitai-struct-compiler_2.13:0.11, pinned in
ksc-jvm/pom.xml) generates Java and Go here: the npm build (tools/ksc.js) makes the very
same Java but cannot name a Go package (its Go output has no `package` clause), and only
the JVM build has `--read-write` (tools/spec-rebuild).
"""
from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
BUILD = HERE / "build"
SPEC = ROOT / "motn.ksy"
FIELDS = BUILD / "fields.tsv"


class BuildError(Exception):
    """A toolchain is missing or a build step failed (the message says which)."""


def _run(cmd: list[str], cwd: Path | None = None, env: dict[str, str] | None = None) -> str:
    if shutil.which(cmd[0]) is None:
        raise BuildError(f"`{cmd[0]}` is not installed (needed to build the {cmd[0]} driver)")
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True,
                          env={**os.environ, **(env or {})})
    if proc.returncode != 0:
        raise BuildError(f"{' '.join(cmd)} failed (exit {proc.returncode}):\n"
                         f"{proc.stdout[-3000:]}{proc.stderr[-3000:]}")
    return proc.stdout


def _stamp(*paths: Path) -> str:
    digest = hashlib.sha256()
    for path in paths:
        for file in sorted(path.rglob("*")) if path.is_dir() else [path]:
            if file.is_file():
                digest.update(str(file.relative_to(ROOT)).encode() + b"\0" + file.read_bytes())
    return digest.hexdigest()


def _fresh(out: Path, stamp: str) -> bool:
    marker = out / "stamp"
    return marker.is_file() and marker.read_text() == stamp


def _mark(out: Path, stamp: str) -> None:
    (out / "stamp").write_text(stamp)


def mvn(pom: Path, *goals: str) -> str:
    """Run Maven in batch mode, quietly (its downloads go to the local repository)."""
    return _run(["mvn", "-q", "-B", "-f", str(pom), *goals])


def ksc_jvm_classpath() -> str:
    """The class path of the pinned JVM compiler (resolved from Maven Central once)."""
    pom = HERE / "ksc-jvm" / "pom.xml"
    out = BUILD / "ksc-jvm"
    stamp = _stamp(pom)
    cp_file = out / "classpath"
    if not (_fresh(out, stamp) and cp_file.is_file()):
        out.mkdir(parents=True, exist_ok=True)
        mvn(pom, "dependency:build-classpath", f"-Dmdep.outputFile={cp_file}")
        _mark(out, stamp)
    return cp_file.read_text().strip()


def ksc_jvm(*args: str) -> None:
    """Run the JVM compiler (`java io.kaitai.struct.JavaMain ARGS... motn.ksy`)."""
    _run(["java", "-cp", ksc_jvm_classpath(), "io.kaitai.struct.JavaMain", *args, str(SPEC)])


def fields_table() -> Path:
    """spec path -> field name, one per line, for every seq attribute and instance of
    motn.ksy (the drivers name a validation error's field with it)."""
    sys.path.insert(0, str(ROOT))
    from motn_kaitai import spec
    rows = []

    def walk(node: dict, prefix: str, names: list[str]) -> None:
        for i, attr in enumerate(node.get("seq", [])):
            rows.append((f"{prefix}/seq/{i}", ".".join(names + [attr["id"]])))
        for name in node.get("instances", {}):
            rows.append((f"{prefix}/instances/{name}", ".".join(names + [name])))
        for name, sub in node.get("types", {}).items():
            walk(sub, f"{prefix}/types/{name}", [name])

    walk(spec.ksy(), "", [])
    BUILD.mkdir(parents=True, exist_ok=True)
    text = "".join(f"{p}\t{n}\n" for p, n in rows)
    if not FIELDS.is_file() or FIELDS.read_text() != text:
        FIELDS.write_text(text)
    return FIELDS


def java_driver(read_write: bool = False) -> list[str]:
    """Build the Java driver (SpecDump, or SpecRebuild with read_write) and return the
    command that runs it, less its arguments."""
    project = HERE / "java"
    name = "java-rw" if read_write else "java"
    sources = project / "src" / ("rw" if read_write else "main") / "java"
    out = BUILD / name
    stamp = _stamp(SPEC, project / "pom.xml", sources, HERE / "ksc-jvm" / "pom.xml")
    cp_file = out / "classpath"
    if not (_fresh(out, stamp) and cp_file.is_file()):
        shutil.rmtree(out, ignore_errors=True)
        (out / "generated").mkdir(parents=True)
        ksc_jvm("-t", "java", *(["--read-write"] if read_write else []), "-d", str(out / "generated"))
        mvn(project / "pom.xml", f"-Dmotn.build={out}", f"-Dmotn.sources={sources}",
            "compile", "dependency:build-classpath", f"-Dmdep.outputFile={cp_file}")
        _mark(out, stamp)
    cp = f"{out / 'target' / 'classes'}{os.pathsep}{cp_file.read_text().strip()}"
    main = "SpecRebuild" if read_write else "SpecDump"
    return ["java", "-Xss16m", "-cp", cp, main]


def python_rw_module() -> Path:
    """Generate the read-write Python parser (JVM compiler, --read-write) and return its path."""
    out = BUILD / "python-rw"
    stamp = _stamp(SPEC, HERE / "ksc-jvm" / "pom.xml")
    module = out / "motn.py"
    if not (_fresh(out, stamp) and module.is_file()):
        shutil.rmtree(out, ignore_errors=True)
        out.mkdir(parents=True)
        ksc_jvm("-t", "python", "--read-write", "-d", str(out))
        _mark(out, stamp)
    return module


def rebuild_driver(lang: str) -> list[str]:
    """The command that reads FILE with LANG's read-write generated code and writes it back
    with the generated serializer (append FILE OUT), building it first."""
    if lang == "python":
        return [sys.executable, str(HERE / "python" / "spec_rebuild.py"), str(python_rw_module())]
    if lang == "java":
        return java_driver(read_write=True)
    raise BuildError(f"no read-write code for {lang!r}: the compiler's --read-write mode "
                     "serves Python and Java only")


REBUILD_LANGUAGES = ("python", "java")


def go_driver() -> list[str]:
    """Build the Go driver and return the command that runs it, less its arguments."""
    module = HERE / "go"
    out = BUILD / "go"
    stamp = _stamp(SPEC, module, HERE / "ksc-jvm" / "pom.xml")
    exe = out / "spec-dump"
    if not (_fresh(out, stamp) and exe.is_file()):
        shutil.rmtree(out, ignore_errors=True)
        src = out / "src"
        src.mkdir(parents=True)
        for file in ("go.mod", "go.sum", "main.go"):
            shutil.copy2(module / file, src / file)
        shutil.copytree(module / "fixtypes", src / "fixtypes")
        ksc_jvm("-t", "go", "--go-package", "motn", "-d", str(src))
        # compiler 0.11's Go output does not compile as it is: integer conversions only
        (out / "fixtypes.log").write_text(_run(["go", "run", "./fixtypes", "motn/motn.go"], cwd=src))
        _run(["go", "build", "-o", str(exe), "."], cwd=src)
        _mark(out, stamp)
    return [str(exe)]


def driver(lang: str) -> list[str]:
    """The command that prints the spec-level dump of a file with LANG's generated parser
    (append the file), building it first where needed."""
    if lang == "python":
        return [sys.executable, str(HERE / "python" / "spec_dump.py")]
    if lang == "javascript":
        return ["node", str(HERE / "javascript" / "spec_dump.js")]
    if lang == "java":
        return [*java_driver(), str(fields_table())]
    if lang == "go":
        return [*go_driver(), str(fields_table())]
    raise BuildError(f"unknown language {lang!r} (python, javascript, java, go)")


LANGUAGES = ("python", "javascript", "java", "go")
