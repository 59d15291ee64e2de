"""Every public function, class, method and property of walker's domain modules is documented
(invariant over the public API: the names in each module's ``__all__``).

A pybind11 docstring starts with the generated signature line(s); those do not count. What is
checked, per object:

* functions and methods: a summary beyond the signature, and every parameter name (from the
  signature, ``self`` excluded) mentioned in the text;
* classes: a class docstring; the constructor's parameters mentioned in the class or
  ``__init__`` docstring; every public method and property documented as above;
* dataclasses: every field named in the class docstring.
"""
from __future__ import annotations

import dataclasses
import importlib
import inspect
import re

import pytest

MODULES = ["walker.poly", "walker.ode", "walker.linalg", "walker.hexapod", "walker.biped",
           "walker.locus"]

# "1. name(a: int, b: float = 1.0) -> R" / "name(self: C, x: T) -> R" / "Overloaded function."
_SIG = re.compile(r"^(?:\d+\. )?(?P<name>[A-Za-z_]\w*)\((?P<params>.*)\)(?: -> .*)?$")


def _split_params(params: str) -> list[str]:
    """Parameter names of a pybind11 signature's parameter list (top-level commas only)."""
    names, depth, cur, quote = [], 0, "", ""
    for ch in params + ",":
        if quote:
            quote = "" if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "([{<":
            depth += 1
        elif ch in ")]}>":
            depth -= 1
        if ch == "," and depth == 0 and not quote:
            name = cur.strip().split(":")[0].split("=")[0].strip()
            if name and name not in ("*", "/", "self") and not name.startswith("*"):
                names.append(name)
            cur = ""
        else:
            cur += ch
    return names


def split_pybind_doc(name: str, doc: str | None) -> tuple[list[list[str]], str]:
    """(parameter names of each signature, the text without the signature lines)."""
    sigs: list[list[str]] = []
    body: list[str] = []
    for line in (doc or "").splitlines():
        m = _SIG.match(line.strip())
        if m and m.group("name") == name:
            sigs.append(_split_params(m.group("params")))
        elif line.strip() == "Overloaded function.":
            continue
        else:
            body.append(line)
    if len(sigs) > 1:  # overloaded: the first one is the generic (*args, **kwargs)
        sigs = [s for s in sigs if s]
    return sigs, "\n".join(body).strip()


def _mentioned(param: str, text: str) -> bool:
    return re.search(r"(?<![A-Za-z0-9_])" + re.escape(param) + r"(?![A-Za-z0-9_])", text) is not None


def problems_of_callable(qualname: str, obj, extra_text: str = "") -> list[str]:
    """Missing summary / unmentioned parameters of a function or method."""
    out = []
    # walker wraps the extension's callables (walker._args): their docstring is pybind11's
    is_python = (inspect.isfunction(obj) or inspect.ismethod(obj)) \
        and not getattr(obj, "__walker_translated__", False)
    if is_python:
        body = inspect.getdoc(obj) or ""
        params = [[p for p, v in inspect.signature(obj).parameters.items()
                   if p not in ("self", "cls") and v.kind not in (v.VAR_POSITIONAL, v.VAR_KEYWORD)]]
    else:
        name = qualname.rsplit(".", 1)[-1]
        params, body = split_pybind_doc(name, obj.__doc__)
    if not body:
        out.append(f"{qualname}: no docstring beyond the signature")
        return out
    text = body + "\n" + extra_text
    for sig in params:
        missing = [p for p in sig if not _mentioned(p, text)]
        if missing:
            out.append(f"{qualname}: parameters not described: {missing}")
    return out


def problems_of_class(qualname: str, cls) -> list[str]:
    out = []
    cdoc = inspect.cleandoc(cls.__doc__ or "")
    if not cdoc:
        out.append(f"{qualname}: no class docstring")
    if dataclasses.is_dataclass(cls):
        missing = [f.name for f in dataclasses.fields(cls) if not _mentioned(f.name, cdoc)]
        if missing:
            out.append(f"{qualname}: dataclass fields not described: {missing}")
        return out
    init = vars(cls).get("__init__")
    if init is not None and (not inspect.isfunction(init) or getattr(init, "__walker_translated__", False)):
        params, body = split_pybind_doc("__init__", init.__doc__)
        text = cdoc + "\n" + body
        for sig in params:
            missing = [p for p in sig if not _mentioned(p, text)]
            if missing:
                out.append(f"{qualname}.__init__: parameters not described: {missing}")
    for name, member in vars(cls).items():
        if name.startswith("_"):
            continue
        if isinstance(member, property):
            if not (member.__doc__ or "").strip():
                out.append(f"{qualname}.{name}: property without a docstring")
        elif isinstance(member, (staticmethod, classmethod)):
            out += problems_of_callable(f"{qualname}.{name}", getattr(cls, name))
        elif callable(member):
            out += problems_of_callable(f"{qualname}.{name}", member)
        elif type(member).__name__ == "pybind11_static_property" or hasattr(member, "__get__"):
            if not (getattr(member, "__doc__", "") or "").strip():
                out.append(f"{qualname}.{name}: attribute without a docstring")
    return out


def problems_of_module(modname: str) -> list[str]:
    mod = importlib.import_module(modname)
    out = []
    for name in mod.__all__:
        obj = getattr(mod, name)
        qual = f"{modname}.{name}"
        if inspect.isclass(obj):
            out += problems_of_class(qual, obj)
        elif callable(obj):
            out += problems_of_callable(qual, obj)
    return out


def test_signature_parser_on_a_known_pybind_docstring() -> None:
    """The parser the checks rely on (independent check on a literal pybind11 docstring)."""
    doc = ("f(x: numpy.ndarray[numpy.float64[3, 1]], k: float = 1.0, *, method: str = 'a,b') -> dict\n\n"
           "Summary naming x and k.\n")
    sigs, body = split_pybind_doc("f", doc)
    assert sigs == [["x", "k", "method"]]
    assert body == "Summary naming x and k."
    assert problems_of_callable("m.f", type("F", (), {"__doc__": doc})()) == [
        "m.f: parameters not described: ['method']"]


@pytest.mark.parametrize("modname", MODULES)
def test_every_public_name_of_the_module_is_documented(modname: str) -> None:
    problems = problems_of_module(modname)
    assert not problems, "\n".join(problems)


def test_help_of_small_motion_model_describes_the_model_fields_units_and_validation() -> None:
    import pydoc

    import walker.hexapod as hx
    text = pydoc.render_doc(hx.SmallMotionModel, renderer=pydoc.plaintext)
    for needle in ("(1.6)", "kg", "N/m", "symmetry_tol", "rank_tol", "InvalidArgumentError",
                   "legs", "forcing"):
        assert needle in text, needle
