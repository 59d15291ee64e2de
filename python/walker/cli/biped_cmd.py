"""`walker biped {gait,periodic,torques}` (being written)."""
from __future__ import annotations


def register(sub) -> None:
    """Add the `biped` subcommand."""
