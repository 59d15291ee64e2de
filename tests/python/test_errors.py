"""The exception hierarchy of walker (src/bindings/errors.cpp) and its translation."""
from __future__ import annotations

import pytest

import walker
from walker import poly


def test_error_hierarchy_matches_documented_contract() -> None:
    assert issubclass(walker.Error, Exception)
    assert issubclass(walker.InvalidArgumentError, ValueError)
    assert issubclass(walker.InvalidArgumentError, walker.Error)
    assert issubclass(walker.DimensionError, walker.InvalidArgumentError)
    assert issubclass(walker.NumericalError, RuntimeError)
    assert issubclass(walker.NumericalError, walker.Error)
    assert issubclass(walker.SolverError, walker.NumericalError)
    for cls in (walker.InvalidArgumentError, walker.DimensionError, walker.NumericalError,
                walker.SolverError):
        assert issubclass(cls, walker.Error)
    # the two branches stay apart
    assert not issubclass(walker.InvalidArgumentError, RuntimeError)
    assert not issubclass(walker.NumericalError, ValueError)


def test_error_types_are_named_in_the_walker_namespace() -> None:
    for name in ("Error", "InvalidArgumentError", "DimensionError", "NumericalError",
                 "SolverError"):
        cls = getattr(walker, name)
        assert cls.__name__ == name and cls.__module__ == "walker"
        assert cls.__doc__


def test_cpp_exceptions_arrive_as_their_python_classes() -> None:
    with pytest.raises(walker.DimensionError):
        poly.roots([[1.0, 2.0]])
    with pytest.raises(walker.InvalidArgumentError) as info:
        poly.roots([0.0, 0.0])
    assert type(info.value) is walker.InvalidArgumentError
    with pytest.raises(walker.NumericalError) as info2:
        poly.Polynomial([1e300, 1.0]) * 1e300  # the product overflows
    assert type(info2.value) is walker.NumericalError
    with pytest.raises(walker.Error):
        poly.roots([])
