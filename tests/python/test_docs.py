"""The guides in docs/guides/ run as printed (documentation invariant): every Python code block of
each docs/guides/*.md guide is executed in order, in one namespace per guide, and every ``print``
must print exactly what the ``# -> ...`` comment on its line states — text verbatim (up to
spacing), every number equal to the stated one to the last digit shown (-0.0 equals 0.0).
The numbers in the comments were produced by running the blocks; these tests keep them true.
Selected values are then compared with the papers' closed forms and printed values."""
from __future__ import annotations

import ast
import contextlib
import io
import math
import pathlib
import re
import textwrap

import numpy as np
import pytest

DOCS = pathlib.Path(__file__).resolve().parents[2] / "docs" / "guides"
GUIDES = ("biped.md", "hexapod.md", "sweeps.md")
_FENCE = re.compile(r"```python\n(.*?)```", re.S)
_NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?|[-+]?\b(?:nan|inf)\b")


def python_blocks(name: str) -> list[str]:
    return [textwrap.dedent(b) for b in _FENCE.findall((DOCS / name).read_text(encoding="utf-8"))]


def print_lines(block: str) -> list[str]:
    """The source line on which each print(...) call ends, in source order."""
    lines = block.split("\n")
    ends = sorted({node.end_lineno for node in ast.walk(ast.parse(block))
                   if isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                   and node.func.id == "print"})
    return [lines[ln - 1] for ln in ends]


def stated_outputs(block: str) -> list[str] | None:
    """The `# -> text` comment of every print(...) call, in source order; None when some
    print has no such comment (then the block is only run, not checked line by line)."""
    out = []
    for line in print_lines(block):
        m = re.search(r"# -> (.*)$", line)
        if not m:
            return None
        out.append(m.group(1).rstrip())
    return out


def same_output(got: str, stated: str) -> bool:
    """Equal text outside the numbers (up to spacing) and equal numbers (NaN equals NaN)."""
    if _NUMBER.sub("#", got).split() != _NUMBER.sub("#", stated).split():
        return False
    for g, s in zip(_NUMBER.findall(got), _NUMBER.findall(stated)):
        gv, sv = float(g), float(s)
        if gv != sv and not (math.isnan(gv) and math.isnan(sv)):
            return False
    return True


_NAMESPACES: dict[str, dict] = {}


def run_guide(name: str) -> dict:
    """Run the guide once per test session; return its namespace. Raises AssertionError
    naming the block and the print whose output differs from its comment."""
    if name in _NAMESPACES:
        return _NAMESPACES[name]
    ns: dict = {"__name__": f"docs_{name[:-3].replace('-', '_')}"}
    for i, block in enumerate(python_blocks(name)):
        stated = stated_outputs(block)
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            exec(compile(block, f"{DOCS / name} (block {i + 1})", "exec"), ns)  # noqa: S102 - our docs
        got = buf.getvalue().splitlines()
        if stated is None:          # prints without stated outputs (e.g. docs/guides/model-files.md)
            continue
        assert len(got) == len(stated), (
            f"{name} block {i + 1}: {len(got)} printed lines for {len(stated)} prints "
            f"(each print must run once and print one line): {got}")
        for g, s in zip(got, stated):
            assert same_output(g, s), f"{name} block {i + 1}: printed {g!r}, the comment says {s!r}"
    _NAMESPACES[name] = ns
    return ns


# ----------------------------------------------------------------- the comparison itself

def test_output_comparison_accepts_last_digit_and_rejects_real_differences() -> None:
    assert same_output("0.06415 0.06415", "0.06415 0.06415")
    assert not same_output("-0.0066484658", "-0.0066484657")      # the last digit counts
    assert same_output("-0.000000 1.000000", "0.000000 1.000000")  # -0.0 == 0.0
    assert not same_output("48 6.901413 True", "48 6.901413 False")
    assert not same_output("36 12", "36 11")                       # integers exactly
    assert same_output("[nan, -1.6513]", "[nan, -1.6513]")
    assert not same_output("[nan, -1.6513]", "[0.0, -1.6513]")
    assert same_output("(2, 10, 10)  65", "(2, 10, 10) 65") and not same_output("3.92e-03", "3.93e-03")
    assert not same_output("1 2", "1 2 3")


# ----------------------------------------------------------------- the guides run as printed

def test_docs_index_links_every_guide() -> None:
    index = (DOCS.parent / "README.md").read_text(encoding="utf-8")
    site = (DOCS.parent / "index.md").read_text(encoding="utf-8")
    readme = (DOCS.parents[1] / "README.md").read_text(encoding="utf-8")
    for name in GUIDES:
        assert f"](guides/{name})" in index
        assert f"guides/{name[:-3]}\n" in site          # the site's toctree
        assert f"docs/guides/{name}" in readme


@pytest.mark.parametrize("name", GUIDES)
def test_guide_has_examples_with_stated_outputs(name: str) -> None:
    blocks = python_blocks(name)
    assert len(blocks) >= 5
    total = 0
    for b in blocks:
        stated = stated_outputs(b)
        assert stated is not None, f"{name}: a print without a '# ->' comment in {print_lines(b)}"
        for s in stated:
            assert s and s != "x", f"{name}: a '# ->' comment without the output"
        total += len(stated)
    assert total >= 15


def documents_with_code() -> list[str]:
    return sorted(p.name for p in DOCS.glob("*.md") if python_blocks(p.name))


def test_every_guide_has_code_and_is_run() -> None:
    assert set(GUIDES) <= set(documents_with_code())


@pytest.mark.parametrize("name", documents_with_code())
def test_doc_examples_run_and_print_the_numbers_their_comments_state(
        name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(DOCS.parents[1])          # examples name files relative to the repository
    run_guide(name)


# ----------------------------------------------------------------- selected values against the papers

def test_biped_guide_values_against_closed_forms_and_printed_values() -> None:
    ns = run_guide("biped.md")
    biped, gait, tau = ns["biped"], ns["gait"], np.linspace(0.0, 2.0, 2001)
    # (4.11) with the corrected coefficient 1728 (printed 1748): max |psi2| = n0^2 n1 / 1728
    assert np.isclose(np.max(np.abs(biped.psi_second_correction(tau, 1.0, 1.0))), 1 / 1728, rtol=1e-6)
    # (4.10): max |theta1| = sqrt(3) n0 / 27 (printed 0.0641)
    assert round(np.max(np.abs(biped.theta_first(tau, 1.0))), 4) == 0.0641
    # the paper prints Delta phi = -0.136 for the periodic solution; the formula gives -2/15
    assert round(gait.delta_phi, 3) == -0.136
    assert np.isclose(biped.delta_phi_approx(1.0, 1.0, 2.0), -2 / 15, rtol=1e-15)
    # l_y0 between -(2/315) n1^2 and the resummed -(2/315) n1^2 / (1 - n1^2/15); independent of theta0
    assert -2 / 315 / (1 - 1 / 15) < gait.ly0 < -2 / 315
    assert np.isclose(ns["tilted"].ly0, gait.ly0, rtol=1e-10, atol=0)
    # comfortable gait: R = (0, 0, Mg) exactly; friction margin K Mg
    assert np.allclose(ns["motion"].R, [0.0, 0.0, ns["P"]], rtol=1e-12, atol=1e-9)
    assert np.isclose(ns["f"]["friction"]["worst_margin"], 0.5 * ns["P"], rtol=1e-12)


def test_hexapod_guide_values_against_closed_forms_and_printed_values() -> None:
    ns = run_guide("hexapod.md")
    est = ns["est"]
    # section 4 at k = 160: fast ~14 Hz, slow ~1.2 Hz (gamma = 1.5e5; the printed 1.5e8 gives tens of Hz)
    assert round(est.fast_hz) == 14 and round(est.slow_hz, 1) == 1.2
    assert np.isclose(est.fast_hz, np.sqrt(160 * 5e4 / 1e3) / (2 * np.pi), rtol=1e-12)
    assert np.isclose(est.slow_hz, np.sqrt(1.5e5 / (1e3 + 160 * 10.0)) / (2 * np.pi), rtol=1e-12)
    # (3.6): a2 = ... + beta beta0; the printed form lacks beta beta0 = 50 * 3e4
    assert np.isclose(ns["p"].coeffs[2] - ns["printed"].coeffs[2], 50 * 3e4, rtol=1e-12)
    # (3.7) asymptote (c beta0 + gamma beta) / (2 k c Mn) for the heaviest mode
    Mn = ns["Mn"].ravel().max()
    assert np.isclose(ns["iso"].stability_degree_asymptote(1e4), (5e4 * 3e4 + 1.5e5 * 50) / (2e4 * 5e4 * Mn), rtol=1e-12)
    # 6N + 12 roots; the static response of (3.8) is 1/gamma
    assert len(ns["cr"]) == 6 * 6 + 12
    H0 = np.abs(ns["hexapod"].mode_response(ns["iso"], 160.0, [0.0]))[0]
    assert np.allclose(H0, 1 / 1.5e5, rtol=1e-12)
    # the MSU machine: translational mass with fixed feet of the order of the paper's M ~ 10 kg
    assert 5.0 < ns["built"]["A"][0, 0] < 20.0


def test_sweeps_guide_crossings_against_the_closed_form_hurwitz_boundary() -> None:
    ns = run_guide("sweeps.md")
    k_closed, cross = ns["k_closed"], ns["cross"]
    # quartic (3.6): H(k) = 0 at k_closed with omega^2 = a1/a3; redistribution pair at k = -1 - gamma/c
    assert np.isclose(cross[0]["p"], k_closed, rtol=1e-10)
    assert np.isclose(cross[0]["omega"], np.sqrt(ns["a1"] / ns["a3"]), rtol=1e-10)
    assert np.isclose(cross[1]["p"], -1 - 1.5e5 / 5e4, rtol=1e-10) and cross[1]["omega"] == 0.0
    assert np.isclose(ns["gains"].crossings[0].k, k_closed, rtol=1e-12)
    # toy family z^2 + (1 - p) z + 1: crossing at p = 1, omega = 1, dRe z/dp = 1/2
    c = ns["tc"][0]
    assert np.isclose(c["p"], 1.0, rtol=1e-10) and np.isclose(c["omega"], 1.0, rtol=1e-10)
    assert np.isclose(c["dre_dp"], 0.5, rtol=1e-8)
