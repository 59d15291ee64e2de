"""Replay of the committed fuzzing corpus (tests/fuzz/corpus/) through the fuzzers' oracles.

Every seed and every input the coverage-guided fuzzers (tests/fuzz/fuzz_models.py,
tests/fuzz/fuzz_cli.py; ``make fuzz``) found interesting is replayed here without atheris,
so each finding stays a regression test:

* ``corpus/models/*``: ``walker.models.loads`` returns a HexapodFile / MatrixFile / BipedFile
  whose dumps/loads round trip is exact, or raises a ModelFileError reading
  ``fuzz.toml: KEY: REASON`` with a key into the document or the schema
  (tests/fuzz/models_oracle.py);
* ``corpus/cli/*``: ``walker.cli.main(argv)`` returns 0, 1 or 2, lets no exception escape,
  never reports an "internal error", prints a message when it fails and valid JSON for
  ``--json`` (tests/fuzz/cli_harness.py, with the fuzzer's cost controls).

``fix_*`` files are bugs found by fuzzing and fixed (they failed before the fix); ``bug_*``
files are open bugs in code this suite does not own, marked xfail(strict=True) from the
harnesses' KNOWN_BUGS tables, so the mark must be removed when the bug is fixed.
"""
from __future__ import annotations

import sys
from pathlib import Path

import pytest

FUZZ = Path(__file__).resolve().parents[1] / "fuzz"
sys.path.insert(0, str(FUZZ))

import cli_harness  # noqa: E402
import models_oracle  # noqa: E402

MODEL_FILES = sorted((FUZZ / "corpus" / "models").iterdir())
CLI_FILES = sorted((FUZZ / "corpus" / "cli").iterdir())


def _known(table) -> dict:
    """corpus file name -> (bug name, pattern) of a KNOWN_BUGS table."""
    out = {}
    for bug, (files, pattern) in table.items():
        for f in files.split():
            out[f] = (bug, pattern)
    return out


MODEL_BUGS = _known(models_oracle.KNOWN_BUGS)
CLI_BUGS = _known(cli_harness.KNOWN_BUGS)
REASONS = {
    "smallmotion-symmetrise-overflow":
        "bug: SmallMotionModel stores 0.5*(X + X') after its finiteness check, so a leg matrix entry 1e308 "
        "becomes inf in model.legs[i] (include/walker/hexapod/small_motion_model.hpp); dumps then writes inf",
    "map-workspace-index":
        "bug: walker hexapod map indexes the (depth, reach) StabilityMap arrays as [reach, depth] "
        "(cli/hexapod_cmd.py cmd_map): IndexError on a non-square grid, transposed rows on a square one",
    "plot-maps-grid-1":
        "bug: walker plot maps --grid 1 reaches contourf with a 1x1 grid (TypeError, internal error); "
        "--grid is not checked (cli/reproduce.py)",
    "periodic-product-memory":
        "bug: walker biped periodic builds list(itertools.product(...)) of the ranges before its 100000-"
        "combination check, so --n0 0:1:100000 --n1 0:1:100000 exhausts memory (MemoryError under ulimit -v, "
        "internal error; the harness's guard raises that MemoryError at 10^6 combinations) (cli/biped_cmd.py)",
    "output-path-oserror":
        "bug: an output path the OS rejects (name too long, permission denied) is an internal error: "
        "check_figure_path/save_figure do not turn OSError into a bad-input error (cli/common.py)",
}


def _params(files, bugs):
    out = []
    for f in files:
        marks = []
        if f.name in bugs:
            marks.append(pytest.mark.xfail(strict=True, raises=(models_oracle.OracleViolation,
                                                                 cli_harness.OracleViolation),
                                           reason=REASONS[bugs[f.name][0]]))
        out.append(pytest.param(f, id=f.name, marks=marks))
    return out


def _replay(check, path, bugs, known_bug):
    """check(bytes); for a known-bug file the violation must show the recorded symptom (else
    a plain AssertionError, which the xfail(raises=OracleViolation) does not excuse)."""
    try:
        return check(path.read_bytes())
    except (models_oracle.OracleViolation, cli_harness.OracleViolation) as exc:
        if path.name in bugs and known_bug(str(exc)) != bugs[path.name][0]:
            raise AssertionError(f"{path.name}: not the recorded symptom of {bugs[path.name][0]}: {exc}") from exc
        raise


def test_corpus_is_small_and_every_known_bug_has_its_file():
    """The committed corpus stays reviewable (at most 200 files, under 1 MB) and no
    KNOWN_BUGS entry points at a missing reproducer or lacks a stated reason."""
    files = MODEL_FILES + CLI_FILES
    assert len(files) <= 200
    assert sum(f.stat().st_size for f in files) < 1_000_000
    names = {f.name for f in files}
    for known in (MODEL_BUGS, CLI_BUGS):
        for name, (bug, _) in known.items():
            assert name in names, name
            assert bug in REASONS, bug


@pytest.mark.parametrize("path", _params(MODEL_FILES, MODEL_BUGS))
def test_models_corpus_meets_loader_contract(path):
    """loads either gives a model with an exact dumps/loads round trip or a ModelFileError
    'fuzz.toml: KEY: REASON' (the contract of docs/guides/model-files.md, "Errors")."""
    outcome = _replay(models_oracle.check, path, MODEL_BUGS, models_oracle.known_bug)
    if path.name.startswith("seed_") and path.stem.replace("seed_", "") in ("msu_hexapod", "msu_tripod",
                                                                             "beletsky_biped", "matrix_example"):
        assert outcome == "ok"  # the example files load


@pytest.fixture(scope="module")
def runner():
    import shutil

    r = cli_harness.Runner()
    yield r
    cli_harness.GUARDS.uninstall()
    shutil.rmtree(r.tmp, ignore_errors=True)


@pytest.mark.parametrize("path", _params(CLI_FILES, CLI_BUGS))
def test_cli_corpus_meets_main_contract(path, runner):
    """main(argv) exits 0, 1 or 2 with no escaping exception, no 'internal error', a message
    on failure and valid JSON for --json (python/walker/cli/__init__.py)."""
    _replay(runner.run, path, CLI_BUGS, cli_harness.known_bug)
