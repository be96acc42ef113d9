import json
import os
from pathlib import Path

import pytest

from corpus import REAL_FILE_ENV, real_file_path

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def real_path() -> Path:
    """Path of the game's motion.bin; skips (fails in CI) when it is absent."""
    path = real_file_path()
    if not path.is_file():
        message = (f"the real motion.bin is not at {path} "
                   f"(set {REAL_FILE_ENV} to its path to run the real-file tests)")
        if os.environ.get("CI"):
            pytest.fail(message + "; CI must not skip real-file tests")
        pytest.skip(message)
    return path


@pytest.fixture(scope="session")
def real_bytes(real_path: Path) -> bytes:
    return real_path.read_bytes()


@pytest.fixture(scope="session")
def small(tmp_path_factory) -> Path:
    """A small good file (tests/cli_files.py small_file: WALK, WALK_ALIAS, IDLE)."""
    from cli_files import small_file
    path = tmp_path_factory.mktemp("small") / "small.motn"
    path.write_bytes(small_file())
    return path


@pytest.fixture(scope="session")
def damaged(tmp_path_factory) -> Path:
    """A file with one damaged sequence (tests/cli_files.py damaged_file: WALK, BAD)."""
    from cli_files import damaged_file
    path = tmp_path_factory.mktemp("damaged") / "damaged.motn"
    path.write_bytes(damaged_file())
    return path


@pytest.fixture(autouse=True)
def _dumps_are_validated(monkeypatch):
    """Every dump a test makes in-process is validated against `motn schema` (tests/dump_check.py)."""
    from motn_kaitai import export
    from dump_check import validate

    made = export.dump_dict

    def checked(*args, **kwargs):
        doc = made(*args, **kwargs)
        if not kwargs.get("dashgl", args[2] if len(args) > 2 else False):
            # an encoded document holds pre-encoded parts: check what it writes
            validate(json.loads(export.encode_json(doc)) if kwargs.get("encoded") else doc)
        return doc

    monkeypatch.setattr(export, "dump_dict", checked)
