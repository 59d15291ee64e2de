"""walker.cli.printed: the values the two papers print, defined once with their source, and read
from there by `walker reproduce`, the verdicts and the section-5 claims (no copy of a printed
number or printed text left in those modules)."""
from __future__ import annotations

import ast
import math
from pathlib import Path

import pytest

import walker.cli
from walker.cli import printed as P

CLI = Path(walker.cli.__file__).parent
READERS = ("reproduce.py", "verdicts.py", "report.py", "section5.py", "plot_cmd.py")
ENTRIES = {name: v for name, v in vars(P).items() if isinstance(v, P.Printed)}

# printed numbers no other code uses by coincidence (0.3, 0.06, 40, 160, 1000 are also walker's
# own thresholds, grids and samples, so they are not scanned for)
DISTINCTIVE = [P.MAX_THETA1, P.MAX_PSI2, P.MAX_THETA2, P.PSI2_COEFFICIENT, P.DELTA_PHI, P.SECTION4_GAMMA,
               P.SECTION4_C, P.SECTION4_BETA0, P.FAST_HZ, P.SLOW_HZ, P.CLAIM_FAST_K_TRIPOD, P.CLAIM_SIX_AXIS,
               P.CLAIM_SIX_OTHER, P.CLAIM_TRIPOD_OTHER, P.MSU_BODY_A, P.MSU_BODY_B, P.MSU_TAU,
               P.SELF_EXCITATION_K, P.CLAIM_EXPERIMENT_KMAX, P.SECTION4_LEGS_MASS]


def _constants(path: Path):
    """(line, value) of every constant of the module except its docstrings."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    docs = {id(n.body[0].value) for n in ast.walk(tree)
            if isinstance(n, (ast.Module, ast.FunctionDef, ast.ClassDef)) and ast.get_docstring(n) is not None}
    return [(n.lineno, n.value) for n in ast.walk(tree) if isinstance(n, ast.Constant) and id(n) not in docs]


def test_every_entry_has_a_text_and_a_source():
    assert len(ENTRIES) > 40
    for name, p in ENTRIES.items():
        assert p.text.strip() and p.source.strip(), name
        assert any(w in p.source for w in ("section", "Fig.", "(4.", "§")), (name, p.source)
        assert not any(w in p.source for w in ("/work", "spec/", "../", ".py")), (name, p.source)  # no file paths
        if p.decimals is not None:
            assert isinstance(p.value, float) and f"{abs(p.value):.{p.decimals}f}" in p.text.replace("−", "-"), name


@pytest.mark.parametrize("module", READERS)
def test_the_readers_write_no_printed_number_or_text(module):
    numbers = {abs(float(p.value)) for p in DISTINCTIVE}
    # (the formulas, value None, are also how walker names what it evaluates: not scanned)
    texts = [p.text for p in ENTRIES.values()
             if p.value is not None and len(p.text) >= 4 and any(c.isdigit() for c in p.text)]
    for line, value in _constants(CLI / module):
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            assert abs(float(value)) not in numbers, f"{module}:{line}: printed value {value} written as a literal"
        if isinstance(value, str):
            for t in texts:
                assert t not in value, f"{module}:{line}: printed text {t!r} written as a literal"


def test_the_section4_data_and_the_corrected_gamma():
    assert P.SECTION4 == dict(c=5e4, m0=1e3, beta0=3e4, gamma=1.5e5, M=10.0)
    assert P.SECTION4["gamma"] == P.GAMMA_OVER_C.value * P.SECTION4_C.value != P.SECTION4_GAMMA.value
    assert walker.cli.SECTION4 is P.SECTION4 and walker.cli.DEFAULT_LEG_MASS == 16.0 / 6.0
    assert walker.cli.SECTION4_GAINS == P.EXPERIMENT_GAINS.value == (80.0, 160.0, 320.0)


def test_notation_helpers():
    assert P.times_ten(1.5e8) == "1.5·10⁸" and P.times_ten(1.5e5) == "1.5·10⁵" and P.times_ten(3e-4) == "3·10⁻⁴"
    assert P.e_notation(1.5e5) == "1.5e5" and P.e_notation(1e3) == "1e3"
    assert P.FAST_HZ.with_unit == "≈ 14 Hz" and P.XI.with_unit == "~ 1"
    assert P.SLOW_HZ.half_unit == 0.05 and P.DELTA_PHI.half_unit == pytest.approx(5e-4, rel=1e-15)
    assert math.isclose(P.PARABOLA_ZEROS.value, 0.5773502691896258)


def test_the_verdicts_print_the_printed_texts():
    from walker import hexapod
    from walker.cli import verdicts as V

    leg = hexapod.IsotropicLeg(m=16 / 6, m0=1e3, c=5e4, beta=50.0, beta0=3e4, gamma=1.5e5)
    hv = {v.key: v for v in V.hexapod_verdicts(leg, 10.0)}
    assert hv["gamma"].printed == "γ ≈ 1.5·10⁸ N/m" and hv["fast_hz"].printed == "≈ 14 Hz"
    assert hv["slow_hz"].quantity == "slow frequency at k = 160" and hv["slow_hz"].printed == "≈ 1.2 Hz"
    rows = {r.key: r for r in walker.cli.biped_rows()}
    assert rows["delta_phi"].printed == "−0.136 (Fig. 5)" and rows["theta1"].printed == "≈ 0.0641 (first approx.)"
