"""The README's Python examples run as printed (documentation invariant): every ```python
block, in order, in one namespace."""
from __future__ import annotations

import pathlib
import re

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def python_blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), flags=re.S)


def test_readme_has_python_examples() -> None:
    assert len(python_blocks()) >= 2


def test_readme_python_examples_run_and_print_true_numbers() -> None:
    ns: dict[str, object] = {}
    for block in python_blocks():
        exec(compile(block, str(README), "exec"), ns)  # noqa: S102 - our own documentation
    # the numbers the Quick start states in its comments
    wp, p = ns["wp"], ns["p"]
    assert wp.is_hurwitz(p)
    assert f"{wp.stability_degree(p):.3f}" == "5.739"
    z = wp.roots(p)                   # "-5.739 ± 4.980i, -11.218 ± 100.537i", dominant first
    assert [f"{v.real:.3f}{v.imag:+.3f}i" for v in z] == [
        "-5.739+4.980i", "-5.739-4.980i", "-11.218+100.537i", "-11.218-100.537i"]
    assert list(wp.roots([1.0, -3.0, 2.0])) == [2.0, 1.0]     # the walker.poly example: [2, 1]
    s = wp.stable_gain_intervals(ns["p0"], ns["p1"], 0.0, 1e6)   # "[0, 1e6]", no crossings
    assert len(s.intervals) == 1 and s.contains(0.0) and s.contains(1e6) and not s.crossings
    assert ns["cr"].stable and len(ns["cr"].values) == 48
