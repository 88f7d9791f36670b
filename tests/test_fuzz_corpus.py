"""Every case in fuzz/corpus/earclip_exact/ is a regression test; a short fuzz run of our triangulator.

A case passes when the triangulation is valid and conforming by the exact validator, or when
triangulate rejects it with an InvalidPolygonError whose witness lies on no edge and has the
reported winding number outside {0, 1}, recomputed here with Fractions (tests/oracle.py).
"""
import json
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, given, settings

from earclip_exact import triangulate
from earclip_exact.errors import InvalidPolygonError
from earclip_exact import validate
from fuzz.campaign import corpus_files, replay
from fuzz.strategies import cases
from oracle import on_some_edge, winding_number

CORPUS = Path(__file__).resolve().parent.parent / "fuzz" / "corpus" / "earclip_exact"
CASES = corpus_files(str(CORPUS)) if CORPUS.is_dir() else []


def check_triangulation_or_rejection(rings):
    """Assert what a corpus case must satisfy (see the module docstring)."""
    try:
        result = triangulate(rings)
    except InvalidPolygonError as exc:
        assert not on_some_edge(exc.witness, rings)
        w = winding_number(exc.witness, rings)
        assert w == exc.winding and w not in (0, 1), (exc.witness, w, exc.winding)
        return "rejected"
    report = validate(rings, result.triangles)
    assert report.valid and report.conforming, [str(d) for d in report.defects + report.t_junctions][:5]
    return "triangulated"


SHIPPED = [Path(p) for folder in sorted(CORPUS.parent.iterdir()) if folder.is_dir()
           for p in corpus_files(str(folder))]


def test_the_shipped_corpus_holds_our_regression_cases():
    assert CORPUS.is_dir() and len(CASES) >= 4  # the four earclip_exact cases found so far


@pytest.mark.parametrize("path", SHIPPED, ids=[f"{p.parent.name}/{p.stem}" for p in SHIPPED])
def test_every_shipped_case_is_rings_with_a_description_that_matches(path):
    rings = json.loads(path.read_text(encoding="utf-8"))
    assert rings and all(len(ring) >= 1 and all(len(p) == 2 for p in ring) for ring in rings)
    meta = json.loads(path.with_name(path.stem + ".meta.json").read_text(encoding="utf-8"))
    assert meta["target"].replace(":", "_") == path.parent.name
    assert meta["primary"] in meta["kinds"]
    assert path.stem.startswith(meta["primary"].replace(":", "_"))
    assert (meta["rings"], meta["vertices"]) == (len(rings), sum(len(ring) for ring in rings))
    assert meta["reproduce"].startswith("python -m fuzz replay ") and path.name in meta["reproduce"]


@pytest.mark.parametrize("path", CASES, ids=[Path(p).stem for p in CASES])
def test_corpus_case_passes(path):
    with open(path, encoding="utf-8") as handle:
        rings = json.load(handle)
    check_triangulation_or_rejection(rings)


def test_replay_of_synthetic_cases_separates_good_from_bad(tmp_path):
    good = [[[0, 0], [4, 0], [4, 4], [0, 4]], [[1, 1], [1, 2], [2, 2]]]
    doubled_hole = good + [good[1]]  # winding number -1 inside the hole: must be rejected
    (tmp_path / "good.json").write_text(json.dumps(good))
    (tmp_path / "doubled.json").write_text(json.dumps(doubled_hole))
    (tmp_path / "doubled.meta.json").write_text(json.dumps({"target": "earclip_exact", "family": "ill_formed"}))
    assert check_triangulation_or_rejection(good) == "triangulated"
    assert check_triangulation_or_rejection(doubled_hole) == "rejected"
    results = {Path(p).name: kinds for p, _, kinds in replay(str(tmp_path), "earclip_exact")}
    assert results == {"good.json": [], "doubled.json": []}
    # the same doubled hole, not marked ill formed, is a generator bug the judge names
    (tmp_path / "doubled.meta.json").unlink()
    results = {Path(p).name: kinds for p, _, kinds in replay(str(tmp_path), "earclip_exact")}
    assert results["doubled.json"] == ["generator_ill_formed"]


# no shrinking here, to keep the suite fast when something fails: `python -m fuzz run` shrinks
@settings(max_examples=250, deadline=None, database=None, suppress_health_check=list(HealthCheck),
          phases=(Phase.explicit, Phase.generate))
@given(cases())
def test_short_fuzz_run_of_earclip_exact_over_all_families(case):
    family, rings = case
    assert check_triangulation_or_rejection(rings) == "triangulated", family


def test_import_fuzz_needs_no_hypothesis(tmp_path):
    import subprocess
    code = ("import sys; sys.modules['hypothesis'] = None\n"
            "import fuzz, fuzz.targets, fuzz.judge, fuzz.campaign, fuzz.cli, fuzz.oracle\n"
            "assert fuzz.cli.main(['replay', sys.argv[1]]) == 0\n"
            "assert fuzz.cli.main(['run', '--seconds', '1']) == 2\n")  # names the extra
    (tmp_path / "square.json").write_text("[[[0, 0], [1, 0], [1, 1], [0, 1]]]")
    (tmp_path / "square.meta.json").write_text('{"target": "earclip_exact"}')
    root = Path(__file__).resolve().parent.parent
    done = subprocess.run([sys.executable, "-c", code, str(tmp_path)], cwd=root, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "pip install 'earclip-exact[fuzz]'" in done.stderr
