"""Property-based tests of walker.models, the TOML model-file loader (hypothesis; machinery in
test_properties_common.py).

Inputs: the example files of examples/models/ mutated structurally (a key removed, a value
replaced by another TOML value — string, integer, float incl. nan/inf, boolean, array, table —,
an unknown key added, kind changed, an array shortened or lengthened, a number scaled by
1e±300), and raw text edits (a slice deleted or duplicated, a byte inserted). Oracles: a load
either succeeds or raises walker.models.ModelFileError (an InvalidArgumentError) whose str is
"file: key: reason" with the key present; a loaded file round-trips — dumps(loads(dumps(m)))
== dumps(m) — and builds its model (small_motion_model / parameters) or raises a walker.Error.
"""
from __future__ import annotations

import math
import pathlib
import tomllib

import numpy as np
from hypothesis import strategies as st

import walker
from test_properties_common import Call, Entry, property_test
from walker import models

EXAMPLES = sorted((pathlib.Path(__file__).resolve().parents[2] / "examples" / "models").glob("*.toml"))
TEXTS = {p.name: p.read_text() for p in EXAMPLES}
DOCS = {name: tomllib.loads(text) for name, text in TEXTS.items()}


# --------------------------------------------------------------------------- a small TOML writer

def _key(k: str) -> str:
    return k if k and all(c.isalnum() or c in "_-" for c in k) else '"' + k.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def to_toml(doc: dict, prefix: str = "") -> str:
    """TOML text of a dict (tables as [sections], lists of dicts as [[arrays of tables]])."""
    lines, tables = [], []
    for k, v in doc.items():
        if isinstance(v, dict):
            tables.append((k, v, False))
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            tables.append((k, v, True))
        else:
            lines.append(f"{_key(k)} = {_value(v)}")
    out = "\n".join(lines) + "\n"
    for k, v, many in tables:
        name = f"{prefix}{_key(k)}"
        for t in (v if many else [v]):
            out += f"\n[[{name}]]\n" if many else f"\n[{name}]\n"
            out += to_toml(t, name + ".")
    return out


def test_toml_writer_round_trips_the_examples():
    for name, doc in DOCS.items():
        assert tomllib.loads(to_toml(doc)) == doc, name


# --------------------------------------------------------------------------- mutations

toml_values = st.one_of(
    st.text(max_size=5), st.integers(-10**20, 10**20), st.floats(allow_nan=True, allow_infinity=True),
    st.booleans(), st.lists(st.floats(-10, 10), max_size=4), st.just([]), st.just([[1.0, 2.0], [3.0]]),
    st.just({"x": 1}), st.just(["a", 1]), st.sampled_from([0, -1, 0.0, -0.0, 1e-300, 1e300, 7]),
)


def _paths(doc, prefix=()):
    """Every (path, value) of the document, tables and arrays included."""
    out = []
    if isinstance(doc, dict):
        for k, v in doc.items():
            out.append((prefix + (k,), v))
            out += _paths(v, prefix + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            out.append((prefix + (i,), v))
            out += _paths(v, prefix + (i,))
    return out


def _parent(doc, path):
    for p in path[:-1]:
        doc = doc[p]
    return doc


@st.composite
def mutated_text(draw) -> Call:
    name = draw(st.sampled_from(sorted(DOCS)))
    import copy
    doc = copy.deepcopy(DOCS[name])
    n = draw(st.integers(0, 3))
    what = []
    for _ in range(n):
        paths = _paths(doc)
        if not paths:
            break
        path, value = draw(st.sampled_from(paths))
        parent = _parent(doc, path)
        op = draw(st.sampled_from(["delete", "replace", "add", "scale", "shorten", "lengthen", "kind"]))
        key = path[-1]
        if op == "delete":
            del parent[key]
        elif op == "replace":
            parent[key] = copy.deepcopy(draw(toml_values))  # (st.just values are shared: never mutate them)
        elif op == "add" and isinstance(value, dict):
            value[draw(st.sampled_from(["extra", "A", "r", "kind", "legs", "unknown_key"]))] = copy.deepcopy(draw(toml_values))
        elif op == "scale" and isinstance(value, (int, float)) and not isinstance(value, bool):
            parent[key] = value * draw(st.sampled_from([0, -1, 1e-300, 1e300, 1e6]))
        elif op == "shorten" and isinstance(value, list) and value:
            parent[key] = value[:-1]
        elif op == "lengthen" and isinstance(value, list) and value:
            parent[key] = value + [value[-1]]
        elif op == "kind":
            doc["kind"] = draw(st.sampled_from(["matrix", "physical_hexapod", "biped", "hexapod", ""]))
        what.append(f"{op} {'.'.join(map(str, path))}")
    text = to_toml(doc)
    raw = draw(st.integers(0, 5)) == 0
    if raw:  # text-level edit: a slice deleted or duplicated, or a byte inserted
        i = draw(st.integers(0, len(text)))
        j = draw(st.integers(i, min(len(text), i + 20)))
        kind = draw(st.sampled_from(["delete", "duplicate", "insert"]))
        if kind == "delete":
            text = text[:i] + text[j:]
        elif kind == "duplicate":
            text = text[:j] + text[i:j] + text[j:]
        else:
            text = text[:i] + draw(st.sampled_from(list("[]{}=\"'#\n,.0e\x00\\"))) + text[i:]
        what.append(f"raw {kind} [{i}:{j}]")
    return Call((text,), {"source": name}, "; ".join(what) or None)


def _load_and_use(text, source):
    try:
        m = models.loads(text, source)
    except models.ModelFileError as e:
        s = str(e)
        assert e.key and e.reason and s.startswith(f"{source}: "), s  # "file: key: reason"
        assert s == f"{e.file}: {e.key}: {e.reason}", s
        raise
    except walker.Error as e:
        raise AssertionError(f"loads raised {type(e).__name__}, not ModelFileError: {e}") from e
    text2 = models.dumps(m)
    m2 = models.loads(text2, source)
    assert models.dumps(m2) == text2  # the dumped form is a fixed point
    if isinstance(m, (models.HexapodFile, models.MatrixFile)):
        model = m.small_motion_model()
        assert model.num_legs >= 3
    else:
        m.parameters()
        m.trajectory()
    return m


def _load_file(tmp_text, source):
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False) as fh:
        fh.write(tmp_text)
    try:
        return models.load(fh.name)
    finally:
        pathlib.Path(fh.name).unlink()


@st.composite
def load_call(draw) -> Call:
    kind = draw(st.sampled_from(["file", "builtin", "missing", "garbage"]))
    if kind == "file":
        c = draw(mutated_text())
        return Call((c.args[0], "x"), {}, c.corrupted)
    if kind == "builtin":
        return Call((None, draw(st.sampled_from(sorted(models.BUILTIN) + ["msu2", ""]))), {}, None)
    if kind == "missing":
        return Call((None, "/nonexistent/model.toml"), {}, "path")
    return Call((None, draw(st.one_of(st.none(), st.integers(), st.just(b"x"), st.just([])))), {}, "source")


def _load(text, source):
    """models.load on a temporary file (text) or a built-in name / bad source (text None)."""
    if text is not None:
        return _load_file(text, source)
    return models.load(source)


def _dumps(name):
    m = models.load(name)
    text = models.dumps(m)
    assert models.dumps(models.loads(text)) == text
    return text


REGISTRY = {
    "walker.models.loads": Entry(_load_and_use, mutated_text(), weight=3.0,
                                 notes="also covers HexapodFile, MatrixFile, BipedFile (their methods run on every loaded file)"),
    "walker.models.load": Entry(_load, load_call(), weight=0.5),
    "walker.models.dumps": Entry(_dumps, st.sampled_from(sorted(models.BUILTIN)).map(lambda n: Call((n,), {}))),
    "walker.models.HexapodFile": Entry(lambda n: models.load(n).build(), st.sampled_from(["msu", "msu-tripod"]).map(lambda n: Call((n,), {})),
                                       nonfinite_ok=()),
    "walker.models.MatrixFile": Entry(lambda t: models.loads(t).small_motion_model(), st.just(Call((TEXTS["matrix_example.toml"],), {}))),
    "walker.models.BipedFile": Entry(lambda: (lambda f: (f.parameters(), f.trajectory(), f.track(3), f.offset, f.weight,
                                                         f.symmetric_inertia(), f.gait_physical()))(models.load("beletsky")),
                                     st.just(Call((), {}))),
}

EXCEPTIONS = {"walker.models.ModelFileError": "the documented exception of loads/load (checked in _load_and_use)"}
CONSTANTS = {"walker.models.BUILTIN": "dict of the built-in model names (every one is loaded by the load/dumps entries)"}

test_property = property_test(REGISTRY)
_ = np
