"""Every ``motn`` option that mirrors a Python API argument has the API's default
(python-soundfile's test_argspec.py is the model): a command and the call it wraps must not
drift apart. A new option that mirrors an API argument goes into MIRRORS."""
from __future__ import annotations

import argparse
import inspect

import pytest

from motn_kaitai import Sequence, plot
from motn_kaitai.cli import build_parser
from motn_kaitai.export import csv_chunks, dump_dict, gltf, pack
from motn_kaitai.synth import conformance, generator

#: (command, option dest, the API callable, its parameter)
MIRRORS = [
    ("info", "unit", Sequence.sample, "unit"),
    ("dump", "unit", dump_dict, "unit"),
    ("dump", "unit", csv_chunks, "unit"),
    ("sample", "unit", Sequence.sample, "unit"),
    ("sample", "half", Sequence.sample, "half"),
    ("export", "half", gltf.sequence_motion, "half"),
    ("plot", "unit", plot.render, "unit"),
    ("plot", "dpi", plot.render, "dpi"),
    ("pack", "strict", pack.pack_text_with_source, "strict"),
    ("generate", "profile", generator.generate, "profile"),
    ("generate", "sequences", generator.generate, "sequences"),
    ("generate", "target_size", generator.generate, "target_size"),
    ("corpus", "force", conformance.write_suite, "force"),
]


def _subparsers() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(action.choices)


def _cli_default(command: str, dest: str):
    sub = _subparsers()[command]
    for action in sub._actions:
        if action.dest == dest:
            return action.default
    raise AssertionError(f"motn {command} has no option for {dest!r}")


@pytest.mark.parametrize("command,dest,func,param", MIRRORS,
                         ids=[f"{c}-{d}-{f.__qualname__}" for c, d, f, _ in MIRRORS])
def test_cli_default_is_the_api_default(command, dest, func, param):
    api_default = inspect.signature(func).parameters[param].default
    assert api_default is not inspect.Parameter.empty, f"{func.__qualname__}({param}) has no default"
    assert _cli_default(command, dest) == api_default


def test_every_unit_option_is_listed():
    """A command with --unit mirrors an API unit default: it must be in MIRRORS."""
    with_unit = {name for name, sub in _subparsers().items()
                 if any(a.dest == "unit" for a in sub._actions)}
    assert with_unit == {c for c, d, _, _ in MIRRORS if d == "unit"}
