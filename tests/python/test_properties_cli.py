"""Property-based tests of the walker command line (walker.cli.main) with generated argv.

The option grammar is read from the parser itself (walker.cli.build_parser(): every
subcommand and its options), so the test follows the CLI as it changes. Values: valid ones
(built-in models and the example files, small ranges a:b:n / log:a:b:n / lists), edge values
(0, -1, nan, inf, 1e300, empty, reversed and zero-length ranges, a range with 0 points) and
garbage (words, a missing file, a mutated model file, a figure path with an unknown extension).
Sizes are kept small (at most 3 points per range, short simulations). The commands that run
for minutes (reproduce, plot) only get argv that argparse rejects.

Oracle: main() returns 0, 1 or 2 (never raises, never SystemExit), and stderr never contains
"Traceback" or "internal error" (the CLI's own marker of a bug).
"""
from __future__ import annotations

import argparse
import contextlib
import io
import pathlib
import tempfile

from hypothesis import strategies as st

from test_properties_common import Call, Entry, property_test
from walker.cli import build_parser, main

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = sorted(str(p) for p in (ROOT / "examples" / "models").glob("*.toml"))
TMP = pathlib.Path(tempfile.mkdtemp(prefix="walker-cli-prop-"))
SLOW = {"reproduce", "plot"}  # minutes per run: only argv that argparse rejects


def _commands() -> dict:
    """{('hexapod', 'roots'): [(option, nargs, choices), ...], ...} from the parser."""
    out = {}

    def walk(p, prefix):
        subs = [a for a in p._actions if isinstance(a, argparse._SubParsersAction)]
        if subs:
            for name, sp in subs[0].choices.items():
                walk(sp, prefix + (name,))
        else:
            out[prefix] = [(a.option_strings[-1], a.nargs, a.choices) for a in p._actions
                           if a.option_strings and a.option_strings[0] not in ("-h", "--help")]
    walk(build_parser(), ())
    return out


COMMANDS = _commands()

_num = st.sampled_from(["40", "0", "-1", "160", "0.5", "1e-3", "nan", "inf", "-inf", "1e300", "", "abc", "1,2", "2.5e-1"])
_range = st.sampled_from(["0:200:3", "40", "10,80", "log:1:100:3", "200:0:3", "0:1:0", "0:1:1", "1:1:2", "log:0:1:3",
                          "a:b:c", "0:1:-3", "0:1:2.5", "nan:1:2", "", "1,,2", "0:inf:2", "-5:5:3", "log:-1:10:2"])
_small_grid = st.sampled_from(["0.1:0.2:2", "0.16", "0.12,0.18", "0.2:0.1:2", "0:0:1", "x", "0.1:0.2:0", "5:6:2"])
_models = st.sampled_from(["msu", "msu-tripod", "beletsky", "nonexistent", "/nonexistent/file.toml", ""] + EXAMPLES + ["MUTATED"])
_plots = st.sampled_from([str(TMP / "fig.png"), str(TMP / "fig.xyz"), "/nonexistent/dir/fig.png", ""])
_leg_dir = st.sampled_from(["0:z", "1:x", "5:y", "9:z", "0:w", "z", "0", "-1:z", "x:0"])


def _value(opt: str, choices) -> st.SearchStrategy:
    if choices:
        return st.one_of(st.sampled_from(list(choices)), st.sampled_from(["bogus", ""]))
    if opt == "--model":
        return _models
    if opt in ("--plot", "--out"):
        return _plots
    if opt in ("--reach-range", "--depth-range"):
        return _small_grid
    if opt in ("--k", "--f", "--n0", "--n1", "--K0", "--theta0"):
        return _range
    if opt in ("--force-on", "--input"):
        return _leg_dir
    if opt == "--output":
        return st.sampled_from(["z", "x", "phi_z", "bogus", "0:z"])
    if opt in ("--samples", "--grid", "--stance-grid", "--threads"):
        return st.sampled_from(["3", "0", "-1", "2", "x", "1e9"])
    if opt in ("--t-end",):
        return st.sampled_from(["0.01", "0.02", "0", "-1", "nan", "inf", "x"])
    if opt in ("--periods",):
        return st.sampled_from(["0.2", "0.1", "0", "-1", "nan", "x"])
    return _num


def _mutated_model(draw) -> str:
    """A copy of an example model file with one line removed or duplicated, or a byte inserted."""
    src = pathlib.Path(draw(st.sampled_from(EXAMPLES))).read_text().splitlines(keepends=True)
    i = draw(st.integers(0, len(src) - 1))
    kind = draw(st.sampled_from(["delete", "duplicate", "garble"]))
    if kind == "delete":
        del src[i]
    elif kind == "duplicate":
        src.insert(i, src[i])
    else:
        src[i] = src[i][: len(src[i]) // 2] + draw(st.sampled_from(["=", "[", "\"", "nan", "-", "]]"])) + src[i][len(src[i]) // 2:]
    path = TMP / f"mutated-{draw(st.integers(0, 9))}.toml"
    path.write_text("".join(src))
    return str(path)


@st.composite
def argv(draw) -> Call:
    cmd = draw(st.sampled_from(sorted(COMMANDS)))
    args = list(cmd)
    opts = COMMANDS[cmd]
    if cmd[0] in SLOW:  # only argv that argparse rejects: an unknown option or a malformed value
        args += [draw(st.sampled_from(["--bogus", "--no-such-option=1", "-x"]))]
        return Call((args,), {}, "argparse-rejected")
    chosen = draw(st.lists(st.sampled_from(opts), unique_by=lambda o: o[0], max_size=min(4, len(opts)))) if opts else []
    names = [o[0] for o in chosen]
    # keep the runs small: always a small grid for the map, a short simulation
    if cmd == ("hexapod", "map"):
        for o in ("--reach-range", "--depth-range"):
            if o not in names:
                args += [o, "0.12:0.18:2"]
        if "--k" not in names:
            args += ["--k", "40"]
    if cmd == ("hexapod", "simulate"):
        for o, v in (("--t-end", "0.02"), ("--samples", "3")):
            if o not in names:
                args += [o, v]
    if cmd == ("hexapod", "freq") and "--f" not in names:
        args += ["--f", "log:0.1:100:3"]
    if cmd == ("hexapod", "locus") and "--k" not in names:
        args += ["--k", "0:100:3"]
    if cmd[0] == "biped":
        for o, v in (("--periods", "0.2"), ("--samples", "8")):
            if any(x[0] == o for x in opts) and o not in names:
                args += [o, v]
    for opt, nargs, choices in chosen:
        if nargs == 0:
            args.append(opt)
            continue
        v = draw(_value(opt, choices))
        if v == "MUTATED":
            v = _mutated_model(draw)
        if opt == "--samples" and v == "1e9":
            v = "x"  # (a valid 1e9 would run for ever; the integer parse is what is exercised)
        if v.startswith("-") or draw(st.booleans()):
            args.append(f"{opt}={v}")
        else:
            args += [opt, v]
    if draw(st.integers(0, 9)) == 0:
        args.append(draw(st.sampled_from(["--bogus", "extra", "--json", "--csv"])))
    return Call((args,), {})


def run_cli(args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(list(args))
    e = err.getvalue()
    assert code in (0, 1, 2), (code, e[-2000:])
    assert "Traceback" not in e and "internal error" not in e, e[-3000:]
    return code


REGISTRY = {
    "walker.cli.main": Entry(run_cli, argv(), weight=1.0,
                             notes="every subcommand and option, read from walker.cli.build_parser()"),
}

test_property = property_test(REGISTRY)
