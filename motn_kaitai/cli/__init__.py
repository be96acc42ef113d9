"""The ``motn`` command line (``motn = "motn_kaitai.cli:main"``); see :mod:`motn_kaitai.cli.main`."""
from .main import build_parser, main


__all__ = ["build_parser", "main"]
