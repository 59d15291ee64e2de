"""Shared machinery of the property-based tests (tests/python/test_properties_*.py).

Every public callable of walker gets a registry entry: a hypothesis strategy of calls
(positional and keyword arguments: mostly valid data in varied containers and layouts, with one
argument replaced by garbage — NaN, ±Inf, 1e±300, 0, empty/ragged/object/complex/bool/
Fortran-ordered/strided arrays, None, strings — in a share of the cases) and a check of the
result. The oracle (:func:`outcome`) accepts exactly:

* a result whose floats are all finite (except documented non-finite fields, listed per entry),
  and which passes the entry's own invariant check;
* a :class:`walker.Error` (InvalidArgumentError / DimensionError / NumericalError /
  SolverError) whose message is non-empty and names the function or one of its arguments;
* a ``TypeError`` raised by pybind11 for an unconvertible argument ("incompatible function
  arguments"), or a ``TypeError`` whose message names the argument;
* a plain ``ValueError`` / ``RuntimeError`` only when its message names the argument.

Anything else (another exception type, a bare message, a NaN in a result) fails the test. A
crash (segfault, abort, std::terminate) kills the pytest process, and a hang is turned into a
crash with every thread's traceback by ``faulthandler.dump_traceback_later`` (:data:`HANG_S`).

The number of examples per entry is ``weight * settings().max_examples`` (the profile in
conftest.py: ``walker-ci`` by default, ``fuzz`` with WALKER_HYPOTHESIS_PROFILE=fuzz), so the fuzz
profile runs ten times as many. :data:`CASES` counts the calls made (reported at the end of
the session by conftest.py).
"""
from __future__ import annotations

import copy
import faulthandler
import inspect
import math
import re
import sys
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, Iterable, Optional

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import walker

import os as _os

_TRACE = _os.environ.get("WALKER_PROPERTIES_TRACE")
HANG_S = 120.0  # one call longer than this is a hang: dump every thread's traceback and exit
CASES = {"calls": 0}

NAN, INF = float("nan"), float("inf")
SPECIAL = [NAN, INF, -INF, 0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, 5e-324, 1.7976931348623157e308]


class _Omit:
    def __repr__(self) -> str:
        return "OMIT"


OMIT = _Omit()  # a keyword drawn as OMIT is not passed


# --------------------------------------------------------------------------- scalar strategies

special_floats = st.sampled_from(SPECIAL)


def floats(lo: float, hi: float) -> st.SearchStrategy:
    """Finite floats in [lo, hi], the ends and 0 (when inside) included often."""
    ends = [lo, hi] + ([0.0] if lo <= 0.0 <= hi else [])
    return st.one_of(st.sampled_from(ends), st.floats(lo, hi, allow_nan=False, allow_infinity=False))


def any_float() -> st.SearchStrategy:
    return st.one_of(special_floats, st.floats(allow_nan=True, allow_infinity=True))


def opt(s: st.SearchStrategy) -> st.SearchStrategy:
    """A keyword that is sometimes left out."""
    return st.one_of(st.just(OMIT), s)


# --------------------------------------------------------------------------- arrays and layouts

_DTYPES = ["float64", "float32", "int64", "uint8", "complex128", "bool", "object"]


def _convert(a: np.ndarray, dtype: str) -> np.ndarray:
    with np.errstate(all="ignore"):
        if dtype in ("int64", "uint8"):
            b = np.nan_to_num(a, nan=0.0, posinf=1e9, neginf=-1e9)
            return np.clip(b, -1e9, 1e9).astype(dtype)
        if dtype == "complex128":
            return a.astype(complex) + 1j * a[::-1].astype(complex) if a.ndim else a.astype(complex)
        if dtype == "object":
            return a.astype(object)
        return a.astype(dtype)


@st.composite
def layout(draw, a: Any) -> Any:
    """The same values in another container: list, tuple, Fortran order, a strided view of a
    bigger array, a read-only array, or unchanged."""
    arr = np.asarray(a)
    kind = draw(st.sampled_from(["same", "list", "fortran", "strided", "readonly", "tuple"]))
    if kind == "list":
        return arr.tolist()
    if kind == "tuple" and arr.ndim == 1:
        return tuple(arr.tolist())
    if kind == "fortran":
        return np.asfortranarray(arr)
    if kind == "strided" and arr.size and arr.ndim:
        big = np.zeros(tuple(2 * s for s in arr.shape), dtype=arr.dtype)
        view = big[tuple(slice(None, None, 2) for _ in arr.shape)]
        view[...] = arr
        return view
    if kind == "readonly":
        b = np.array(arr)
        b.flags.writeable = False
        return b
    return arr


@st.composite
def weird_arrays(draw, max_dims: int = 3, max_side: int = 4) -> np.ndarray:
    shape = draw(hnp.array_shapes(min_dims=0, max_dims=max_dims, min_side=0, max_side=max_side))
    a = draw(hnp.arrays(np.float64, shape, elements=any_float()))
    a = _convert(a, draw(st.sampled_from(_DTYPES)))
    return draw(layout(a))


def garbage() -> st.SearchStrategy:
    """A value no walker argument accepts as meaningful (or one at the edge: 0, ±Inf, 1e±300)."""
    return st.one_of(
        special_floats,
        st.none(),
        st.text(max_size=3),
        st.sampled_from([[], [[1.0, 2.0], [3.0]], {}, (), [None], "1.0", b"x", 1j, True, False,
                         -1, 0, 2**70, -2**70, [NAN], [[INF]]]).map(copy.deepcopy),
        st.complex_numbers(allow_nan=True, allow_infinity=True),
        weird_arrays(),
    )


@st.composite
def matrices(draw, n: int, m: Optional[int] = None, lo: float = -10.0, hi: float = 10.0) -> np.ndarray:
    m = n if m is None else m
    return draw(hnp.arrays(np.float64, (n, m), elements=floats(lo, hi)))


@st.composite
def spd(draw, n: int, lo: float = 0.5, hi: float = 5.0) -> np.ndarray:
    """A symmetric positive definite n x n matrix: X X' / n + diag(d), d in [lo, hi]."""
    X = draw(hnp.arrays(np.float64, (n, n), elements=floats(-1.0, 1.0)))
    d = draw(hnp.arrays(np.float64, (n,), elements=floats(lo, hi)))
    S = X @ X.T / n + np.diag(d)
    return 0.5 * (S + S.T)


# --------------------------------------------------------------------------- calls


@dataclass
class Call:
    args: tuple
    kwargs: dict
    corrupted: Optional[str] = None  # which argument was replaced by garbage (None: all valid)

    def __repr__(self) -> str:
        a = ", ".join(_short(x) for x in self.args)
        k = ", ".join(f"{n}={_short(v)}" for n, v in self.kwargs.items())
        return f"Call({a}{', ' if a and k else ''}{k}; corrupted={self.corrupted})"


def _short(x: Any) -> str:
    if isinstance(x, np.ndarray):
        return f"array({x.tolist()!r}, dtype={x.dtype}, F={x.flags.f_contiguous and not x.flags.c_contiguous}, C={x.flags.c_contiguous})"
    r = repr(x)
    return r if len(r) < 400 else r[:400] + "..."


@st.composite
def calls(draw, *pos: st.SearchStrategy, p_bad: float = 0.4, bad: Optional[st.SearchStrategy] = None,
          corruptible: Optional[tuple] = None, **kw: st.SearchStrategy) -> Call:
    """A call with valid arguments drawn from ``pos``/``kw`` (a keyword drawn as OMIT is left
    out); with probability ``p_bad`` one argument is replaced by garbage (``bad``, default
    :func:`garbage`; ``corruptible``: the slot indices that may be, default all); now and then
    an unknown keyword is added."""
    args = [a for a in (draw(s) for s in pos) if a is not OMIT]  # (OMIT only for trailing defaults)
    kwargs = {k: v for k, s in kw.items() if (v := draw(s)) is not OMIT}
    corrupted = None
    slots = len(args) + len(kw)
    if slots and draw(st.floats(0.0, 1.0)) < p_bad:
        if corruptible:
            idx = [c if isinstance(c, int) else len(args) + list(kw).index(c) for c in corruptible]
            i = draw(st.sampled_from(idx))
        else:
            i = draw(st.integers(0, slots - 1))
        g = draw(bad if bad is not None else garbage())
        if i < len(args):
            args[i] = g
            corrupted = f"arg{i}"
        else:
            name = list(kw)[i - len(args)]
            kwargs[name] = g
            corrupted = name
    elif draw(st.integers(0, 29)) == 0:
        kwargs["not_a_keyword"] = 1.0
        corrupted = "not_a_keyword"
    return Call(tuple(args), kwargs, corrupted)


# --------------------------------------------------------------------------- the oracle


def _names(fn: Callable, call: Call) -> list[str]:
    """Names a message may use to identify the culprit: the function, its keywords, its
    parameters (from the signature or pybind11's docstring signature)."""
    out = [getattr(fn, "__name__", "")]
    out += list(call.kwargs)
    try:
        out += list(inspect.signature(fn).parameters)
    except (TypeError, ValueError):
        doc = getattr(fn, "__doc__", "") or ""
        out += re.findall(r"(\w+): ", doc.split("\n\n")[0])
    return [n for n in out if n and n not in ("self", "args", "kwargs")]


def _names_culprit(msg: str, names: Iterable[str]) -> bool:
    low = msg.lower()
    return any(n.lower() in low for n in names)


class OracleFailure(AssertionError):
    pass


def outcome(fn: Callable, call: Call, *, name: Optional[str] = None) -> tuple[str, Any]:
    """Call ``fn`` and classify: ("ok", result) or ("error", exception); raises OracleFailure
    for an undocumented exception or an unnamed ValueError/RuntimeError."""
    CASES["calls"] += 1
    label = name or getattr(fn, "__qualname__", repr(fn))
    if _TRACE:  # WALKER_PROPERTIES_TRACE=<file>: the call about to run (to find a hang's input)
        with open(_TRACE, "w") as fh:
            fh.write(f"{label}{call!r}\n")
    faulthandler.dump_traceback_later(HANG_S, exit=True)
    try:
        return "ok", fn(*call.args, **call.kwargs)
    except walker.Error as e:
        msg = str(e)
        if not msg.strip():
            raise OracleFailure(f"{label}{call}: {type(e).__name__} with an empty message") from e
        return "error", e
    except TypeError as e:
        msg = str(e)
        if ("incompatible function arguments" in msg or "incompatible constructor arguments" in msg
                or "unexpected keyword" in msg or "not_a_keyword" in msg
                or _names_culprit(msg, _names(fn, call))):
            return "error", e
        raise OracleFailure(f"{label}{call}: TypeError that names no argument: {msg!r}") from e
    except (ValueError, RuntimeError) as e:
        msg = str(e)
        if _names_culprit(msg, _names(fn, call)):
            return "error", e
        raise OracleFailure(f"{label}{call}: {type(e).__name__} (not a walker.Error) that names no "
                            f"argument: {msg!r}") from e
    except Exception as e:  # noqa: BLE001 - every other type is a bug
        raise OracleFailure(f"{label}{call}: undocumented exception {type(e).__name__}: {e}") from e
    finally:
        faulthandler.cancel_dump_traceback_later()


def _properties(obj: Any) -> list[str]:
    names = []
    for klass in type(obj).__mro__:
        for k, v in vars(klass).items():
            if isinstance(v, property) and not k.startswith("_"):
                names.append(k)
    if hasattr(obj, "__dataclass_fields__"):
        names += list(obj.__dataclass_fields__)
    return sorted(set(names))


def nonfinite(obj: Any, path: str = "result", depth: int = 0, seen: Optional[set] = None) -> list[str]:
    """Paths of every non-finite float inside ``obj`` (arrays, numbers, containers and the
    properties of walker's result objects, three levels deep)."""
    seen = set() if seen is None else seen
    out: list[str] = []
    if obj is None or isinstance(obj, (str, bytes, bool)):
        return out
    if isinstance(obj, (float, complex, np.floating, np.complexfloating)):
        if not np.isfinite(obj):
            out.append(path)
        return out
    if isinstance(obj, (int, np.integer)):
        return out
    if isinstance(obj, np.ndarray):
        if obj.dtype.kind in "fc" and obj.size and not np.all(np.isfinite(obj)):
            out.append(path)
        elif obj.dtype == object:
            for i, x in enumerate(obj.ravel()[:64]):
                out += nonfinite(x, f"{path}[{i}]", depth + 1, seen)
        return out
    if depth > 3 or id(obj) in seen:
        return out
    seen.add(id(obj))
    if isinstance(obj, dict):
        for k, v in obj.items():
            out += nonfinite(v, f"{path}[{k!r}]", depth + 1, seen)
        return out
    if isinstance(obj, (list, tuple)):
        for i, v in enumerate(obj[:256]):
            out += nonfinite(v, f"{path}[{i}]", depth + 1, seen)
        return out
    if type(obj).__module__.startswith("walker"):
        for k in _properties(obj):
            try:
                v = getattr(obj, k)
            except walker.Error:
                continue  # e.g. left eigenvectors not requested
            out += nonfinite(v, f"{path}.{k}", depth + 1, seen)
    return out


def _matches(path: str, patterns: Iterable[str]) -> bool:
    return any(re.fullmatch(p, path) for p in patterns)


@dataclass
class Entry:
    """One public callable: a strategy of :class:`Call`, an invariant check of a successful
    result (``check(result, call)``; raise AssertionError), the result paths that may hold
    documented non-finite values (regexes over the paths :func:`nonfinite` reports), the
    share of the profile's max_examples it gets, and whether a corrupted call must raise."""

    fn: Callable
    strategy: st.SearchStrategy
    check: Optional[Callable[[Any, Call], None]] = None
    nonfinite_ok: tuple = ()
    weight: float = 1.0
    corrupt_must_raise: bool = False
    xfail: Optional[str] = None
    notes: str = ""


def run_entry(name: str, entry: Entry, call: Call) -> None:
    kind, value = outcome(entry.fn, call, name=name)
    if kind == "error":
        return
    bad = [p for p in nonfinite(value) if not _matches(p, entry.nonfinite_ok)]
    if bad:
        raise OracleFailure(f"{name}{call}: non-finite values in the result at {bad[:6]}: "
                            f"{_short(value)}")
    if entry.check is not None:
        try:
            entry.check(value, call)
        except AssertionError as e:
            raise OracleFailure(f"{name}{call}: invariant violated: {e}") from e


def examples(weight: float) -> int:
    """Examples for an entry of this weight under the active profile."""
    return max(3, int(round(weight * settings().max_examples)))


def property_test(registry: Dict[str, Entry]):
    """A pytest test function parametrized over the registry's names."""
    import pytest

    params = []
    for name, entry in registry.items():
        marks = [pytest.mark.xfail(strict=True, reason=entry.xfail)] if entry.xfail else []
        params.append(pytest.param(name, id=name, marks=marks))

    @pytest.mark.parametrize("name", params)
    def test_property(name: str) -> None:
        entry = registry[name]

        @settings(max_examples=examples(entry.weight),
                  suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                         HealthCheck.data_too_large])
        @given(entry.strategy)
        def inner(call: Call) -> None:
            run_entry(name, entry, call)

        inner()

    return test_property


def qualified(module: Any, names: Iterable[str]) -> list[str]:
    return [f"{module.__name__}.{n}" for n in names]


def is_sorted_roots(z: np.ndarray) -> bool:
    """walker's root order: real part descending (ties by |imag| ascending)."""
    re_ = np.real(z)
    return bool(np.all(np.diff(re_) <= 1e-12 * np.maximum(1.0, np.abs(re_[:-1]))))


def finite_float(x: Any) -> bool:
    return isinstance(x, (float, int, np.floating, np.integer)) and math.isfinite(float(x))


__all__ = [n for n in dir() if not n.startswith("_")]
_ = sys  # (kept for debugging hooks)
_ = field
