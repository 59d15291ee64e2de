"""Sphinx configuration of walker's documentation site (make docs; warnings are errors)."""
from __future__ import annotations

import os

project = "walker"
author = "the walker developers"
copyright = "2026, the walker developers"  # noqa: A001 - Sphinx's name

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "breathe",
]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "index"
exclude_patterns = ["_build", "README.md", "Doxyfile"]
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3
# the C++ API: Doxygen's XML of include/walker (docs/Doxyfile), read by breathe
breathe_projects = {"walker": os.environ.get("WALKER_DOXYGEN_XML", os.path.join(os.path.dirname(__file__), "_build", "doxygen", "xml"))}
breathe_default_project = "walker"
autodoc_default_options = {"members": True, "undoc-members": False}
autodoc_typehints = "none"   # pybind11 signatures are in the docstrings
html_theme = "alabaster"
html_title = "walker"
