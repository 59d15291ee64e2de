"""The ``walker`` command (console script; ``python -m walker`` too).

``walker reproduce`` is the project's main job (``make demo``): it computes the values the two
papers print and writes the reproduction report. ``walker hexapod ...`` and
``walker biped ...`` analyse a user's own machine (``--model msu`` or ``--model FILE.toml``),
``walker plot ...`` draws single figures. Exit codes: 0 ok, 1 the computation failed, 2 bad
input (the message names the option or the model file key).
"""
from __future__ import annotations

import argparse
import sys
from typing import Optional, Sequence

from .. import __version__
from .common import EXIT_BAD_INPUT, EXIT_FAILED, CliError, check_figure_path, is_bad_input
from .reproduce import (  # noqa: F401  (the report's building blocks, used by tests)
    DEFAULT_LEG_MASS,
    DEFAULT_SENSOR_TAU,
    SECTION4,
    SECTION4_GAINS,
    biped_report,
    biped_rows,
    locus_report,
    section4_feet,
    section4_full_model_report,
    section4_report,
    section4_rows,
)

__all__ = ["main", "build_parser", "CliError"]


def build_parser() -> argparse.ArgumentParser:
    from . import biped_cmd, hexapod_cmd, plot_cmd, reproduce

    parser = argparse.ArgumentParser(
        prog="walker", description="Dynamics and stability analysis of walking machines.",
        epilog="Ranges: a:b:n (n values from a to b), log:a:b:n (logarithmic), x,y,z (a list); "
               "a value starting with a minus sign needs the = form, e.g. --k=-3:0:31. "
               "Exit codes: 0 ok, 1 computation failed, 2 bad input.")
    parser.add_argument("--version", action="version", version=f"walker {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    reproduce.register(sub)
    plot_cmd.register(sub)
    hexapod_cmd.register(sub)
    biped_cmd.register(sub)
    return parser


def _message(exc: BaseException) -> str:
    """The error text: a model file error about the whole file (no key) reads
    "FILE: reason", not "FILE: : reason"."""
    from ..models import ModelFileError

    if isinstance(exc, ModelFileError) and not exc.key:
        return f"{exc.file}: {exc.reason}" if exc.file else exc.reason
    return str(exc)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run the command line `argv` (default sys.argv[1:]); returns the exit code."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse: --help/--version (0) or a usage error (2)
        return int(exc.code or 0)
    try:
        if getattr(args, "plot", None):
            check_figure_path(args.plot, force=getattr(args, "force", False))
        return int(args.func(args))
    except KeyboardInterrupt:
        print("walker: interrupted", file=sys.stderr)
        return 130
    except (ValueError, RuntimeError) as exc:
        code = EXIT_BAD_INPUT if is_bad_input(exc) else EXIT_FAILED
        kind = "bad input" if code == EXIT_BAD_INPUT else "computation failed"
        print(f"walker: {kind}: {_message(exc)}", file=sys.stderr)
        return code
    except ImportError as exc:  # an optional dependency is missing: its message names the extra
        hint = "" if "pip install" in str(exc) else " (reinstall walker: pip install walker-dynamics)"
        print(f"walker: missing dependency: {exc}{hint}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except Exception as exc:  # a bug in walker: say so, exit 1 (WALKER_DEBUG=1 shows the traceback)
        import os
        import traceback

        if os.environ.get("WALKER_DEBUG"):
            traceback.print_exc()
        print(f"walker: internal error: {type(exc).__name__}: {exc} (please report it; "
              "WALKER_DEBUG=1 shows the traceback)", file=sys.stderr)
        return EXIT_FAILED


if __name__ == "__main__":
    raise SystemExit(main())
