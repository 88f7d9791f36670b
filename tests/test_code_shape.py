"""The shape of the code: no function of predicates, earclip_exact or fuzz nests its blocks
(if, for, while, with, try) deeper than four levels; an elif is the level of its if.
Long orchestrators read as named stages instead (ARCHITECTURE.md)."""
import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BLOCKS = (ast.If, ast.For, ast.While, ast.With, ast.Try, ast.AsyncFor, ast.AsyncWith)
MAX_DEPTH = 4


def block_depth(node, depth=0):
    """Deepest block nesting under `node`, not counting nested functions, classes or lambdas."""
    best = depth
    if isinstance(node, ast.If) and len(node.orelse) == 1 and isinstance(node.orelse[0], ast.If):
        best = block_depth(node.orelse[0], depth)  # an elif stays at its if's level
        node = ast.If(test=node.test, body=node.body, orelse=[])
    for child in ast.iter_child_nodes(node):
        if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef, ast.Lambda)):
            continue
        best = max(best, block_depth(child, depth + isinstance(child, BLOCKS)))
    return best


def functions():
    for package in ("predicates", "earclip_exact", "fuzz"):
        for path in sorted((ROOT / package).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    yield f"{path.relative_to(ROOT)}:{node.lineno} {node.name}", node


def test_no_function_nests_deeper_than_four_levels():
    deep = [f"{name} ({block_depth(node)} levels)" for name, node in functions() if block_depth(node) > MAX_DEPTH]
    assert not deep, "\n".join(deep)


@pytest.mark.parametrize("source, depth", [
    ("def f():\n    for a in b:\n        if a:\n            pass\n", 2),
    ("def f():\n    if a:\n        pass\n    elif b:\n        if c:\n            pass\n", 2),
    ("def f():\n    def g():\n        while 1:\n            while 1:\n                pass\n    return g\n", 0),
])
def test_the_depth_is_counted_as_a_reader_sees_it(source, depth):
    assert block_depth(ast.parse(source).body[0]) == depth
