"""The README's Python examples run as printed (documentation invariant): every ```python
block, in order, in one namespace."""
from __future__ import annotations

import pathlib
import re

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


TOUR = README.parent / "docs" / "guides" / "api-tour.md"


def python_blocks(path: pathlib.Path = README) -> list[str]:
    return re.findall(r"```python\n(.*?)```", path.read_text(encoding="utf-8"), flags=re.S)


def test_readme_has_python_examples() -> None:
    assert len(python_blocks()) >= 1 and len(python_blocks(TOUR)) >= 5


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
    s = wp.stable_gain_intervals(ns["p0"], ns["p1"], 0.0, 1e6)   # "[0, 1e6]", no crossings
    assert len(s.intervals) == 1 and s.contains(0.0) and s.contains(1e6) and not s.crossings


def test_api_tour_examples_run_and_print_true_numbers(monkeypatch) -> None:
    # the README's API tour, moved into docs/guides/api-tour.md: its blocks in order, one namespace
    monkeypatch.chdir(README.parent)
    ns: dict[str, object] = {}
    for block in python_blocks(TOUR):
        exec(compile(block, str(TOUR), "exec"), ns)  # noqa: S102 - our own documentation
    wp = ns["wp"]
    assert list(wp.roots([1.0, -3.0, 2.0])) == [2.0, 1.0]     # the walker.poly example: [2, 1]
    assert ns["cr"].stable and len(ns["cr"].values) == 48


def test_readme_stage_table_is_the_default_run_of_run_tests_sh() -> None:
    # the claims that drift: the stages `make test` runs (scripts/run_tests.sh's default list,
    # "a+b" side by side) are exactly the README's stage table, plus `cpp` (make test-cpp)
    root = README.parents[0]
    script = (root / "scripts" / "run_tests.sh").read_text(encoding="utf-8")
    m = re.search(r"\|\| stages=\(([^)]*)\)", script)
    assert m, "the default stage list of scripts/run_tests.sh"
    default = {s for item in m.group(1).split() for s in item.split("+")}
    text = README.read_text(encoding="utf-8")
    table = text.split("| stage | what |", 1)[1].split("\n\n", 1)[0]
    listed = set(re.findall(r"^\| `([a-z0-9]+)` \|", table, flags=re.M))
    assert listed == default, (sorted(listed), sorted(default))
    for stage in default | {"cpp"}:
        assert re.search(rf"^  {stage}\)", script, flags=re.M), f"run_tests.sh has no stage {stage}"


def test_readme_install_commands_use_the_distribution_name() -> None:
    # "pip install <name>" anywhere in the README names pyproject's distribution, never the
    # unrelated PyPI project "walker"; `pip install .` is the source install
    pyproject = (README.parents[0] / "pyproject.toml").read_text(encoding="utf-8")
    name = re.search(r'^name = "([^"]+)"', pyproject, flags=re.M).group(1)
    assert name != "walker"
    text = README.read_text(encoding="utf-8")
    installs = re.findall(r"pip install (?:-[-\w]+ )*\"?([\w.\-\[\],]+)", text)
    assert installs, "the README shows pip install commands"
    extras = set(re.findall(r"^(\w+) = \[", pyproject.split("[project.optional-dependencies]")[1].split("\n[")[0],
                            flags=re.M))
    for target in installs:
        base, _, rest = target.partition("[")
        assert base in (".", name), target
        for extra in filter(None, rest.rstrip("]").split(",")):
            assert extra in extras, f"{target}: no extra '{extra}' in pyproject.toml ({sorted(extras)})"
