"""What every ``walker`` subcommand shares: exit codes, option parsing (ranges, lists),
the ``--json`` / ``--csv`` outputs, the figure options (``--plot FILE``, ``--force``,
``--xlim a:b``, ``--ylim a:b``), the model option and the progress bar.

Figures are written with :func:`walker.plot.save`, which marks the file as walker's in its
metadata (PNG ``Software``, PDF/SVG ``Creator``: ``walker <version> (walker.plot.save)``).
An existing file without that mark is not overwritten unless ``--force`` is given.

Exit codes: 0 ok, 1 the computation failed (:class:`walker.NumericalError`,
:class:`walker.SolverError`), 2 bad input (an option, a model file key or an argument the
library rejects: :class:`walker.InvalidArgumentError`, :class:`CliError`).
"""
from __future__ import annotations

import argparse
import csv
import io
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Sequence

import numpy as np

EXIT_OK = 0
EXIT_FAILED = 1
EXIT_BAD_INPUT = 2


class CliError(ValueError):
    """Bad command-line input; the message names the option (exit code 2)."""


def _number(text: str, option: str) -> float:
    try:
        x = float(text)
    except ValueError:
        raise CliError(f"{option}: '{text}' is not a number") from None
    if not math.isfinite(x):
        raise CliError(f"{option}: '{text}' is not finite")
    return x


def _count(text: str, option: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise CliError(f"{option}: point count '{text}' is not an integer") from None
    if n < 1:
        raise CliError(f"{option}: point count must be at least 1, got {n}")
    if n > 10_000_000:
        raise CliError(f"{option}: point count {n} is too large (at most 10^7)")
    return n


def parse_range(text: str, option: str = "range") -> np.ndarray:
    """Values from the command-line range syntax.

    ``a:b:n``      n equally spaced values from a to b, both included (numpy.linspace);
    ``log:a:b:n``  n logarithmically spaced values from a to b (numpy.geomspace; a, b > 0);
    ``x,y,z``      the listed values; ``x`` one value.
    """
    s = text.strip()
    if not s:
        raise CliError(f"{option}: empty value")
    if s.startswith("log:"):
        parts = s[4:].split(":")
        if len(parts) != 3:
            raise CliError(f"{option}: '{text}' is not log:start:stop:count")
        a, b = _number(parts[0], option), _number(parts[1], option)
        n = _count(parts[2], option)
        if a <= 0 or b <= 0:
            raise CliError(f"{option}: a logarithmic range needs positive ends, got {a:g} and {b:g}")
        return np.geomspace(a, b, n)
    if ":" in s:
        parts = s.split(":")
        if len(parts) != 3:
            raise CliError(f"{option}: '{text}' is not start:stop:count")
        a, b = _number(parts[0], option), _number(parts[1], option)
        return np.linspace(a, b, _count(parts[2], option))
    return np.array([_number(p, option) for p in s.split(",")])


def parse_interval(text: str, option: str) -> tuple:
    """``a:b`` with a < b (a parameter interval)."""
    parts = text.split(":")
    if len(parts) != 2:
        raise CliError(f"{option}: '{text}' is not start:stop")
    a, b = _number(parts[0], option), _number(parts[1], option)
    if not a < b:
        raise CliError(f"{option}: the interval needs start < stop, got {a:g}:{b:g}")
    return a, b


def increasing(values: np.ndarray, option: str) -> np.ndarray:
    if values.size >= 2 and not np.all(np.diff(values) > 0):
        raise CliError(f"{option}: values must be strictly increasing")
    return values


@dataclass
class Table:
    """A command's result: named columns of numbers or strings, plus scalar facts."""

    columns: List[str]
    rows: List[List[Any]] = field(default_factory=list)
    meta: Dict[str, Any] = field(default_factory=dict)
    title: str = ""

    def records(self) -> List[Dict[str, Any]]:
        return [dict(zip(self.columns, r)) for r in self.rows]


def _plain(x: Any) -> Any:
    """JSON-ready value: numpy scalars to Python, non-finite floats to None."""
    if isinstance(x, (np.floating, float)):
        x = float(x)
        return x if math.isfinite(x) else None
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (np.bool_,)):
        return bool(x)
    if isinstance(x, np.ndarray):
        return [_plain(v) for v in x.tolist()]
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    return x


def _text_cell(x: Any) -> str:
    if isinstance(x, (float, np.floating)):
        return f"{float(x):.10g}"
    return str(x)


FIGURE_NOTE = ("An existing FILE is overwritten only if walker wrote it (walker.plot.save marks "
               "its figures in the file's metadata: PNG Software, PDF/SVG Creator 'walker "
               "<version> (walker.plot.save)') or with --force.")


def add_figure_options(p: argparse.ArgumentParser, what: str = "also draw the result into FILE",
                       limits: bool = True) -> None:
    """--plot FILE, --force and (with `limits`) --xlim a:b, --ylim a:b."""
    p.add_argument("--plot", metavar="FILE", default=None,
                   help=f"{what} (.png, .pdf or .svg). " + FIGURE_NOTE)
    p.add_argument("--force", action="store_true",
                   help="let --plot overwrite an existing file that walker did not write")
    if limits:
        p.add_argument("--xlim", metavar="A:B", default=None,
                       help="x-axis range of the figure's axes (a negative start needs the = form: "
                            "--xlim=-60:5)")
        p.add_argument("--ylim", metavar="A:B", default=None, help="y-axis range of the figure's axes")


def add_output_options(p: argparse.ArgumentParser, plot: bool = True) -> None:
    g = p.add_mutually_exclusive_group()
    g.add_argument("--json", action="store_true", help="print the result as JSON (for scripts)")
    g.add_argument("--csv", action="store_true", help="print the result rows as CSV (for scripts)")
    if plot:
        add_figure_options(p)


def figure_limits(args: argparse.Namespace) -> tuple:
    """(xlim, ylim) from --xlim/--ylim: each None or a (low, high) pair."""
    out = []
    for opt in ("xlim", "ylim"):
        text = getattr(args, opt, None)
        out.append(None if text is None else parse_interval(text, f"--{opt}"))
    return tuple(out)


def apply_limits(fig, args: argparse.Namespace) -> None:
    """Set --xlim/--ylim on every axes of `fig` (a Figure or an Axes) but its colour bars."""
    from matplotlib.axes import Axes

    xl, yl = figure_limits(args)
    for ax in ([fig] if isinstance(fig, Axes) else fig.axes):
        if ax.get_label() == "<colorbar>":
            continue
        if xl is not None:
            ax.set_xlim(*xl)
        if yl is not None:
            ax.set_ylim(*yl)


def emit(table: Table, args: argparse.Namespace, out=None) -> None:
    """Print `table` as JSON (meta + records), CSV (header + rows) or an aligned text table."""
    out = out or sys.stdout
    if getattr(args, "json", False):
        doc = {"title": table.title, "meta": _plain(table.meta), "columns": table.columns,
               "rows": [_plain(r) for r in table.rows]}
        out.write(json.dumps(doc, indent=1, allow_nan=False) + "\n")
        return
    if getattr(args, "csv", False):
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(table.columns)
        for r in table.rows:
            w.writerow(["" if v is None else (repr(float(v)) if isinstance(v, (float, np.floating)) else v)
                        for v in r])
        out.write(buf.getvalue())
        return
    if table.title:
        out.write(table.title + "\n")
    for k, v in table.meta.items():
        out.write(f"  {k}: {_text_cell(v) if not isinstance(v, (list, tuple)) else ', '.join(map(_text_cell, v))}\n")
    if table.rows:
        cells = [table.columns] + [[_text_cell(v) for v in r] for r in table.rows]
        widths = [max(len(row[i]) for row in cells) for i in range(len(table.columns))]
        for j, row in enumerate(cells):
            out.write("  ".join(c.rjust(w) for c, w in zip(row, widths)) + "\n")
            if j == 0:
                out.write("  ".join("-" * w for w in widths) + "\n")


def check_figure_path(path: str, option: str = "--plot", force: bool = True) -> Path:
    """A figure file name walker can write (checked before the computation starts); unless
    `force`, an existing file must be a figure walker wrote (:func:`walker.plot.save`'s
    metadata mark)."""
    p = Path(path)
    if p.suffix.lower() not in (".png", ".pdf", ".svg"):
        raise CliError(f"{option}: '{path}' must end in .png, .pdf or .svg")
    try:
        is_dir = p.parent.is_dir()
    except OSError as exc:  # e.g. a name too long for the file system
        raise CliError(f"{option}: cannot use '{path}': {exc.strerror or exc}") from None
    if not is_dir:
        raise CliError(f"{option}: directory '{p.parent}' does not exist")
    import os

    if not os.access(p.parent, os.W_OK):
        raise CliError(f"{option}: directory '{p.parent}' is not writable")
    try:
        if p.is_dir():
            raise CliError(f"{option}: '{path}' is a directory")
        if not force and p.exists():
            from ..plot import _written_by_walker

            if not _written_by_walker(p):
                raise CliError(f"{option}: '{path}' exists and was not written by walker; "
                               "give --force to overwrite it (or choose another file name)")
    except OSError as exc:  # e.g. a file name too long for the file system
        raise CliError(f"{option}: cannot use '{path}': {exc.strerror or exc}") from None
    return p


def require_figure_path(args: argparse.Namespace) -> Path:
    """--plot of a command whose only output is the figure: required, checked like any --plot."""
    if not args.plot:
        raise CliError("--plot: required: the figure file to write (.png, .pdf or .svg), "
                       "e.g. --plot maps.png")
    return check_figure_path(args.plot, "--plot", force=args.force)


def save_figure(fig, path: str, option: str = "--plot") -> Path:
    """Write `fig` (a Figure or an Axes' figure) with :func:`walker.plot.save` (marked as
    walker's). The overwrite check (--force) happened before the computation."""
    from .. import plot

    p = check_figure_path(path, option)
    try:
        plot.save(fig, p, dpi=120)
    except OSError as exc:  # the file itself: name too long, permission, disk full
        raise CliError(f"{option}: cannot write '{path}': {exc.strerror or exc}") from None
    print(f"figure written to {p}", file=sys.stderr)
    return p


class Progress:
    """A progress bar on stderr (tqdm); silent when stderr is not a terminal."""

    def __init__(self, desc: str, total: Optional[int] = None, unit: str = "step") -> None:
        from tqdm import tqdm

        self._bar = tqdm(total=total, desc=desc, unit=unit, disable=None, file=sys.stderr,
                         leave=False, dynamic_ncols=True)

    def update(self, n: int = 1, note: Optional[str] = None) -> None:
        if note is not None:
            self._bar.set_postfix_str(note, refresh=False)
        self._bar.update(n)

    def points(self):
        """A (done, total) callback for walker's long computations."""
        def callback(done, total=None):
            if total is None:
                self._bar.set_postfix_str(str(done))
                return
            if self._bar.total != total:
                self._bar.reset(total=total)
            self._bar.n = done
            self._bar.refresh()
        return callback

    def close(self) -> None:
        self._bar.close()

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def is_bad_input(exc: BaseException) -> bool:
    """Bad input (exit 2) or a failed computation (exit 1)."""
    from .. import InvalidArgumentError

    if isinstance(exc, (CliError, InvalidArgumentError)):
        return True
    # Plain ValueErrors come from argument checks in the Python layer (numpy conversions,
    # model files); RuntimeErrors (NumericalError, SolverError) are failed computations.
    return isinstance(exc, ValueError) and not isinstance(exc, RuntimeError)


def check_positive(x: float, option: str) -> float:
    if not (math.isfinite(x) and x > 0):
        raise CliError(f"{option}: must be a positive number, got {x:g}")
    return x


def one_of(values: Iterable[str]) -> str:
    return ", ".join(sorted(values))


def seq(values: Sequence[float]) -> str:
    return ", ".join(f"{v:g}" for v in values)
