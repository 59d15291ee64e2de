"""The argument-type contract at the Python boundary: a wrong argument type never shows
pybind11's overload dump; it raises walker.InvalidArgumentError (also a TypeError) naming the
function and a parameter of the callable, with the expected and the received type."""
import inspect
import re

import pytest

import walker
from walker import biped, hexapod, linalg, locus, ode, poly

MODULES = (poly, linalg, hexapod, locus, ode, biped)
DUMP = ("incompatible function arguments", "incompatible constructor arguments")


def _params(func) -> list:
    """Parameter names from the pybind11 signature lines of the docstring, or from inspect."""
    doc = func.__doc__ or ""
    names = re.findall(r"[(,]\s*\*?\s*([A-Za-z_][A-Za-z0-9_]*)\s*:", doc)
    try:
        names += list(inspect.signature(func).parameters)
    except (TypeError, ValueError):
        pass
    return names


def _required(func) -> int:
    """The number of positional parameters without default in the first signature (self too)."""
    doc = func.__doc__ or ""
    name = func.__name__
    for line in doc.splitlines():
        line = re.sub(r"^\s*\d+\.\s*", "", line.strip())
        if line.startswith(name + "(") and "*args" not in line:
            inner = line[len(name) + 1:line.rfind(") ->") if ") ->" in line else len(line)]
            head = inner.split(", *,")[0].split("*,")[0]
            parts = [p for p in re.split(r",\s*(?![^\[]*\])", head) if p.strip()]
            return sum(1 for p in parts if "=" not in p and p.strip() not in ("*", "/"))
    try:
        sig = inspect.signature(func)
    except (TypeError, ValueError):
        return 1
    return sum(1 for p in sig.parameters.values()
               if p.default is p.empty and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD))


def _core_callables():
    """(label, callable, is_method) for every public callable the domain modules take from
    walker._core: functions, constructors, methods and static methods of the bound classes."""
    seen = set()
    for mod in MODULES:
        for name in mod.__all__:
            obj = getattr(mod, name)
            if isinstance(obj, type):
                if not str(obj.__module__).startswith("walker._core") or issubclass(obj, BaseException):
                    continue
                if obj in seen:
                    continue
                seen.add(obj)
                # result types have no constructor (pybind11's "No constructor defined!")
                if getattr(vars(obj).get("__init__"), "__walker_translated__", False):
                    yield f"{mod.__name__}.{name}", obj, False
                for attr, value in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(value, staticmethod):
                        yield f"{mod.__name__}.{name}.{attr}", value.__func__, False
                    elif inspect.isfunction(value) and getattr(value, "__walker_translated__", False):
                        yield f"{mod.__name__}.{name}.{attr}", value, True
            elif callable(obj) and getattr(obj, "__walker_translated__", False):
                yield f"{mod.__name__}.{name}", obj, False


CALLABLES = list(_core_callables())

# No public callable accepts object() or a str for all its required arguments: the result types
# without a constructor (RouthCount, QepResult, PeriodicGait, ...) are left out of the walk above,
# since pybind11's "No constructor defined!" TypeError is their documented behaviour; every other
# callable is walked without exception.


def _check(label, exc_info, func):
    e = exc_info.value
    msg = str(e)
    assert not any(d in msg for d in DUMP), f"{label}: pybind11 dump reached the user: {msg}"
    assert isinstance(e, walker.InvalidArgumentError), f"{label}: {type(e).__name__}: {msg}"
    names = _params(func.__init__ if isinstance(func, type) else func)
    assert any(f"'{n}'" in msg for n in names), f"{label}: message names no parameter of {names}: {msg}"


def test_the_walk_covers_every_domain_module():
    """Invariant: every module contributes functions and classes to the walk."""
    labels = [label for label, _, _ in CALLABLES]
    for mod in MODULES:
        assert any(label.startswith(mod.__name__ + ".") for label in labels), mod.__name__
    assert len(CALLABLES) > 150


@pytest.mark.parametrize("label,func,is_method", CALLABLES, ids=[c[0] for c in CALLABLES])
def test_object_everywhere_raises_invalid_argument_naming_a_parameter(label, func, is_method):
    """Closed form of the contract: object() for every required argument (self included for a
    method) raises InvalidArgumentError naming a parameter, never pybind11's dump."""
    n = max(_required(func.__init__ if isinstance(func, type) else func) - (1 if isinstance(func, type) else 0), 1)
    with pytest.raises(Exception) as info:
        func(*[object()] * n)
    if not isinstance(info.value, TypeError) and isinstance(info.value, walker.Error):
        # converted by the C++ side (a generic 'object' parameter): walker's own message
        assert not any(d in str(info.value) for d in DUMP)
        return
    _check(label, info, func)


@pytest.mark.parametrize("label,func,is_method", CALLABLES, ids=[c[0] for c in CALLABLES])
def test_string_for_every_argument_raises_invalid_argument(label, func, is_method):
    """A str for every required argument: walker's error (InvalidArgumentError naming a
    parameter), never the dump."""
    n = max(_required(func.__init__ if isinstance(func, type) else func) - (1 if isinstance(func, type) else 0), 1)
    try:
        func(*["x"] * n)
    except walker.Error as e:
        assert not any(d in str(e) for d in DUMP)
        if isinstance(e, TypeError):
            names = _params(func.__init__ if isinstance(func, type) else func)
            assert any(f"'{p}'" in str(e) for p in names), str(e)
    except TypeError as e:
        pytest.fail(f"{label}: TypeError outside walker's hierarchy: {e}")
    else:
        pytest.fail(f"{label}: accepted {n} strings")


def test_examples_from_the_report_name_the_argument_and_the_types():
    """Printed messages: the three calls users reported."""
    model = hexapod.SmallMotionModel  # noqa: F841 - the class is wrapped in place
    with pytest.raises(walker.InvalidArgumentError) as info:
        locus.root_locus(object(), -50, 1000)
    assert "root_locus: argument 'ps'" in str(info.value) and "got int" in str(info.value)
    assert "pair (pmin, pmax)" in str(info.value)
    with pytest.raises(walker.InvalidArgumentError, match=r"roots: argument 'p'"):
        poly.roots("x")
    with pytest.raises(walker.InvalidArgumentError, match=r"roots: argument 'return_error' must be a bool, got str"):
        poly.roots([1, 2], return_error="x")
    with pytest.raises(walker.InvalidArgumentError, match=r"^Body: argument 'mass' must be a real number, got str$"):
        biped.Body("heavy", 9.81, [[1, 0, 0], [0, 1, 0], [0, 0, 1]])


def test_translated_error_is_also_a_type_error_and_hides_the_dump():
    """Invariant: the translated exception is a ValueError and a TypeError, without the
    pybind11 error as its cause or context."""
    with pytest.raises(TypeError) as info:
        biped.ReducedParams("a", 1.0, 0.1)
    e = info.value
    assert isinstance(e, ValueError) and isinstance(e, walker.InvalidArgumentError)
    assert e.__cause__ is None and e.__suppress_context__
    assert "ReducedParams: argument 'n0' must be a real number, got str" == str(e)


def test_method_with_a_wrong_type_names_the_method_and_argument():
    """Printed value: a bound method's wrong argument names Class.method and the argument."""
    p = poly.Polynomial([1.0, 2.0, 3.0])
    with pytest.raises(walker.InvalidArgumentError) as info:
        p.derivative("x")
    assert str(info.value).startswith("Polynomial.derivative: argument '")


def test_keyword_errors_name_the_keyword():
    """Printed value: an unknown keyword and a keyword of the wrong type."""
    with pytest.raises(walker.InvalidArgumentError, match=r"no argument named 'bogus'"):
        poly.roots([1, 2], bogus=1)
    with pytest.raises(walker.InvalidArgumentError, match=r"argument 'strip_leading_zeros' must be a bool"):
        poly.roots([1, 2], strip_leading_zeros=object())


def test_correct_calls_are_unchanged():
    """Independent computation: the wrapped roots equal numpy's."""
    import numpy as np
    r = poly.roots([1.0, -3.0, 2.0])
    assert np.allclose(sorted(r.real), sorted(np.roots([1.0, -3.0, 2.0]).real))
    assert poly.roots.__name__ == "roots" and poly.roots.__doc__.startswith("roots(")


def _instances():
    """One real value of each of several bound classes, for the methods' non-self arguments."""
    machine = hexapod.msu_hexapod()
    model = hexapod.build_model(machine, *walker.models.MSU_STANCE)["model"]
    params = biped.ReducedParams(1.0, 1.0, 0.1)
    return [
        poly.Polynomial([1.0, 2.0, 3.0]),
        poly.stable_gain_intervals([1.0, 2.0, 3.0], [0.0, 1.0, 1.0], -10.0, 10.0),
        linalg.QuadraticEigenSolver(),
        machine,
        model,
        hexapod.characteristic_roots(model, 1.0),
        locus.gain_family(model) if hasattr(locus, "gain_family") else model,
        params,
        biped.find_periodic_gait(1.0, 1.0, 0.1),
        biped.TaylorOptions(),
        biped.PeriodicOptions(),
    ]


def _method_cases():
    cases = []
    for inst in _instances():
        cls = type(inst)
        for attr, value in vars(cls).items():
            if attr.startswith("_") or not getattr(value, "__walker_translated__", False):
                continue
            if isinstance(value, staticmethod):
                continue
            n = _required(value) - 1  # without self
            if n >= 1:
                cases.append((f"{cls.__name__}.{attr}", inst, attr, n))
    return cases


METHOD_CASES = _method_cases()


def test_the_method_walk_is_not_empty():
    """Invariant: real instances contribute methods with arguments to the walk."""
    assert len(METHOD_CASES) >= 5


@pytest.mark.parametrize("bad", [object(), "x"], ids=["object", "str"])
@pytest.mark.parametrize("label,inst,attr,n", METHOD_CASES, ids=[c[0] for c in METHOD_CASES])
def test_method_of_a_real_instance_with_wrong_types(label, inst, attr, n, bad):
    """A wrong type for every non-self argument of a method of a real instance: walker's error,
    never the dump; a translated TypeError names a parameter of the method."""
    method = getattr(inst, attr)
    try:
        method(*[bad] * n)
    except walker.Error as e:
        assert not any(d in str(e) for d in DUMP), str(e)
        if isinstance(e, TypeError):
            assert str(e).startswith(label + ": "), str(e)
            assert any(f"'{p}'" in str(e) for p in _params(vars(type(inst))[attr]) if p != "self"), str(e)
    except TypeError as e:
        pytest.fail(f"{label}: TypeError outside walker's hierarchy: {e}")
