"""Synthetic MOTN files: the seeded generator (coverage and realistic profiles), the
statistics a realistic file is drawn from, and the conformance suite (``motn corpus``)."""
from .generator import generate, sample_path

__all__ = ["generate", "sample_path"]
