"""Where the game's real motion.bin is, for tests and tools (it never ships with the project,
and the package does not know where it lives). Tools put ``tests/`` on ``sys.path`` to use it."""
from __future__ import annotations

import os
from pathlib import Path

#: Environment variable that overrides the path of the real file.
REAL_FILE_ENV = "MOTN_REAL_FILE"
#: Size of the retail motion.bin, to tell it from another file by mistake.
REAL_FILE_SIZE = 1_826_800


def real_file_path() -> Path:
    """The path of the real motion.bin: ``$MOTN_REAL_FILE``, else
    ``../shared/corpus/motion.bin`` beside the source checkout."""
    override = os.environ.get(REAL_FILE_ENV)
    if override:
        return Path(override)
    return Path(__file__).resolve().parent.parent.parent / "shared" / "corpus" / "motion.bin"
