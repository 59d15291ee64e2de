"""The repository's licence and citation data agree with the package metadata (invariants of
the repository, no network): LICENSE is the BSD 3-Clause text that pyproject.toml declares,
CITATION.cff parses, names that licence and version, and cites both implemented papers."""
from __future__ import annotations

import pathlib
import re

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _pyproject_field(name: str) -> str:
    text = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    m = re.search(rf'^{name}\s*=\s*(.+)$', text, flags=re.M)
    assert m, name
    return m.group(1)


def test_license_file_is_the_declared_bsd_3_clause() -> None:
    text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert "BSD-3-Clause" in _pyproject_field("license")
    assert text.startswith("BSD 3-Clause License")
    # the three clauses and the disclaimer of the SPDX BSD-3-Clause text
    for clause in ("Redistributions of source code must retain",
                   "Redistributions in binary form must reproduce",
                   "Neither the name of the copyright holder",
                   'THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"'):
        assert clause in text, clause


def test_citation_cff_names_the_package_licence_version_and_both_papers() -> None:
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    assert cff["cff-version"] == "1.2.0"
    assert cff["license"] == "BSD-3-Clause"
    assert str(cff["version"]) == _pyproject_field("version").strip('"')
    for key in ("message", "title", "authors"):
        assert cff[key], key
    refs = cff["references"]
    titles = " ".join(r["title"] for r in refs)
    assert "Динамика двуногой ходьбы" in titles
    assert "шагающего аппарата" in titles
    families = {a["family-names"].split()[0] for r in refs for a in r["authors"]}
    assert families == {"Белецкий", "Гориневский", "Шнейдер"}
    for r in refs:
        # only what the papers print: no journal, volume or pages that no source establishes
        assert not {"journal", "volume", "start", "end", "pages", "year"} & set(r), r


def test_no_source_comment_or_document_cites_an_issue_number() -> None:
    """Invariant: the sources, scripts, tests and documents explain themselves without the
    tracker's issue numbers (which a clone does not have)."""
    pattern = re.compile(r"\bissues?[- #]?\d+", re.IGNORECASE)
    dirs = ("include", "src", "python", "tests", "scripts", "benchmarks", "examples", "docs", "cmake", ".ci")
    files = [p for d in dirs for p in (ROOT / d).rglob("*") if p.is_file()]
    files += [ROOT / n for n in ("README.md", "DEVELOPERS.md", "CMakeLists.txt", "Makefile", "pyproject.toml")]
    hits = []
    for p in files:
        if p.suffix in {".so", ".pyc", ".png", ".bin"} or "__pycache__" in p.parts:
            continue
        try:
            text = p.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for i, line in enumerate(text.splitlines(), 1):
            if pattern.search(line):
                hits.append(f"{p.relative_to(ROOT)}:{i}: {line.strip()[:100]}")
    assert not hits, "issue numbers cited:\n" + "\n".join(hits[:20])


def _tracked_text_files() -> list[pathlib.Path]:
    """The repository's files (git ls-files in a clone; else every file outside build/ and the
    venvs), text only."""
    import os
    import subprocess

    try:
        # (safe.directory: the tests also run as an unprivileged user on a clone owned by root)
        out = subprocess.run(["git", "-c", "safe.directory=*", "ls-files", "-z"], cwd=ROOT,
                             capture_output=True, check=True).stdout
        paths = [ROOT / p for p in out.decode().split("\0") if p]
    except (OSError, subprocess.CalledProcessError):
        skip = {"build", ".git", "__pycache__", "node_modules"}
        paths = []
        for d, dirs, names in os.walk(ROOT):
            dirs[:] = [x for x in dirs if x not in skip and not x.startswith(".venv") and x != "_generated"]
            paths += [pathlib.Path(d) / n for n in names]
    files = []
    for p in paths:
        if p.suffix in {".so", ".pyc", ".png", ".bin", ".gz", ".whl"}:
            continue
        try:
            p.read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError):   # binary, unreadable or a dangling link
            continue
        files.append(p)
    return files


def test_no_file_refers_to_anything_outside_the_repository() -> None:
    """Invariant: a clone is self-contained. No file points at the developers' reference
    material outside it (a sibling directory, its specification or source files); the
    mathematics is in docs/hexapod.md and docs/biped.md, which the section numbers cite."""
    pattern = re.compile(r"\.\./shared|shared/(spec|seeds|notes)|\bseeds?/|spec file|"
                         r"walker's specification|the project's spec\b|\bOCR\b|"
                         r"\bspec(?:'s)? §|\(spec\b|\bthe spec\b|\bspecs\b|\bspec's\b", re.IGNORECASE)
    hits = []
    for p in _tracked_text_files():
        if p.name == "test_repository_metadata.py":
            continue
        for i, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1):
            if pattern.search(line):
                hits.append(f"{p.relative_to(ROOT)}:{i}: {line.strip()[:110]}")
    assert not hits, f"{len(hits)} references outside the repository:\n" + "\n".join(hits[:40])


def test_section_references_resolve_to_the_theory_pages() -> None:
    """Every "hexapod.md §n" / "biped.md §n" cited anywhere names a section heading of
    docs/hexapod.md / docs/biped.md (## §n or ### §n.m), and so does a numbered item §n.m of
    the print-error lists."""
    heads = {}
    for paper in ("hexapod", "biped"):
        text = (ROOT / "docs" / f"{paper}.md").read_text(encoding="utf-8")
        secs = set(re.findall(r"^#{2,4} §(\d+(?:\.\d+)*)\b", text, flags=re.M))
        secs |= set(re.findall(r"^\s*(?:[-*] |\d+\. |\| )?\**§(\d+\.\d+)\b", text, flags=re.M))
        heads[paper] = secs
    ref = re.compile(r"\b(hexapod|biped)\.md`? ?§(\d+(?:\.\d+)*)")
    missing = []
    for p in _tracked_text_files():
        for i, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1):
            for paper, sec in ref.findall(line):
                # "§11.14" may be an item of §11's list; "§6.4" a subsection: either resolves
                if sec not in heads[paper] and sec.split(".")[0] not in heads[paper]:
                    missing.append(f"{p.relative_to(ROOT)}:{i}: {paper}.md §{sec}")
    assert not missing, "section references without a section:\n" + "\n".join(missing[:30])
