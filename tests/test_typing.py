"""The typed usage examples run as written; the package's TYPE_CHECKING imports match its lazy exports."""
import ast
import sys
from pathlib import Path

import earclip_exact

sys.path.insert(0, str(Path(__file__).parent / "typing"))
import usage  # noqa: E402


def test_usage_examples_run(tmp_path):
    assert usage.use_triangulate() > 0
    assert usage.use_earcut() >= 3
    assert usage.use_validate_and_refine()
    assert int(usage.use_errors().split()[-1]) not in (0, 1)  # a bow tie: the strict rule refuses it
    written = usage.use_meshes(str(tmp_path))
    assert [Path(p).name for p in written] == ["square.npz", "square.wkt"]


def test_type_checkers_see_what_runs():
    """Every lazy export is imported under TYPE_CHECKING from the module that serves it."""
    tree = ast.parse(Path(earclip_exact.__file__).read_text())
    seen = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and getattr(node.test, "id", None) == "TYPE_CHECKING":
            for statement in node.body:
                for alias in statement.names:
                    seen[alias.name] = statement.module
    assert seen == earclip_exact._EXPORTS


def test_py_typed_marker_ships():
    assert (Path(earclip_exact.__file__).parent / "py.typed").exists()
