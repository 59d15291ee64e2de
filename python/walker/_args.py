"""The argument-type boundary of the extension walker._core (private).

pybind11 rejects an argument it cannot convert with a ``TypeError`` that lists every overload
("incompatible function arguments" / "incompatible constructor arguments"). walker's contract
is :class:`walker.InvalidArgumentError` naming the function, the argument and the reason, so
:func:`install` wraps, once, at import time, every public function of the ``walker._core``
submodules and every method, static method and constructor of their bound classes. The
wrapper is a ``try``/``except TypeError``: it costs one Python call frame per call and does
work only when such an error arrives. It then re-raises :class:`InvalidArgumentTypeError` —
a subclass of both :class:`walker.InvalidArgumentError` (hence a :class:`ValueError`) and
:class:`TypeError`, so code that caught pybind11's ``TypeError`` keeps working — whose message
is ``"<function>: argument '<name>' must be <expected>, got <type>"``, the first argument that
does not convert, read from the pybind11 signature in the docstring.
"""
from __future__ import annotations

import functools
import importlib
import re
import types

from ._core import InvalidArgumentError

_MARKERS = ("(): incompatible function arguments", "(): incompatible constructor arguments")


class InvalidArgumentTypeError(InvalidArgumentError, TypeError):
    """An argument of a walker function has a type that does not convert to the parameter's type.
    Both a :class:`walker.InvalidArgumentError` (a :class:`ValueError`) and a :class:`TypeError`."""


# ------------------------------------------------------------------ pybind11 signatures

def _split_top(text: str, sep: str = ",") -> list:
    """`text` split at `sep` outside brackets and quotes."""
    parts, depth, quote, cur = [], 0, None, []
    for ch in text:
        if quote:
            cur.append(ch)
            if ch == quote:
                quote = None
            continue
        if ch in "'\"":
            quote = ch
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == sep and depth == 0:
            parts.append("".join(cur))
            cur = []
            continue
        cur.append(ch)
    if cur:
        parts.append("".join(cur))
    return [p.strip() for p in parts if p.strip()]


def _signatures(doc: str, name: str) -> list:
    """The overloads' parameter lists: each a list of (name, annotation, has_default, kind)."""
    sigs = []
    for line in (doc or "").splitlines():
        line = re.sub(r"^\s*\d+\.\s*", "", line.strip())
        if not line.startswith(name + "("):
            continue
        depth, end = 0, None
        for i in range(len(name), len(line)):
            if line[i] == "(":
                depth += 1
            elif line[i] == ")":
                depth -= 1
                if depth == 0:
                    end = i
                    break
        if end is None:
            continue
        params, kind = [], "pos"
        parts = _split_top(line[len(name) + 1:end])
        if any(part.startswith("*") and part != "*" for part in parts):
            continue  # the "f(*args, **kwargs)" header of an overloaded function
        for part in parts:
            if part == "*":
                kind = "kw"
                continue
            if part == "/":
                continue
            pname, _, rest = part.partition(":")
            annot, has_default = rest, False
            bits = _split_top(rest, "=")
            if len(bits) > 1 or "=" in rest:
                annot, has_default = rest.split("=", 1)[0], True
            params.append((pname.strip(), annot.strip(), has_default, kind))
        sigs.append(params)
    return sigs


def _resolve(path: str):
    module, _, attr = path.rpartition(".")
    try:
        return getattr(importlib.import_module(module), attr)
    except Exception:  # noqa: BLE001 - an unknown name is just not checked
        return None


def _describe(annot: str) -> str:
    """A reader's name for a pybind11 annotation."""
    a = annot.strip()
    if a.startswith("typing.Optional[") or a.endswith("| None"):
        inner = a[len("typing.Optional["):-1] if a.startswith("typing.Optional[") else a[:-len("| None")]
        return _describe(inner) + " or None"
    if "SupportsFloat" in a or a == "float":
        return "a real number"
    if "SupportsInt" in a or a == "int" or a == "typing.SupportsIndex":
        return "an integer"
    if a == "bool":
        return "a bool"
    if a == "str":
        return "a string"
    if "NDArray" in a or "ArrayLike" in a:
        kind = "complex numbers" if "complex" in a else "real numbers"
        shape = re.search(r'"\[([^\]]*)\]"', a)
        if shape:
            dims = [d.strip() for d in shape.group(1).split(",")]
            if len(dims) == 2 and dims[1] == "1":
                return f"a 1-D array of {kind}" + (f" of length {dims[0]}" if dims[0].isdigit() else "")
            if all(d.isdigit() for d in dims):
                return f"a {'x'.join(dims)} array of {kind}"
            return f"a {len(dims)}-D array of {kind}"
        return f"an array of {kind}"
    if a.startswith(("collections.abc.Sequence[", "list[", "typing.List[")):
        return "a sequence of " + _describe(a[a.index("[") + 1:-1]).split(" ", 1)[-1] + "s"
    if a.startswith("tuple["):
        return "a tuple (" + ", ".join(_describe(x) for x in _split_top(a[6:-1])) + ")"
    if a.startswith(("collections.abc.Callable", "typing.Callable")):
        return "a callable"
    if a == "object":
        return "a value of a supported type (object)"
    if a.startswith("walker._core."):
        return "a " + a.replace("walker._core.", "walker.")
    return a


def _accepts(annot: str, value) -> bool:
    """Whether pybind11 could convert `value` to `annot` (a conservative guess: True if unsure)."""
    a = annot.strip()
    if a == "object" or not a:
        return True
    if a.startswith("typing.Optional[") or a.endswith("| None"):
        if value is None:
            return True
        inner = a[len("typing.Optional["):-1] if a.startswith("typing.Optional[") else a[:-len("| None")]
        return _accepts(inner, value)
    if "SupportsFloat" in a or a == "float":
        if isinstance(value, (str, bytes)):
            return False
        try:
            float(value)      # what pybind11's float caster does (a 1-element array too)
        except (TypeError, ValueError, OverflowError):
            return False
        return True
    if "SupportsInt" in a or a == "int" or a == "typing.SupportsIndex":
        import operator
        try:
            operator.index(value)  # pybind11's int caster takes __index__ objects, never a float
        except TypeError:
            return False
        return True
    if a == "bool":
        import numpy as np
        return isinstance(value, (bool, np.bool_))
    if a == "str":
        return isinstance(value, str)
    if "NDArray" in a or "ArrayLike" in a:
        import numpy as np
        if isinstance(value, (str, bytes)) or value is None:
            return False
        try:
            np.asarray(value, dtype=complex if "complex" in a else float)
        except (TypeError, ValueError):
            return False
        return True
    if a.startswith(("collections.abc.Sequence[", "list[", "typing.List[", "tuple[")):
        if isinstance(value, (str, bytes)) or not hasattr(type(value), "__len__") \
                or not hasattr(type(value), "__getitem__"):
            return False
        inner = a[a.index("[") + 1:-1]
        items = _split_top(inner)
        try:
            seq = list(value)
        except TypeError:
            return False
        if a.startswith("tuple[") and "..." not in inner:
            return len(seq) == len(items) and all(_accepts(t, v) for t, v in zip(items, seq))
        return all(_accepts(items[0], v) for v in seq)
    if a.startswith(("collections.abc.Callable", "typing.Callable")):
        return callable(value)
    if a.startswith("walker._core."):
        cls = _resolve(a)
        return isinstance(value, cls) if isinstance(cls, type) else True
    return True


# expected values of generic ('object') parameters, where the signature cannot say
_HINTS = {
    ("root_locus", "ps"): "a pair (pmin, pmax) or an array of parameter values",
    ("root_locus", "family"): "a walker.locus.AffineQep or a walker.hexapod.SmallMotionModel",
}


def _diagnose(qualname: str, name: str, doc: str, args: tuple, kwargs: dict) -> str:
    sigs = _signatures(doc, name)
    best = None  # (score, message)
    for params in sigs:
        positional = [p for p in params if p[3] == "pos"]
        bound, problem = {}, None
        for p, v in zip(positional, args):
            bound[p[0]] = v
        names = [p[0] for p in params]
        if len(args) > len(positional):
            extra = len(args) - len(positional)
            kw_only = [p[0] for p in params if p[3] == "kw"]
            head = "too many positional arguments"
            if positional:
                last, value = positional[-1], args[len(positional) - 1]
                head = (f"argument '{last[0]}' must be {_HINTS.get((qualname, last[0]), _describe(last[1]))}, "
                        f"got {type(value).__name__}, followed by {extra} extra positional argument(s)")
            problem = (f"{head} (takes {len(positional)} positional: "
                       f"{', '.join(repr(p[0]) for p in positional) or 'none'}"
                       + (f"; keyword-only: {', '.join(repr(k) for k in kw_only)}" if kw_only else "") + ")")
            score = -1
        else:
            score = 0
            for k, v in kwargs.items():
                if k not in names:
                    problem = f"no argument named '{k}' (arguments: {', '.join(names)})"
                    break
                bound[k] = v
            if problem is None:
                for p in params:
                    if p[0] in bound:
                        if not _accepts(p[1], bound[p[0]]):
                            problem = (f"argument '{p[0]}' must be "
                                       f"{_HINTS.get((qualname, p[0]), _describe(p[1]))}, "
                                       f"got {type(bound[p[0]]).__name__}")
                            break
                        score += 1
                    elif not p[2]:
                        problem = f"missing argument '{p[0]}' ({_describe(p[1])})"
                        break
            if problem is None and params:
                # every value passed the (conservative) check: list what was expected and received
                score = -2
                problem = "the arguments do not convert: " + "; ".join(
                    f"'{p[0]}' must be {_describe(p[1])}"
                    + (f", got {type(bound[p[0]]).__name__}" if p[0] in bound else " (not given)")
                    for p in params)
        if problem is not None and (best is None or score > best[0]):
            best = (score, problem)
    if best is None:
        return f"{qualname}: invalid argument types ({', '.join(type(a).__name__ for a in args)})"
    return f"{qualname}: {best[1]}"


# ------------------------------------------------------------------ wrapping

def _wrap(func, qualname: str):
    name = getattr(func, "__name__", qualname.rpartition(".")[2])
    markers = tuple(name + m for m in _MARKERS)

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        try:
            return func(*args, **kwargs)
        except TypeError as e:
            msg = str(e)
            if not msg.startswith(markers):
                raise
            try:
                text = _diagnose(qualname, name, func.__doc__ or msg, args, kwargs)
            except Exception:  # noqa: BLE001 - a signature this parser does not read
                text = (f"{qualname}: invalid argument types "
                        f"({', '.join(type(a).__name__ for a in args)}); {msg.splitlines()[0]}")
        raise InvalidArgumentTypeError(text) from None

    wrapper.__walker_translated__ = True
    return wrapper


def _is_core_function(obj) -> bool:
    return isinstance(obj, types.BuiltinFunctionType) and \
        str(getattr(obj, "__module__", "") or "").startswith("walker._core")


_wrapped_classes: set = set()  # not an attribute of the class: pybind11-stubgen would list it


def _wrap_class(cls) -> None:
    if cls in _wrapped_classes:
        return
    for attr, value in list(cls.__dict__.items()):
        if attr.startswith("_") and not (attr.startswith("__") and attr.endswith("__")):
            continue
        qual = cls.__name__ if attr == "__init__" else f"{cls.__name__}.{attr}"
        kind = type(value).__name__
        if kind == "instancemethod":
            setattr(cls, attr, _wrap(value.__func__, qual))
        elif isinstance(value, staticmethod) and _is_core_function(value.__func__):
            setattr(cls, attr, staticmethod(_wrap(value.__func__, qual)))
    _wrapped_classes.add(cls)


def install(module) -> None:
    """Wrap the public functions of the extension submodule `module` and the methods of its
    classes in place (idempotent)."""
    for attr, value in list(vars(module).items()):
        if attr.startswith("_"):
            continue
        if _is_core_function(value) and not getattr(value, "__walker_translated__", False):
            setattr(module, attr, _wrap(value, attr))
        elif isinstance(value, type) and str(value.__module__).startswith("walker._core") \
                and not issubclass(value, BaseException):
            _wrap_class(value)


def install_all() -> None:
    from . import _core
    for sub in ("poly", "linalg", "hexapod", "locus", "ode", "biped"):
        mod = getattr(_core, sub, None)
        if mod is not None:
            install(mod)
