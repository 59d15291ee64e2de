"""`walker hexapod ...` (being written)."""
from __future__ import annotations


def register(sub) -> None:
    """Add the `hexapod` subcommand."""
