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
    assert ns["cr"].stable and len(ns["cr"].values) == 48
