"""The oracle of the model-file fuzzer (tests/fuzz/fuzz_models.py), shared with the corpus
replay test (tests/python/test_fuzz_corpus.py) so that every committed input is checked the
same way in CI as during fuzzing.

An input is the raw bytes of a TOML document. ``check(data)`` decodes it as UTF-8 (invalid
bytes become U+FFFD, as a text editor would show them) and calls
``walker.models.loads(text, SOURCE)``. The contract (docs/guides/model-files.md, "Errors"):

* it returns a :class:`walker.models.HexapodFile`, :class:`MatrixFile` or :class:`BipedFile`;
  then ``dumps`` of it must be valid TOML that loads back to a model whose ``dumps`` is the
  same text (``loads(dumps(m))`` builds the same model: the documented round trip);
* or it raises :class:`walker.models.ModelFileError` (a ``ValueError``) whose message is
  ``f"{SOURCE}: {key}: {reason}"`` with a non-empty key that is a path into the document or
  the schema (``body.mass``, ``legs[2].l1``, ``(syntax)``, ``(document)``) and a non-empty
  reason.

Anything else (another exception type, a message that does not start with the source or
names no key) raises :class:`OracleViolation` describing what happened.
"""
from __future__ import annotations

import re
from typing import Any

SOURCE = "fuzz.toml"

# Top-level keys of the three schemas (walker.models._TOP_LEVEL plus kind/name/description).
SCHEMA_TOP = {"kind", "name", "description", "body", "leg_defaults", "legs", "drives", "sensors",
              "stance", "symmetry_tol", "rank_tol", "trajectory", "track", "contact", "gait"}
WHOLE_DOCUMENT_KEYS = {"(syntax)", "(document)"}


class OracleViolation(AssertionError):
    """The loader broke its contract on this input."""


# Bugs found by the fuzzer outside walker/models.py (not fixed here): while fuzzing, a
# violation matching one of these is counted, not reported again. Each has a reproducer in
# tests/fuzz/corpus/models/ replayed as an xfail(strict=True) test by
# tests/python/test_fuzz_corpus.py. name -> (corpus files, space-separated; regular expression)
KNOWN_BUGS = {
    # none open (fixed: fix_matrix_leg_entry_1e308.toml, linalg::sym overflowed to inf for entries ~1e308)
}


def known_bug(message: str):
    """The KNOWN_BUGS name whose pattern matches a violation message, or None."""
    for name, (_, pattern) in KNOWN_BUGS.items():
        if re.search(pattern, message):
            return name
    return None


def decode(data: bytes) -> str:
    return data.decode("utf-8", errors="replace")


def _key_head(key: str) -> str:
    """The top-level part of a dotted key path: 'legs' of 'legs[2].l1', 'body' of 'body.mass',
    'a b' of '"a b".c' (a key that is not a bare TOML key is quoted, with TOML's escapes)."""
    m = re.match(r'"((?:[^"\\]|\\.)*)"', key)
    if m:
        import json

        return json.loads('"' + m.group(1) + '"')
    return re.split(r"[.\[]", key, maxsplit=1)[0]


def _resolve(doc: Any, key: str) -> bool:
    """Does the key path (bare or quoted keys joined by '.', [i] indices) exist in doc?"""
    import json

    pos, node = 0, doc
    while pos < len(key):
        if key.startswith(".", pos) and pos > 0:
            pos += 1
        m = re.compile(r'"((?:[^"\\]|\\.)*)"|([A-Za-z0-9_-]+)|\[(\d+)\]').match(key, pos)
        if not m:
            return False
        pos = m.end()
        if m.group(3) is not None:
            i = int(m.group(3))
            if not isinstance(node, list) or i >= len(node):
                return False
            node = node[i]
        else:
            name = json.loads('"' + m.group(1) + '"') if m.group(1) is not None else m.group(2)
            if not isinstance(node, dict) or name not in node:
                return False
            node = node[name]
    return True


def check_error(exc: BaseException, text: str, source: str = SOURCE) -> None:
    """Raise OracleViolation unless `exc` is a well-formed ModelFileError for `source`."""
    from walker import models

    if not isinstance(exc, models.ModelFileError):
        raise OracleViolation(f"loads raised {type(exc).__name__} (not ModelFileError): {exc!r}") from exc
    msg = str(exc)
    if not isinstance(exc.key, str) or not exc.key:
        raise OracleViolation(f"ModelFileError names no key: {msg!r}") from exc
    if not isinstance(exc.reason, str) or not exc.reason.strip():
        raise OracleViolation(f"ModelFileError gives no reason: {msg!r}") from exc
    if exc.file != source or msg != f"{source}: {exc.key}: {exc.reason}":
        raise OracleViolation(f"message does not read '{source}: KEY: REASON': {msg!r}") from exc
    if exc.key in WHOLE_DOCUMENT_KEYS:
        return
    head = _key_head(exc.key)
    # the key must point into the schema or at a key the document has (an unknown key's name)
    doc: Any = {}
    try:
        import tomllib

        doc = tomllib.loads(text)
    except Exception:  # noqa: BLE001 - the document did parse if we got past (syntax)
        pass
    doc_keys = doc.keys()
    if exc.reason.startswith("unknown key") and not _resolve(doc, exc.key):
        raise OracleViolation(f"'unknown key' error whose key path is not in the document: {msg!r}") from exc
    if head not in SCHEMA_TOP and head not in doc_keys:
        raise OracleViolation(f"ModelFileError key {exc.key!r} is neither a schema key nor in the "
                              f"document: {msg!r}") from exc


def check_model(m: Any) -> None:
    """A loaded model: the documented type, and the dumps/loads round trip is exact."""
    from walker import models

    if not isinstance(m, (models.HexapodFile, models.MatrixFile, models.BipedFile)):
        raise OracleViolation(f"loads returned {type(m).__name__}")
    try:
        text = models.dumps(m)
    except Exception as exc:  # noqa: BLE001
        raise OracleViolation(f"dumps of a loaded model raised {type(exc).__name__}: {exc}") from exc
    try:
        back = models.loads(text, "roundtrip.toml")
    except Exception as exc:  # noqa: BLE001
        raise OracleViolation(f"loads(dumps(m)) raised {type(exc).__name__}: {exc}\n--- dumps:\n{text}") from exc
    if type(back) is not type(m):
        raise OracleViolation(f"loads(dumps(m)) is a {type(back).__name__}, not a {type(m).__name__}")
    again = models.dumps(back)
    if again != text:
        raise OracleViolation(f"dumps(loads(dumps(m))) != dumps(m)\n--- first:\n{text}\n--- second:\n{again}")


def check(data: bytes) -> str:
    """Run the oracle on one input; returns 'ok' or 'error' (the documented outcomes)."""
    from walker import models

    text = decode(data)
    try:
        m = models.loads(text, SOURCE)
    except Exception as exc:  # noqa: BLE001 - the oracle judges the type
        check_error(exc, text)
        return "error"
    check_model(m)
    return "ok"
