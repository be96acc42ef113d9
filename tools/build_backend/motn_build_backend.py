"""The package's build backend: setuptools', tidied up after itself.

``pip install .`` builds a wheel in the source tree, and setuptools leaves its
scratch there (``build/``, ``motn_kaitai.egg-info/``). This backend is
``setuptools.build_meta`` with one change: what a wheel or sdist build creates
in the tree and did not find there is removed when the build ends, so
installing leaves the checkout as it was. Editable installs are setuptools'
own (their ``.egg-info`` is what the installed package's metadata points at).
"""
from __future__ import annotations

import shutil
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from setuptools import build_meta as _setuptools
from setuptools.build_meta import *  # noqa: F403 (every hook this module does not change)

#: What a build writes into the source tree (the current directory during a build).
_SCRATCH = ("build", "motn_kaitai.egg-info")


@contextmanager
def _tidy() -> Iterator[None]:
    """Remove the scratch folders a build makes, keeping any that were there before."""
    new = [name for name in _SCRATCH if not Path(name).exists()]
    try:
        yield
    finally:
        for name in new:
            shutil.rmtree(name, ignore_errors=True)


def _tidied(hook: Callable[..., Any]) -> Callable[..., Any]:
    def run(*args: Any, **kwargs: Any) -> Any:
        with _tidy():
            return hook(*args, **kwargs)
    run.__name__ = hook.__name__
    run.__doc__ = hook.__doc__
    return run


build_wheel = _tidied(_setuptools.build_wheel)
build_sdist = _tidied(_setuptools.build_sdist)
prepare_metadata_for_build_wheel = _tidied(_setuptools.prepare_metadata_for_build_wheel)
get_requires_for_build_wheel = _tidied(_setuptools.get_requires_for_build_wheel)
get_requires_for_build_sdist = _tidied(_setuptools.get_requires_for_build_sdist)
