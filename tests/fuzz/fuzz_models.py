#!/usr/bin/env python3
"""Coverage-guided fuzzing (atheris, libFuzzer) of the TOML model loader
``walker.models.loads(text, source)``.

Run:  .venv/bin/python tests/fuzz/fuzz_models.py tests/fuzz/corpus/models -max_total_time=60
(any libFuzzer flag works: -runs=N, -max_len=N, -dict=FILE, -minimize_crash=1, a file to replay).

Each input is the bytes of a TOML document; the oracle (tests/fuzz/models_oracle.py) accepts a
HexapodFile / MatrixFile / BipedFile whose dumps/loads round trip is exact, or a
ModelFileError reading 'fuzz.toml: KEY: REASON'; anything else is a finding (libFuzzer writes
the input to crash-<sha1> and stops), except the known bugs of models_oracle.KNOWN_BUGS
(counted and printed every 100000 inputs). The walker package and tomllib are instrumented for
coverage. tests/fuzz/models.dict (the schema's keys and TOML tokens) is used unless -dict= is
given.
"""
import os
import sys

import atheris

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

with atheris.instrument_imports(include=["walker", "tomllib"]):
    import walker.models  # noqa: F401
    import walker.biped  # noqa: F401
    import walker.hexapod  # noqa: F401

import models_oracle  # noqa: E402  (the oracle itself is not instrumented)


KNOWN = {}
RUNS = [0]


def TestOneInput(data: bytes) -> None:
    try:
        models_oracle.check(data)
    except models_oracle.OracleViolation as exc:
        name = models_oracle.known_bug(str(exc))
        if name is None:
            raise
        KNOWN[name] = KNOWN.get(name, 0) + 1
    RUNS[0] += 1
    if RUNS[0] % 100000 == 0:
        print(f"fuzz_models: {RUNS[0]} inputs, known bugs hit: {KNOWN or 'none'}", file=sys.stderr, flush=True)


def main() -> None:
    argv = list(sys.argv)
    if not any(a.startswith("-dict=") for a in argv):
        argv.append("-dict=" + os.path.join(HERE, "models.dict"))
    atheris.Setup(argv, TestOneInput)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
