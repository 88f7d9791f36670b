"""The validator shares no code with the triangulator: its modules import only what is allowed."""
import ast
import os

import pytest

PACKAGE = os.path.join(os.path.dirname(__file__), "..", "earclip_exact")
MINE = ["validator/__init__.py", "validator/validation.py", "validator/compiled.py", "validator/many.py", "validator/inputs.py",
        "validator/chain.py",
        "validator/geometry.py", "validator/wellformed.py", "io/render.py",
        "peers/compare.py", "cli/validate.py", "cli/render.py"]
ALLOWED_LOCAL = {"errors", "io", "formats", "validator", "validation", "compiled", "_vcore", "many", "inputs", "chain", "geometry",
                 "wellformed", "render", "validate"}
ALLOWED_TOP = {"numpy", "predicates", "earclip_exact"}
PEERS = {"mapbox_earcut", "earcut", "triangle", "shapely", "manifold3d"}  # compare.py's workers only


def imports_of(path):
    tree = ast.parse(open(path, encoding="utf-8").read())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield 0, alias.name
        elif isinstance(node, ast.ImportFrom):
            yield node.level, node.module or ""


@pytest.mark.parametrize("name", MINE)
def test_imports_follow_the_graph(name):
    import sys
    stdlib = set(sys.stdlib_module_names)
    for level, module in imports_of(os.path.join(PACKAGE, name)):
        top = module.split(".")[0]
        if level:
            assert not module or top in ALLOWED_LOCAL, f"{name} imports .{module}"
        elif top == "earclip_exact":
            assert module.split(".")[1] in ALLOWED_LOCAL, f"{name} imports {module}"
        elif top == "predicates":
            assert module == "predicates", f"{name} imports {module}, not the public API"
        else:
            assert top in stdlib or top == "numpy" or (name == "peers/compare.py" and top in PEERS), \
                f"{name} imports {module}"


def test_compiled_validator_includes_only_the_predicates():
    """validator/csrc includes its own headers, shewchuk.hpp and the standard library only."""
    import re
    folder = os.path.join(PACKAGE, "validator", "csrc")
    own = set(os.listdir(folder))
    for name in sorted(own):
        text = open(os.path.join(folder, name), encoding="utf-8").read()
        for header in re.findall(r'#include\s+"([^"]+)"', text):
            assert header in own or header == "shewchuk.hpp", f"{name} includes {header}"
