#!/usr/bin/env python3
"""Coverage-guided fuzzing (atheris, libFuzzer) of the command line ``walker.cli.main(argv)``:
the argument parser and the dispatch into every subcommand.

Run:  .venv/bin/python tests/fuzz/fuzz_cli.py tests/fuzz/corpus/cli -max_total_time=60

An input is one argv token per line (``@N`` picks the N-th word of the parser's real
vocabulary, ``$TMP``/``$MODELS``/``$FILE`` are substituted, text after a line ``---`` is the
model file ``$FILE``); the format, the cost controls (``reproduce`` and ``plot transient``
are only argument-parsed, heavy computations are bounded, no figure is rendered) and the
oracle (exit code 0/1/2, no escaping exception, no "internal error", a message on failure,
valid --json) are in tests/fuzz/cli_harness.py. Unless -dict= is given, libFuzzer gets a
dictionary of the parser's vocabulary (every option, subcommand and choice) and typical
values (ranges a:b:n, log:a:b:n, lists, model names and files, figure names).
The walker package and argparse are instrumented for coverage.
"""
import os
import sys
import tempfile

import atheris

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

with atheris.instrument_imports(include=["walker", "argparse"]):
    import argparse  # noqa: F401
    import walker.cli  # noqa: F401
    import walker.cli.biped_cmd  # noqa: F401
    import walker.cli.common  # noqa: F401
    import walker.cli.hexapod_cmd  # noqa: F401
    import walker.cli.plot_cmd  # noqa: F401
    import walker.cli.printed  # noqa: F401
    import walker.cli.report  # noqa: F401
    import walker.cli.reproduce  # noqa: F401
    import walker.cli.section5  # noqa: F401
    import walker.models  # noqa: F401
    import walker.plot  # noqa: F401

import cli_harness  # noqa: E402  (the harness itself is not instrumented)

VALUES = ["0", "1", "-1", "2", "160", "1e308", "-1e308", "1e-300", "nan", "inf", "-inf", "0:1:3", "0:100:5",
          "1:0:3", "log:0.1:10:4", "log:-1:10:3", "0:1:0", "0:1:99999999", "1,2,3", "3,2,1", "0.1,0.2",
          "0:z", "5:x", "0:w", "x", "rz", "7", "msu", "msu-tripod", "beletsky", "$MODELS/msu_hexapod.toml",
          "$MODELS/matrix_example.toml", "$MODELS/beletsky_biped.toml", "$MODELS/msu_tripod.toml",
          "$FILE", "$TMP/f.png", "$TMP/f.svg", "$TMP/f.txt", "$TMP/nodir/f.png", "$TMP", "=", "--k=",
          "--k=-1:1:3", "--theta0=-0.1", "---", "@0", ":", ",", "log:", "-", "--"]


def write_dictionary(path: str) -> None:
    words = cli_harness.vocabulary() + VALUES
    with open(path, "w", encoding="utf-8") as fh:
        for w in words:
            fh.write('"' + w.replace("\\", "\\\\").replace('"', '\\"') + '\\x0a"\n')
            fh.write('"' + w.replace("\\", "\\\\").replace('"', '\\"') + '"\n')


RUNNER = None


def TestOneInput(data: bytes) -> None:
    RUNNER.fuzz_one(data)
    RUNNER.runs += 1
    if RUNNER.runs % 2000 == 0:
        stats()


def stats() -> None:
    print(f"fuzz_cli: {RUNNER.runs} inputs, {RUNNER.skipped} stopped by the budget, known bugs hit: "
          f"{RUNNER.known or 'none'}", file=sys.stderr, flush=True)


def main() -> None:
    global RUNNER
    argv = list(sys.argv)
    if not any(a.startswith("-dict=") for a in argv):
        fd, path = tempfile.mkstemp(prefix="walker-cli-", suffix=".dict")
        os.close(fd)
        write_dictionary(path)
        argv.append("-dict=" + path)
    # corpus/artifact paths relative to where we were started (the runner changes directory)
    argv = [os.path.abspath(a) if not a.startswith("-") and os.path.exists(a) else a for a in argv]
    argv = [a if not a.startswith("-artifact_prefix=") else
            "-artifact_prefix=" + os.path.abspath(a.split("=", 1)[1]) + ("/" if a.endswith("/") else "")
            for a in argv]
    if not any(a.startswith("-artifact_prefix=") for a in argv):
        argv.append("-artifact_prefix=" + os.getcwd() + "/")
    RUNNER = cli_harness.Runner()
    RUNNER.runs = 0
    atheris.Setup(argv, TestOneInput)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
