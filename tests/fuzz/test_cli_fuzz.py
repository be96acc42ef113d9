"""The command line on damaged files: exit 0, 1 (some sequences damaged) or 2 with
exactly one ``motn: error: ...`` line; never a traceback (MOTN_DEBUG=1 makes an
internal error raise here instead of being reported)."""
from __future__ import annotations

import os

from hypothesis import given, strategies as st

import mutators
import properties
import seeds
from budget import fuzz_settings
import motn_kaitai
from motn_kaitai import cli

from test_fuzz import DrawChooser

SMALL = [label for label, _ in seeds.small_files()]
COMMANDS = (["list"], ["info"], ["dump", "--format", "json"], ["dump", "--format", "csv"])


@fuzz_settings(40)
@given(st.data())
def test_cli_on_mutated_files(tmp_path_factory, capsys, data):
    label = data.draw(st.sampled_from(SMALL), label="base")
    name = data.draw(st.sampled_from(sorted(mutators.MUTATORS)), label="mutator")
    m = mutators.MUTATORS[name](properties.file_map(label), DrawChooser(data))
    path = tmp_path_factory.mktemp("cli") / "damaged.motn"
    path.write_bytes(m.data)
    os.environ["MOTN_DEBUG"] = "1"
    try:
        for command in COMMANDS:
            argv = [command[0], str(path)] + command[1:]
            if command[0] == "dump":
                argv += ["-o", str(path.with_suffix(".out"))]
            rc = cli.main(argv)
            err = capsys.readouterr().err
            assert rc in (0, 1, 2), (m.description, argv, rc)
            if rc == 2:
                lines = err.strip().splitlines()
                assert len(lines) == 1 and lines[0].startswith("motn: error: "), (m.description, err)
    finally:
        del os.environ["MOTN_DEBUG"]


def test_cli_truncated_and_locally_damaged(tmp_path, capsys):
    data = dict(seeds.small_files())["struct_built"]
    path = tmp_path / "cut.motn"
    path.write_bytes(data[:100])
    assert cli.main(["list", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("motn: error: ") and "file_header.ofs_name_table" in err[0]
    fm = properties.file_map("struct_built")
    damaged = bytearray(data)
    damaged[fm.record_starts[0] + 6] = 0  # ofs_block3 of WALK_L's record (shared with WALK_R)
    path.write_bytes(bytes(damaged))
    assert cli.main(["dump", str(path), "-o", str(tmp_path / "out.json")]) == 1
    assert "WALK_L" in capsys.readouterr().err


def test_rebuild_never_claims_an_inexact_copy(tmp_path, capsys, monkeypatch):
    # Issue 15 point 6: say what differs, exit 1. The model carries its file's bytes, so
    # a difference takes a writer bug; one is simulated here.
    from motn_kaitai import writer
    data = dict(seeds.small_files())["struct_built"]
    src, out = tmp_path / "in.motn", tmp_path / "out.motn"
    src.write_bytes(data)
    assert cli.main(["rebuild", str(src), "-o", str(out)]) == 0
    assert "identical to the input" in capsys.readouterr().err
    real = writer.to_bytes
    monkeypatch.setattr(writer, "to_bytes", lambda m, strict=True: real(m, strict=strict)[:-1] + b"X")
    assert cli.main(["rebuild", str(src), "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert "identical" not in err and "differs from the input" in err
    assert f"1 of the first {len(data):,} bytes differ, the first at offset 0x{len(data) - 1:x}" in err
    try:
        writer.rebuild(src, tmp_path / "never.motn")
    except motn_kaitai.MotnError as exc:
        assert "would not be byte-identical" in str(exc)
    else:
        raise AssertionError("rebuild claimed an inexact copy")
    assert not (tmp_path / "never.motn").exists()


# --- issue 15: what a file may make the tool do (points 12-15) ---------------------------------

def _named(names: list[str]) -> bytes:
    from motn_struct import keyframed_record, motn_file
    rec = keyframed_record(4, [(0, 0x08)], [([1], [1, 1, 1], [[1], [2], [3]])])
    return motn_file([(n, 0) for n in names], [rec], extra=bytes(16))


def test_plot_never_writes_outside_the_current_folder(tmp_path, capsys, monkeypatch):
    # Issue 15 point 12: names such as ../escaped or /abs/path chose where plot wrote.
    work = tmp_path / "work"
    work.mkdir()
    path = tmp_path / "names.motn"
    victim = tmp_path / "abs"
    path.write_bytes(_named(["../escaped", str(victim / "path"), "\x1b[31mRED"]))
    monkeypatch.chdir(work)
    for i, expected in enumerate(["_escaped.png", str(victim / "path").replace("/", "_") + ".png",
                                  "__31mRED.png"]):
        assert cli.main(["plot", str(path), str(i)]) == 0, capsys.readouterr().err
        assert (work / expected).is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["names.motn", "work"]
    capsys.readouterr()
    assert cli.main(["list", str(path)]) == 0
    out = capsys.readouterr().out
    assert "\x1b" not in out and "\\x1b[31mRED" in out


def test_commands_that_do_not_write_motn_refuse_to_overwrite_the_input(tmp_path, capsys):
    # Issue 15 point 13: `motn dump F -o F` silently replaced the input with JSON.
    data = dict(seeds.small_files())["struct_built"]
    path = tmp_path / "in.motn"
    path.write_bytes(data)
    for argv in (["dump", str(path), "-o", str(path)], ["audit", str(path), "-o", str(path)],
                 ["sample", str(path), "WALK_L", "-o", str(path)],
                 ["plot", str(path), "WALK_L", "-o", str(path)]):
        assert cli.main(argv) == 2
        err = capsys.readouterr().err
        assert len(err.splitlines()) == 1 and ("overwrite the input" in err or "format" in err), err
        assert path.read_bytes() == data
    assert cli.main(["rebuild", str(path), "-o", str(path)]) == 0  # identical, so allowed
    assert path.read_bytes() == data


def test_sigterm_during_a_write_leaves_no_temporary_file(tmp_path, capsys, monkeypatch):
    # Issue 15 point 14: SIGTERM (e.g. from `timeout`) left a partial hidden temporary file.
    import signal
    from motn_kaitai import output
    data = dict(seeds.small_files())["struct_built"]
    src, out = tmp_path / "in.motn", tmp_path / "out.motn"
    src.write_bytes(data)
    real_fsync = os.fsync

    def fsync_then_terminated(fd):
        real_fsync(fd)
        os.kill(os.getpid(), signal.SIGTERM)  # arrives mid-write, before the rename

    before = signal.getsignal(signal.SIGTERM)
    monkeypatch.setattr(output.os, "fsync", fsync_then_terminated)
    try:
        assert cli.main(["rebuild", str(src), "-o", str(out)]) == 128 + signal.SIGTERM
    finally:
        signal.signal(signal.SIGTERM, before)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.motn"]


def test_long_output_names_and_a_full_disk(tmp_path, capsys, monkeypatch):
    # Issue 15 point 15: a 245-character name failed (the temporary name added 14), and a
    # full disk on stdout was an "internal error".
    import errno
    import sys
    from motn_kaitai import output
    data = dict(seeds.small_files())["struct_built"]
    src = tmp_path / "in.motn"
    src.write_bytes(data)
    out = tmp_path / ("L" * 250 + ".motn")
    assert cli.main(["rebuild", str(src), "-o", str(out)]) == 0
    assert out.read_bytes() == data
    assert len(output.temp_prefix(out)) + 8 + 4 <= 255 and ".motn-" in output.temp_prefix(out)
    capsys.readouterr()

    class Full:
        def write(self, text):
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

        def flush(self):
            pass

    monkeypatch.setattr(sys, "stdout", Full())
    assert cli.main(["list", str(src)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["motn: error: cannot write the output: No space left on device"]
