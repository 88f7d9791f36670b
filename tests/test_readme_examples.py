"""The README's "Using it with..." examples run as written, each in a scratch folder.

A block is skipped when a library it imports is not installed (the [mesh] extra, matplotlib,
geopandas); with them installed (as in .ci/run) every block runs.
"""
import ast
import importlib.util
import re
import sys
from pathlib import Path

import pytest

README = Path(__file__).parent.parent / "README.md"
SECTION = "## Using it with..."


def blocks():
    text = README.read_text(encoding="utf-8")
    start = text.index(SECTION)
    end = text.find("\n## ", start + len(SECTION))
    section = text[start:end if end >= 0 else len(text)]
    found, heading = [], "intro"
    for match in re.finditer(r"^### ([^\n]+)$|^```python\n(.*?)^```$", section, re.M | re.S):
        if match.group(1):
            heading = match.group(1).strip()
        else:
            found.append(pytest.param(match.group(2), id=f"{heading}-{len(found)}"))
    return found


def imported_modules(code):
    for node in ast.walk(ast.parse(code)):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            yield node.module


def test_the_section_has_the_promised_examples():
    names = " ".join(p.id for p in blocks())
    for library in ("trimesh", "shapely", "geopandas", "matplotlib", "meshio", "mapbox_earcut"):
        assert library in names


@pytest.mark.parametrize("code", blocks())
def test_readme_example_runs(code, tmp_path, monkeypatch):
    for module in imported_modules(code):
        top = module.split(".")[0]
        if top not in sys.stdlib_module_names and importlib.util.find_spec(top) is None:
            pytest.skip(f"{top} is not installed")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.chdir(tmp_path)
    exec(compile(code, str(README), "exec"), {"__name__": "readme_example"})
