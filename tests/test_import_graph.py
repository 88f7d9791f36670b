"""The import graph of predicates, earclip_exact and fuzz is the one drawn in ARCHITECTURE.md.

Every import statement of every module (those inside functions too) is read with ``ast`` and
resolved to a module of the project; imports under ``if TYPE_CHECKING:`` are left out (they
name annotation types for type checkers and never run, e.g. ``io.meshes`` naming
``result.Triangulation`` whose methods import ``io.meshes``). Three rules are checked:

* between the rooms of the house (the blocks of the graph: a package, a subpackage or a
  top-level module of earclip_exact), every import follows an arrow of the graph in
  ARCHITECTURE.md, and the graph itself has no cycle;
* between the modules themselves there is no import cycle anywhere;
* outside ``predicates``, only its public API (``import predicates``) is used, and the validator
  imports nothing but the standard library, numpy and what its arrow allows; the commands that
  judge (``validate``, ``render``) never import the triangulator.
"""
import ast
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("predicates", "earclip_exact", "fuzz")
PEER_LIBRARIES = {"mapbox_earcut", "earcut", "triangle", "shapely", "manifold3d"}


def module_files():
    """{dotted module name: path} for every module of the three packages."""
    found = {}
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            parts = list(path.relative_to(ROOT).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            found[".".join(parts)] = path
    return found


MODULES = module_files()


def is_package(name):
    return MODULES[name].name == "__init__.py"


def is_type_checking_block(node):
    """``if TYPE_CHECKING:`` (or ``typing.TYPE_CHECKING``): names for type checkers, never imported at run time."""
    if not isinstance(node, ast.If):
        return False
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def imports_of(name):
    """Absolute names of what module `name` imports, each with its line number."""
    package = name if is_package(name) else name.rpartition(".")[0]
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    typing_only = {id(inner) for node in ast.walk(tree) if is_type_checking_block(node)
                   for stmt in node.body for inner in ast.walk(stmt)}
    for node in ast.walk(tree):
        if id(node) in typing_only:
            continue
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module
            for alias in node.names:  # `from . import x` and `from .pkg import mod` name modules
                if f"{target}.{alias.name}" in MODULES:
                    yield f"{target}.{alias.name}", node.lineno
                    break
            else:
                yield target, node.lineno


def project_module(target):
    """The project module that an absolute import name resolves to, or None for outside ones."""
    parts = target.split(".")
    while parts:
        if ".".join(parts) in MODULES:
            return ".".join(parts)
        parts.pop()
    return None


def documented_graph():
    """{room: set of rooms it may import} from the fenced block after the marker in ARCHITECTURE.md."""
    text = (ROOT / "ARCHITECTURE.md").read_text(encoding="utf-8")
    marker = text.index("<!-- import graph")
    block = re.search(r"```\w*\n(.*?)```", text[marker:], re.S).group(1)
    graph = {}
    for line in block.splitlines():
        line = line.split("#")[0].strip()
        if not line:
            continue
        room, _, targets = line.partition("->")
        graph[room.strip()] = {t.strip() for t in targets.split(",") if t.strip()}
    return graph


GRAPH = documented_graph()


def room_of(module):
    """The longest room of the graph that contains `module` (a module is in room r if it is r or under it)."""
    rooms = [r for r in GRAPH if module == r or module.startswith(r + ".")]
    assert rooms, f"{module} belongs to no room of the graph in ARCHITECTURE.md"
    return max(rooms, key=len)


def edges():
    """(importer, imported, line) for every import between two modules of the project."""
    for name in MODULES:
        for target, line in imports_of(name):
            module = project_module(target)
            if module is not None and module != name:
                yield name, module, target, line


EDGES = list(edges())


def find_cycle(graph):
    """A list of nodes forming a cycle of the directed graph {node: successors}, or None."""
    state = {}
    stack = []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == "open":
                return stack[stack.index(nxt):] + [nxt]
            if nxt not in state:
                found = visit(nxt)
                if found:
                    return found
        stack.pop()
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node)
            if found:
                return found
    return None


def test_every_room_of_the_graph_exists_and_every_module_has_a_room():
    for room in set(GRAPH) | set().union(*GRAPH.values()):
        assert room in MODULES, f"ARCHITECTURE.md names {room}, which is no module or package"
    for name in MODULES:
        room_of(name)


def test_the_documented_graph_has_no_cycle():
    assert find_cycle(GRAPH) is None


@pytest.mark.parametrize("room", sorted(GRAPH))
def test_imports_follow_the_documented_graph(room):
    wrong = []
    for name, module, target, line in EDGES:
        if room_of(name) != room:
            continue
        to = room_of(module)
        if to != room and to not in GRAPH[room]:
            wrong.append(f"{MODULES[name].relative_to(ROOT)}:{line} imports {target} ({to})")
    assert not wrong, "imports outside ARCHITECTURE.md's graph:\n" + "\n".join(wrong)


def test_no_import_cycle_between_modules():
    graph = {}
    for name, module, _, _ in EDGES:
        graph.setdefault(name, set()).add(module)
    for name in list(graph):  # a package's __init__ importing its own modules is how packages work
        if is_package(name):
            graph[name] = {m for m in graph[name] if not m.startswith(name + ".")}
    assert find_cycle(graph) is None, " -> ".join(find_cycle(graph))


def test_outside_predicates_only_its_public_api_is_imported():
    wrong = [f"{MODULES[name].relative_to(ROOT)}:{line} imports {target}"
             for name, module, target, line in EDGES
             if module.startswith("predicates.") and not name.startswith("predicates")]
    assert not wrong, "\n".join(wrong)


def test_the_validator_imports_only_the_standard_library_and_numpy_outside_the_project():
    stdlib = set(sys.stdlib_module_names)
    wrong = []
    for name in MODULES:
        if room_of(name) != "earclip_exact.validator":
            continue
        for target, line in imports_of(name):
            top = target.split(".")[0]
            if project_module(target) is None and top not in stdlib and top != "numpy":
                wrong.append(f"{MODULES[name].relative_to(ROOT)}:{line} imports {target}")
    assert not wrong, "\n".join(wrong)


@pytest.mark.parametrize("name", ["earclip_exact.cli.validate", "earclip_exact.cli.render"])
def test_the_commands_that_judge_never_import_the_triangulator(name):
    rooms = {room_of(module) for importer, module, _, _ in EDGES if importer == name}
    assert not rooms & {"earclip_exact.triangulator", "earclip_exact.api", "earclip_exact.mesh"}


def test_the_validator_arrow_is_the_one_the_contract_allows():
    assert GRAPH["earclip_exact.validator"] <= {"predicates", "earclip_exact.errors",
                                                 "earclip_exact.fill_rules"}


def test_the_checker_sees_imports_inside_functions_and_relative_ones():
    # api imports the fill-rule builder inside triangulate; the CLI imports ..errors
    found = {(name, module) for name, module, _, _ in EDGES}
    assert ("earclip_exact.api", "earclip_exact.triangulator.fillrule") in found
    assert ("earclip_exact.cli.main", "earclip_exact.errors") in found
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]


def test_the_checker_leaves_out_only_imports_for_type_checkers():
    found = {(name, module) for name, module, _, _ in EDGES}
    assert ("earclip_exact.result", "earclip_exact.io.meshes") in found  # inside a method: counted
    assert ("earclip_exact.io.meshes", "earclip_exact.result") not in found  # under TYPE_CHECKING


def test_compiled_validator_includes_only_the_predicates():
    """validator/csrc includes its own headers, shewchuk.hpp and the standard library only."""
    folder = ROOT / "earclip_exact" / "validator" / "csrc"
    own = {path.name for path in folder.iterdir()}
    for name in sorted(own):
        text = (folder / name).read_text(encoding="utf-8")
        for header in re.findall(r'#include\s+"([^"]+)"', text):
            assert header in own or header == "shewchuk.hpp", f"{name} includes {header}"
