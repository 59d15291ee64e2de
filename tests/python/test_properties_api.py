"""Coverage of the public API by the property-based tests.

The public names of walker.poly, walker.linalg, walker.hexapod, walker.ode, walker.biped,
walker.locus, walker.models and walker.cli are read from each module's ``__all__`` and from its
``.pyi`` stub's ``__all__``. Every one must have a property test — an entry in the REGISTRY of
one of the test_properties_*.py modules — or be in an explicit, justified skip list:

* RESULT_TYPES: result records without a Python constructor (checked: constructing one raises
  pybind11's "No constructor defined", or it is a dataclass the named function returns); their
  instances are checked, field by field, as results of the named entry;
* CONSTANTS: data, not callables (checked: not callable);
* EXCEPTIONS: exception classes (checked: Exception subclasses), raised and checked by the
  entries of their module;
* OTHER: the few remaining names, each with the reason.

A public name added to a module without a property test fails ``test_every_public_name_has_a_
property_test``; a registry entry whose name is no longer public fails ``test_registry_names_are_
public``.
"""
from __future__ import annotations

import ast
import dataclasses
import importlib
import pathlib

import pytest

import walker
import test_properties_biped
import test_properties_cli
import test_properties_hexapod
import test_properties_linalg_ode
import test_properties_locus
import test_properties_models
import test_properties_poly

MODULES = ["poly", "linalg", "hexapod", "ode", "biped", "locus", "models", "cli"]
DOMAIN_TESTS = [test_properties_poly, test_properties_linalg_ode, test_properties_hexapod, test_properties_biped,
                test_properties_locus, test_properties_models, test_properties_cli]


def _merged(attr: str) -> dict:
    out = {}
    for m in DOMAIN_TESTS:
        out.update(getattr(m, attr, {}))
    return out


REGISTRY = _merged("REGISTRY")
RESULT_TYPES = _merged("RESULT_TYPES")
CONSTANTS = _merged("CONSTANTS")
EXCEPTIONS = _merged("EXCEPTIONS")
EXCEPTIONS["walker.cli.CliError"] = "the CLI's bad-input exception, turned into exit code 2 (checked by the walker.cli.main entry)"
OTHER = {
    "walker.cli.build_parser": "the argparse parser; the walker.cli.main entry reads every subcommand and option from it "
                               "and main() calls it on every generated argv",
}


def _stub_all(module: str) -> list[str]:
    path = pathlib.Path(walker.__file__).parent / f"{module}.pyi"
    if not path.exists():
        return []
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "__all__" for t in node.targets):
            return [ast.literal_eval(e) for e in node.value.elts]
    return []


def public_names() -> list[str]:
    names = set()
    for mod in MODULES:
        m = importlib.import_module(f"walker.{mod}")
        for n in list(getattr(m, "__all__", [])) + _stub_all(mod):
            names.add(f"walker.{mod}.{n}")
    return sorted(names)


def _obj(qualname: str):
    mod, _, name = qualname.rpartition(".")
    return getattr(importlib.import_module(mod), name)


def test_every_public_name_has_a_property_test():
    skipped = set(RESULT_TYPES) | set(CONSTANTS) | set(EXCEPTIONS) | set(OTHER)
    missing = [n for n in public_names() if n not in REGISTRY and n not in skipped]
    assert not missing, f"public names without a property test (add a REGISTRY entry): {missing}"
    assert len(public_names()) > 150  # (the modules' __all__ were read: not an empty pass)


def test_registry_names_are_public():
    public = set(public_names())
    stale = [n for n in REGISTRY if n not in public and n.rsplit(".", 1)[0] not in public]
    assert not stale, f"registry entries that are not public names: {stale}"


@pytest.mark.parametrize("name", sorted(RESULT_TYPES))
def test_result_types_have_no_python_constructor_and_are_produced_by_a_tested_entry(name):
    cls = _obj(name)
    assert isinstance(cls, type)
    producer = RESULT_TYPES[name]
    assert producer in REGISTRY, (name, producer)
    if dataclasses.is_dataclass(cls):
        return  # (StanceBoundaries: a plain record the entry's function returns)
    with pytest.raises(TypeError, match="No constructor defined"):
        cls()


@pytest.mark.parametrize("name", sorted(CONSTANTS))
def test_constants_are_not_callable(name):
    assert not callable(_obj(name))


@pytest.mark.parametrize("name", sorted(EXCEPTIONS))
def test_exceptions_are_exception_classes(name):
    cls = _obj(name)
    assert isinstance(cls, type) and issubclass(cls, Exception)
