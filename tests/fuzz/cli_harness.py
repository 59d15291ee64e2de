"""The harness and oracle of the command-line fuzzer (tests/fuzz/fuzz_cli.py), shared with the
corpus replay test (tests/python/test_fuzz_corpus.py).

Input format (UTF-8 text; invalid bytes become U+FFFD), chosen so that corpus files are
readable reproducers:

* one argv token per line, at most MAX_TOKENS (later lines are ignored; a final newline
  ends the last token);
* a line ``@N`` (N decimal) is the token ``VOCABULARY[N % len(VOCABULARY)]``, the sorted
  option strings, subcommand names and choices of the real ``walker`` parser (what
  ``walker --help`` and each subcommand's ``--help`` list), so that the fuzzer's integer
  mutations walk through the real vocabulary; fuzz_cli.py also passes that vocabulary to
  libFuzzer as a dictionary;
* ``$TMP`` in a token is a scratch directory (the working directory of the run),
  ``$MODELS`` the directory of the example model files (examples/models), ``$FILE`` a model
  file holding the text after a line ``---`` (so that --model FILE gets fuzzed TOML too).

Cost controls, so that one input takes milliseconds (the fuzzer's budget, documented in
tests/fuzz/README.md): the parser is built once per process; ``walker reproduce`` and ``walker plot transient`` are only
argument-parsed (their command function is replaced by one that returns 0); the library's
long computations are wrapped by guards that raise :class:`Budget` (a BaseException, so no
``except Exception`` in walker swallows it) when an input asks for more than a small amount
of work (grid sizes, sweep lengths, simulated time, locus intervals on the six-leg MSU
model); ``Figure.savefig`` validates the format and opens the file like matplotlib but does
not render; a SIGALRM timer (ALARM_S) raises Budget as a backstop. An input stopped by the
budget is "skipped", never a finding.

Oracle (the contract of ``walker.cli.main``, python/walker/cli/__init__.py): main returns 0,
1 or 2 and lets no exception escape (SystemExit included); stderr never contains
"internal error" (main's report of an unexpected exception); a non-zero exit prints a
message on stderr; a successful ``--json`` run prints valid JSON on stdout. A violation
raises :class:`OracleViolation`.
"""
from __future__ import annotations

import contextlib
import io
import json
import os
import signal
import sys
import tempfile
from pathlib import Path
from typing import Dict, List, Optional, Tuple

REPO = Path(__file__).resolve().parents[2]
MODELS_DIR = REPO / "examples" / "models"
MAX_TOKENS = 12
ALARM_S = 2.0

# Work limits of the guards (per input).
LIMITS = dict(map_points=48, locus_points=64, locus_interval=20.0, root_calls=64, freq_points=2000,
              freq_calls=8, sim_samples=2000, sim_t_end=5.0, sim_rtol=1e-11, periodic_calls=16,
              balancer_samples=400, balancer_periods=4.0)


class OracleViolation(AssertionError):
    """walker.cli.main broke its contract on this input."""


# Bugs found by the fuzzer in python/walker/cli/ (not this harness's to fix): while fuzzing,
# a violation whose stderr matches one of these is counted, not reported again, so that the
# fuzzer keeps looking for new ones. Each has a minimised reproducer in tests/fuzz/corpus/cli/
# (the corpus name), replayed as an xfail(strict=True) test by tests/python/test_fuzz_corpus.py.
# name -> (corpus files, space-separated; regular expression on the violation message)
KNOWN_BUGS: Dict[str, Tuple[str, str]] = {
    # none open; the fixed ones are corpus files fix_* (map index, plot maps --grid, --plot OSError,
    # biped periodic combinations counted before they are built)
}


def known_bug(message: str) -> Optional[str]:
    """The KNOWN_BUGS name whose pattern matches a violation message, or None."""
    import re

    for name, (_, pattern) in KNOWN_BUGS.items():
        if re.search(pattern, message, re.S):
            return name
    return None


class Budget(BaseException):
    """The input asks for more work than the fuzzer's budget (not a finding)."""


# ------------------------------------------------------------------ vocabulary

def vocabulary() -> List[str]:
    """Every option string, subcommand name and choice of the real parser, sorted."""
    import argparse

    from walker import cli

    words = set()

    def walk(p: argparse.ArgumentParser) -> None:
        for a in p._actions:  # noqa: SLF001 - argparse has no public walk
            words.update(a.option_strings)
            if isinstance(a, argparse._SubParsersAction):  # noqa: SLF001
                for name, sp in a.choices.items():
                    words.add(name)
                    walk(sp)
            elif a.choices:
                words.update(str(c) for c in a.choices)

    walk(cli.build_parser())
    return sorted(words)


# ------------------------------------------------------------------ decoding

def split(data: bytes) -> Tuple[List[str], Optional[str]]:
    """(argv lines, model text or None) of one input."""
    text = data.decode("utf-8", errors="replace")
    model = None
    if "\n---\n" in text:
        text, model = text.split("\n---\n", 1)
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return lines[:MAX_TOKENS], model


def decode(data: bytes, vocab: List[str], tmp: str) -> List[str]:
    """The argv of one input (see the module docstring)."""
    lines, _ = split(data)
    argv = []
    for line in lines:
        if len(line) > 1 and line[0] == "@" and line[1:].isdigit() and len(line) < 12:
            line = vocab[int(line[1:]) % len(vocab)]
        argv.append(line.replace("$TMP", tmp).replace("$MODELS", str(MODELS_DIR))
                    .replace("$FILE", os.path.join(tmp, "model.toml")))
    return argv


# ------------------------------------------------------------------ guards

class _Guards:
    """Monkeypatches that bound the work of one input (installed once per process)."""

    def __init__(self) -> None:
        self.counts: Dict[str, int] = {}
        self.installed = False
        self.saved: List[Tuple[object, str, object]] = []

    def patch(self, obj, name: str, value) -> None:
        self.saved.append((obj, name, obj.__dict__[name] if name in vars(obj) else getattr(obj, name)))
        setattr(obj, name, value)

    def uninstall(self) -> None:
        """Undo every patch (the corpus replay test shares its process with other tests)."""
        while self.saved:
            obj, name, value = self.saved.pop()
            setattr(obj, name, value)
        self.installed = False

    def count(self, name: str, limit: int) -> None:
        n = self.counts.get(name, 0) + 1
        self.counts[name] = n
        if n > limit:
            raise Budget(f"{name}: more than {limit} calls")

    def install(self) -> None:
        if self.installed:
            return
        import math

        import numpy as np
        from matplotlib.figure import Figure

        from walker import biped, hexapod, locus
        from walker.cli import plot_cmd as cli_plot
        from walker.cli import report as cli_report

        L = LIMITS
        g = self

        def parse_only(args) -> int:  # reproduce / plot transient: argument parsing only
            return 0

        self.patch(cli_report, "cmd_reproduce", parse_only)
        self.patch(cli_plot, "cmd_plot_transient", parse_only)

        # build the parser once (10 ms per call, most of a cheap input's time); parsing with
        # one ArgumentParser many times is what argparse supports
        from walker import cli as cli_pkg

        real_build = getattr(cli_pkg.build_parser, "__wrapped__", cli_pkg.build_parser)
        parser = real_build()

        def build_parser():
            return parser

        build_parser.__wrapped__ = real_build
        self.patch(cli_pkg, "build_parser", build_parser)

        def size(x) -> int:
            try:
                return int(np.asarray(x).size)
            except Exception:  # noqa: BLE001 - let the real function reject it
                return 0

        def wrap(mod, name, check):
            real = getattr(mod, name, None)
            if real is None or getattr(real, "_fuzz_guard", False):
                return

            def guarded(*a, **kw):
                check(*a, **kw)
                return real(*a, **kw)

            guarded._fuzz_guard = True
            guarded.__wrapped__ = real
            g.patch(mod, name, guarded)

        def finite_span(a, b) -> Optional[float]:
            try:
                a, b = float(a), float(b)
            except Exception:  # noqa: BLE001
                return None
            return b - a if math.isfinite(a) and math.isfinite(b) else None

        def num_legs(model) -> int:
            return int(getattr(model, "num_legs", 6) or 6)

        def stability_map(machine, reach=(), depth=(), *a, gains=(40.0,), **kw):
            if size(reach) * size(depth) * max(1, size(gains)) > L["map_points"]:
                raise Budget("stability_map grid")

        def root_locus(model, p=(), *a, **kw):
            if size(p) > L["locus_points"]:
                raise Budget("root_locus points")
            g.count("root_locus", 4)

        def crossing(model, a=0.0, b=0.0, *rest, **kw):
            span = finite_span(a, b)
            if span is not None and span > 0 and (span > L["locus_interval"] or num_legs(model) > 3):
                raise Budget("locus interval")
            g.count("crossing", 4)

        def roots(*a, **kw):
            g.count("characteristic_roots", L["root_calls"])

        def freq(model, k=0.0, omega=(), *a, **kw):
            if size(omega) > L["freq_points"]:
                raise Budget("frequency_response points")
            g.count("frequency_response", L["freq_calls"])

        def simulate(model, k=0.0, times=(), *a, rtol=1e-8, **kw):
            t = np.asarray(times, dtype=float) if size(times) else np.zeros(0)
            if t.size > L["sim_samples"] or (t.size and np.nanmax(np.abs(t)) > L["sim_t_end"]):
                raise Budget("simulate times")
            try:
                if float(rtol) < L["sim_rtol"]:
                    raise Budget("simulate rtol")
            except (TypeError, ValueError):
                pass
            g.count("simulate", 2)

        def periodic(*a, **kw):
            g.count("find_periodic_gait", L["periodic_calls"])

        def balancer(body, trajectory, track, state, times=(), *a, **kw):
            t = np.asarray(times, dtype=float) if size(times) else np.zeros(0)
            if t.size > L["balancer_samples"]:
                raise Budget("simulate_balancer samples")
            g.count("simulate_balancer", 2)

        wrap(hexapod, "stability_map", stability_map)
        wrap(locus, "root_locus", root_locus)
        wrap(locus, "imaginary_axis_crossings", crossing)
        wrap(locus, "stable_intervals", crossing)
        wrap(hexapod, "characteristic_roots", roots)
        wrap(hexapod, "frequency_response", freq)
        wrap(hexapod, "simulate", simulate)
        wrap(biped, "find_periodic_gait", periodic)
        wrap(biped, "simulate_balancer", balancer)

        def periods_check(m, periods=2.0, *a, **kw):
            try:
                if float(periods) > L["balancer_periods"]:
                    raise Budget("simulate periods")
            except (TypeError, ValueError):
                pass

        from walker import models

        wrap_method = getattr(models.BipedFile, "simulate", None)
        if wrap_method is not None and not getattr(wrap_method, "_fuzz_guard", False):
            def sim_method(self, periods=2.0, *a, _real=wrap_method, **kw):
                periods_check(self, periods)
                return _real(self, periods, *a, **kw)

            sim_method._fuzz_guard = True
            self.patch(models.BipedFile, "simulate", sim_method)

        # walker biped periodic materialises the product of its ranges before checking its size
        # (KNOWN_BUGS "periodic-product-memory"): what a memory limit does to the real call
        # (MemoryError, seen with ulimit -v), without exhausting this machine's memory first
        from walker.cli import biped_cmd

        if hasattr(biped_cmd, "itertools"):
            import itertools
            import types

            def product(*iterables, repeat=1):
                pools = [list(it) for it in iterables]
                n = 1
                for pool in pools:
                    n *= len(pool)
                n = n ** repeat
                if n > 10 ** 6:
                    raise MemoryError(f"fuzz guard: itertools.product of {n} combinations "
                                      "(the real call runs out of memory)")
                return itertools.product(*pools, repeat=repeat)

            proxy = types.SimpleNamespace(**{k: getattr(itertools, k) for k in dir(itertools)
                                             if not k.startswith("_")})
            proxy.product = product
            self.patch(biped_cmd, "itertools", proxy)

        def savefig(self, fname, *a, **kw):
            """Figure.savefig without rendering: the format check and the file open of the real one."""
            fmt = kw.get("format") or os.path.splitext(str(fname))[1][1:].lower() or "png"
            if fmt not in self.canvas.get_supported_filetypes():
                raise ValueError(f"Format {fmt!r} is not supported")
            with open(fname, "wb"):
                pass

        self.patch(Figure, "savefig", savefig)
        self.installed = True


GUARDS = _Guards()


@contextlib.contextmanager
def _alarm(seconds: float):
    def on_alarm(signum, frame):
        raise Budget(f"more than {seconds:g} s")

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


# ------------------------------------------------------------------ one run

class Runner:
    """Runs inputs through walker.cli.main in a scratch working directory."""

    def __init__(self, tmp: Optional[str] = None) -> None:
        os.environ.pop("WALKER_DEBUG", None)
        GUARDS.install()
        self.tmp = tmp or tempfile.mkdtemp(prefix="walker-fuzz-cli-")
        self.vocab = vocabulary()
        self.skipped = 0
        self.known: Dict[str, int] = {}

    def fuzz_one(self, data: bytes) -> None:
        """run() for the fuzzer: a violation of a KNOWN_BUGS kind is counted, not raised."""
        try:
            self.run(data)
        except OracleViolation as exc:
            name = known_bug(str(exc))
            if name is None:
                raise
            self.known[name] = self.known.get(name, 0) + 1

    def run(self, data: bytes) -> Tuple[str, List[str], int, str, str]:
        """(outcome, argv, exit code, stdout, stderr); outcome 'ok' or 'skipped'.
        Raises OracleViolation."""
        from walker import cli

        argv = decode(data, self.vocab, self.tmp)
        _, model = split(data)
        model_path = os.path.join(self.tmp, "model.toml")
        with open(model_path, "w", encoding="utf-8", errors="surrogatepass") as fh:
            fh.write(model if model is not None else "")
        out, err = io.StringIO(), io.StringIO()
        GUARDS.counts.clear()
        cwd = os.getcwd()
        os.chdir(self.tmp)  # relative output paths land in the scratch directory
        try:
            with _alarm(ALARM_S), contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                rc = cli.main(argv)
        except Budget:
            self.skipped += 1
            return "skipped", argv, -1, out.getvalue(), err.getvalue()
        except BaseException as exc:  # noqa: BLE001 - anything escaping main is a finding
            raise OracleViolation(f"main({argv!r}) let {type(exc).__name__} escape: {exc!r}") from exc
        finally:
            os.chdir(cwd)
        stdout, stderr = out.getvalue(), err.getvalue()
        self.check(argv, rc, stdout, stderr)
        return "ok", argv, rc, stdout, stderr

    @staticmethod
    def check(argv: List[str], rc, stdout: str, stderr: str) -> None:
        if "Budget" in stderr:  # a guard fired inside a broad handler: not the program's output
            raise Budget("guard output")
        if not isinstance(rc, int) or rc not in (0, 1, 2):
            raise OracleViolation(f"main({argv!r}) returned {rc!r} (not 0, 1 or 2); stderr: {stderr[-500:]}")
        if "internal error" in stderr:
            raise OracleViolation(f"main({argv!r}) reported an internal error: {stderr[-800:]}")
        if rc != 0 and not stderr.strip():
            raise OracleViolation(f"main({argv!r}) exited {rc} without a message on stderr")
        if rc == 0 and _asks_json(argv):
            try:
                json.loads(stdout)
            except ValueError as exc:
                raise OracleViolation(f"main({argv!r}) --json printed invalid JSON ({exc}): {stdout[:300]}")


def _asks_json(argv: List[str]) -> bool:
    """Did argv run a command with --json (not --help/--version, which exit while parsing)?"""
    from walker import cli

    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            args = cli.build_parser().parse_args(argv)
    except SystemExit:
        return False
    return bool(getattr(args, "json", False))


def encode(argv: List[str], model: Optional[str] = None) -> bytes:
    """The input bytes of a literal argv (and model text): the inverse of decode for corpus files."""
    assert all("\n" not in a for a in argv)
    text = "".join(a + "\n" for a in argv)
    if model is not None:
        text += "---\n" + model
    return text.encode("utf-8")
