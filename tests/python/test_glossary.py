"""docs/glossary.md: every Python name it lists resolves, every C++ name it lists is declared in
the headers, it states the coefficient order at each boundary, and the docs site reaches it."""
import importlib
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
GLOSSARY = ROOT / "docs" / "glossary.md"


def _rows():
    """(table, symbol, C++ cell, Python cell) for each row of the two symbol tables."""
    rows, table = [], None
    for line in GLOSSARY.read_text(encoding="utf-8").splitlines():
        if line.startswith("## "):
            table = line[3:].split(":")[0]
        if not line.startswith("| ") or line.startswith("| symbol") or set(line) <= set("|- "):
            continue
        cells = [c.strip() for c in line.strip("|").split(" | ")]
        assert len(cells) == 5, line
        rows.append((table, cells[0], cells[2], cells[3]))
    return rows


ROWS = _rows()
PY_NAMES = sorted({n for _, _, _, py in ROWS for n in re.findall(r"`(walker\.[A-Za-z0-9_.]+)`", py)})
CPP_NAMES = sorted({n for _, _, cpp, _ in ROWS for n in re.findall(r"`(walker::[A-Za-z0-9_:]+)", cpp)})


def _resolve(dotted: str):
    parts = dotted.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        for attr in parts[i:]:
            obj = getattr(obj, attr)  # AttributeError: the glossary names something that does not exist
        return obj
    raise ImportError(dotted)


def test_both_papers_have_a_table_with_rows_printed_value():
    """Printed value: a hexapod and a biped table, each with its symbols."""
    tables = {t for t, *_ in ROWS}
    assert tables == {"Hexapod", "Biped"}
    assert sum(t == "Hexapod" for t, *_ in ROWS) >= 20 and sum(t == "Biped" for t, *_ in ROWS) >= 25
    assert len(PY_NAMES) >= 100


@pytest.mark.parametrize("name", PY_NAMES)
def test_every_python_name_resolves(name):
    """Independent check: each listed Python name is an attribute of the installed package."""
    assert _resolve(name) is not None


def test_names_the_task_singles_out_are_listed():
    """Printed values: the clashing and differing names the glossary explains."""
    for name in ("walker.hexapod.SmallMotionModel.A_q", "walker.hexapod.SlowReduced.Aq",
                 "walker.hexapod.Leg.A", "walker.hexapod.SmallMotionModel.A",
                 "walker.biped.PeriodicGait.monodromy", "walker.biped.PeriodicGait.floquet_multipliers"):
        assert name in PY_NAMES


@pytest.mark.parametrize("name", CPP_NAMES)
def test_every_cpp_name_is_declared_in_the_headers(name):
    """Independent check: the last two components of each C++ name occur as identifiers in the
    headers of its namespace (include/walker/<ns>.hpp and include/walker/<ns>/)."""
    parts = name.split("::")
    ns = parts[1]
    files = [ROOT / "include" / "walker" / f"{ns}.hpp", *(ROOT / "include" / "walker" / ns).glob("*.hpp")]
    text = "\n".join(f.read_text(encoding="utf-8") for f in files if f.exists())
    for ident in parts[2:]:
        assert re.search(rf"\b{re.escape(ident)}\b", text), f"{name}: '{ident}' not in include/walker/{ns}"


def test_coefficient_order_is_stated_for_both_languages():
    """Printed values: the glossary and walker.poly's docstring state the coefficient order."""
    text = GLOSSARY.read_text(encoding="utf-8")
    assert "**highest degree first**" in text and "**lowest degree first**" in text
    assert "numpy.roots" in text
    import walker.poly
    doc = walker.poly.__doc__
    assert "highest degree first" in doc and "numpy.roots" in doc and "ascending" in doc


def test_glossary_is_in_the_toctree_and_linked_from_the_docs_readme():
    """Printed values: docs/index.md lists it in a toctree; docs/README.md links it."""
    index = (ROOT / "docs" / "index.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```\{toctree\}(.*?)```", index, flags=re.S)
    assert any(re.search(r"^glossary$", b, flags=re.M) for b in blocks)
    assert "(glossary.md)" in (ROOT / "docs" / "README.md").read_text(encoding="utf-8")
