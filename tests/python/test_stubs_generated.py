"""The checked-in type stubs of the extension module (python/walker/_core/*.pyi) are exactly what
pybind11-stubgen generates from the built walker._core (invariant: regenerate into a temporary
directory with scripts/gen_stubs.sh and compare), so a binding change without regenerated
stubs fails here. Also: the stubs cover every public name of every submodule, and the compiled
module still imports with the stub directory next to it."""
from __future__ import annotations

import ast
import difflib
import importlib
import importlib.machinery
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CHECKED_IN = ROOT / "python" / "walker" / "_core"
SUBMODULES = ["poly", "ode", "linalg", "hexapod", "biped", "locus"]


def _stub_files(d: Path) -> list[str]:
    return sorted(str(p.relative_to(d)) for p in d.rglob("*.pyi"))


def test_checked_in_stubs_equal_a_fresh_pybind11_stubgen_run(tmp_path: Path) -> None:
    if importlib.util.find_spec("pybind11_stubgen") is None:
        if os.environ.get("CI"):  # CI installs it through scripts/setup.sh: never skip there
            pytest.fail("pybind11-stubgen is not importable in CI (scripts/setup.sh installs it)")
        pytest.skip("pybind11-stubgen is not importable (scripts/setup.sh installs it into .venv)")
    run = subprocess.run(["bash", str(ROOT / "scripts" / "gen_stubs.sh"), str(tmp_path)],
                         env={**os.environ, "PYTHON": sys.executable}, capture_output=True, text=True)
    assert run.returncode == 0, f"scripts/gen_stubs.sh failed:\n{run.stdout}\n{run.stderr}"
    fresh = tmp_path / "walker" / "_core"
    assert _stub_files(fresh) == _stub_files(CHECKED_IN), "stub files added or removed"
    stale = []
    for name in _stub_files(fresh):
        new, old = (fresh / name).read_text(), (CHECKED_IN / name).read_text()
        if new != old:
            diff = difflib.unified_diff(old.splitlines(), new.splitlines(), f"checked-in/{name}",
                                        f"generated/{name}", lineterm="", n=1)
            stale.append("\n".join(list(diff)[:40]))
    assert not stale, ("python/walker/_core/*.pyi are stale: run `bash scripts/gen_stubs.sh` and "
                       "commit the result\n" + "\n\n".join(stale))


def test_generated_stubs_are_deterministic_no_addresses_or_build_values() -> None:
    """Nothing run-dependent in the checked-in files: no object addresses, no C++ type names
    (stubgen's fallback when a type is not registered), no build versions."""
    for name in _stub_files(CHECKED_IN):
        text = (CHECKED_IN / name).read_text()
        assert " at 0x" not in text, name
        signatures = [ln for ln in text.splitlines() if ln.lstrip().startswith("def ")]
        assert not [ln for ln in signatures if "::" in ln], name  # e.g. 'walker::biped::ReducedParams'
        assert "__version__: str =" not in text and "sundials_version: str =" not in text, name


@pytest.mark.parametrize("sub", SUBMODULES)
def test_stubs_cover_every_public_name_of_the_extension_submodule(sub: str) -> None:
    mod = importlib.import_module(f"walker._core.{sub}")
    tree = ast.parse((CHECKED_IN / f"{sub}.pyi").read_text())
    defined = set()
    members: dict[str, set[str]] = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            defined.add(node.name)
            if isinstance(node, ast.ClassDef):
                members[node.name] = {b.name for b in node.body if isinstance(b, ast.FunctionDef)}
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            defined.add(node.target.id)
    public = {n for n in dir(mod) if not n.startswith("_")}
    assert not public - defined, f"{sub}.pyi lacks {sorted(public - defined)}"
    for cls, names in members.items():
        runtime = {n for n, v in vars(getattr(mod, cls)).items() if not n.startswith("_")}
        assert not runtime - names, f"{sub}.pyi: {cls} lacks {sorted(runtime - names)}"


def test_the_extension_still_imports_as_the_compiled_module_beside_its_stub_package() -> None:
    import walker._core as core
    suffixes = tuple(importlib.machinery.EXTENSION_SUFFIXES)
    assert core.__file__.endswith(suffixes), core.__file__
    assert core.__spec__.origin == core.__file__
    stub_dir = Path(core.__file__).with_name("_core")
    if stub_dir.is_dir():  # installed from a tree with the stubs: they ship next to the .so
        assert _stub_files(stub_dir) == _stub_files(CHECKED_IN)
        assert not (stub_dir / "__init__.py").exists()
    for sub in SUBMODULES:
        assert getattr(core, sub).__name__ == f"walker._core.{sub}"
