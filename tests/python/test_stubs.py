"""The .pyi stubs agree with the runtime modules (parsed with ast, no type checker needed)."""
from __future__ import annotations

import ast
import importlib
import inspect
from pathlib import Path

import pytest

MODULES = ["walker", "walker.poly", "walker.ode", "walker.linalg", "walker.hexapod",
           "walker.biped", "walker.locus", "walker.models", "walker.plot"]


def stub_path(modname: str) -> Path:
    mod = importlib.import_module(modname)
    path = Path(mod.__file__)
    return path.with_name("__init__.pyi") if path.name == "__init__.py" else path.with_suffix(".pyi")


def stub_names(modname: str) -> tuple[set[str], dict[str, set[str]]]:
    """Top-level names the stub defines or re-exports (``import x as x``) and, per class, the
    names of its methods and properties (annotated instance attributes are not class
    attributes at runtime and are left out)."""
    tree = ast.parse(stub_path(modname).read_text())
    names: set[str] = set()
    members: dict[str, set[str]] = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
            if isinstance(node, ast.ClassDef):
                members[node.name] = {b.name for b in node.body if isinstance(b, ast.FunctionDef)}
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets if isinstance(t, ast.Name))
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            names.update(a.asname for a in node.names if a.asname and a.asname == a.name)
    return names, members


def stub_all(modname: str) -> list[str]:
    """The literal ``__all__ = [...]`` of the stub."""
    tree = ast.parse(stub_path(modname).read_text())
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Name) and t.id == "__all__" for t in node.targets):
            return list(ast.literal_eval(node.value))
    raise AssertionError(f"{stub_path(modname).name} has no literal __all__")


@pytest.mark.parametrize("modname", MODULES)
def test_every_name_in_all_appears_in_the_stub(modname: str) -> None:
    mod = importlib.import_module(modname)
    names, _ = stub_names(modname)
    missing = [n for n in mod.__all__ if n not in names]
    assert not missing, f"{stub_path(modname).name} lacks {missing}"
    assert sorted(stub_all(modname)) == sorted(mod.__all__)


@pytest.mark.parametrize("modname", MODULES)
def test_every_public_stub_name_exists_at_runtime(modname: str) -> None:
    mod = importlib.import_module(modname)
    names, members = stub_names(modname)
    public = {n for n in names if not n.startswith("_")}
    assert not [n for n in public if not hasattr(mod, n)]
    for cls, ms in members.items():
        runtime = getattr(mod, cls)
        absent = [m for m in ms if not hasattr(runtime, m)]
        assert not absent, f"{modname}.{cls} lacks {absent}"


@pytest.mark.parametrize("modname", ["walker.poly", "walker.ode", "walker.linalg", "walker.hexapod", "walker.locus",
                                     "walker.biped"])
def test_every_public_runtime_function_is_in_all_and_documented(modname: str) -> None:
    mod = importlib.import_module(modname)
    public = {n for n, v in vars(mod).items()
              if not n.startswith("_") and (inspect.isclass(v) or callable(v))
              and not inspect.ismodule(v)}
    assert public <= set(mod.__all__), public - set(mod.__all__)
    for n in mod.__all__:
        obj = getattr(mod, n)
        if callable(obj):
            assert obj.__doc__, f"{modname}.{n} has no docstring"
