"""The predicates package follows its import rules: nothing from the rest of the project, gmpy2 only
in _exact.py, numpy only behind the batch forms (batch.py and the expansions it uses) and the
ring orientation (area.py, one vectorized pass over a ring's vertices).
"""
import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "predicates"
GMPY2_MODULES = {"_exact.py"}
NUMPY_MODULES = {"batch.py", "_expansion.py", "area.py"}  # area.py: one vectorized pass over a ring


def imported_roots(path):
    """Top-level names of every module `path` imports (relative imports give '.')."""
    roots = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            roots.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            roots.add("." if node.level else node.module.split(".")[0])
    return roots


MODULES = sorted(PACKAGE.glob("*.py"))


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.name)
def test_predicates_module_imports(path):
    roots = imported_roots(path)
    assert not roots & {"earclip_exact", "fuzz"}
    assert ("gmpy2" in roots) <= (path.name in GMPY2_MODULES)
    assert ("numpy" in roots) <= (path.name in NUMPY_MODULES)


def test_the_rules_see_the_modules_they_name():
    names = {p.name for p in MODULES}
    assert GMPY2_MODULES | NUMPY_MODULES <= names
    assert "gmpy2" in imported_roots(PACKAGE / "_exact.py")
