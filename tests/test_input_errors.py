"""The errors the README promises: InputError (exit 2 on the command line), never a TypeError."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from earclip_exact import InputError, earcut, triangulate, triangulate_float64, validate
from earclip_exact.cli import main

ROOT = Path(__file__).resolve().parent.parent
SQUARE = [[[0, 0], [2, 0], [2, 2], [0, 2]]]
FLAT = [0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 2, 1, 2, 2]


@pytest.mark.parametrize("call, message", [
    (lambda: earcut(FLAT, holes=4), "holes must be a sequence of hole start indices, got int 4"),
    (lambda: earcut(None), "vertices must be a sequence .* got NoneType"),
    (lambda: earcut("0,0,1,0,0,1"), "vertices must be a sequence .* got str"),
    (lambda: earcut(b"\x00\x01"), "got bytes"),
    (lambda: earcut(FLAT, holes="4"), "holes must be a sequence .* got str"),
    (lambda: earcut({0: 1}), "got dict"),
    (lambda: triangulate(SQUARE, foo=1), "unknown option 'foo'; triangulate takes fill_rule, refine, points"),
    (lambda: triangulate(SQUARE, foo=1, bar=2), "unknown options 'bar', 'foo'"),
    (lambda: triangulate(SQUARE, fill_rule="nonzero", refine=False, points=None, x=0), "unknown option 'x'"),
])
def test_wrong_arguments_are_input_errors(call, message):
    with pytest.raises(InputError, match=message):
        call()


def test_dim_3_names_the_vertex_with_the_bad_coordinate():
    bad_last = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, "x"]      # vertex 3, not vertex 2
    with pytest.raises(InputError, match=r"^vertex 3: .*\[0, 1, 'x'\]"):
        earcut(bad_last, dim=3)
    nan_in_hole = [0, 0, 0, 4, 0, 0, 4, 4, 0, 0, 4, 0, 1, 1, 0, 2, 1, 0, 2, 2, float("nan")]
    with pytest.raises(InputError, match=r"^vertex 6: "):   # a hole's z is checked too
        earcut(nan_in_hole, holes=[4], dim=3)
    with pytest.raises(InputError, match=r"^vertex 1: "):
        earcut([0, 0, 0, True, 0, 0, 1, 1, 0], dim=3)


def test_triangulate_float64_with_no_ring_ends_says_what_is_missing():
    vertices = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    with pytest.raises(InputError, match="ring_end_indices is empty, but vertices is not") as caught:
        triangulate_float64(vertices, [])  # mapbox_earcut's own message (issue 14: to the letter)
    assert "float64" not in str(caught.value)
    assert triangulate_float64(np.zeros((0, 2)), []).tolist() == []
    with pytest.raises(InputError, match="is not an integer"):
        triangulate_float64(vertices, [2.5])


@pytest.mark.parametrize("triangles, message", [
    ([[True, False, True]], "integers, got a boolean"),
    ([[0, True, 2]], "integers, got a boolean"),          # numpy would read True as 1
    ([0, 1, np.True_], "integers, got a boolean"),
    (np.array([[1, 0, 1]], dtype=bool), "must be integers, got bool"),
    (None, "no triangles given"),
    ("0 1 2", "got str"),
    (7, "got int"),
])
def test_validate_refuses_booleans_and_none_as_triangles(triangles, message):
    with pytest.raises(InputError, match=message):
        validate(SQUARE, triangles)


@pytest.mark.parametrize("flag", ["no", 0, 1, None, np.True_])
def test_validate_refuses_allow_steiner_that_is_not_a_bool(flag):
    with pytest.raises(InputError, match="allow_steiner must be True or False"):
        validate(SQUARE, [[0, 1, 2], [0, 2, 3]], allow_steiner=flag)


def test_validate_still_takes_no_triangles_as_an_empty_list():
    report = validate(SQUARE, [])
    assert not report.valid and report.area_deviation == -4


def test_deeply_nested_json_is_an_input_error_exit_2(tmp_path, capsys):
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 100000 + "]" * 100000)
    (tmp_path / "t.json").write_text("[[0, 1, 2]]")
    for argv in (["triangulate", str(deep)], ["validate", str(deep), str(tmp_path / "t.json")],
                 ["validate", str(tmp_path / "t.json"), str(deep)], ["render", str(deep), "-o", "-"]):
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert "nested too deeply" in err and "Traceback" not in err
    done = subprocess.run([sys.executable, "-m", "earclip_exact", "triangulate", str(deep)],
                          env={"PYTHONPATH": str(ROOT)}, capture_output=True, text=True, timeout=300)
    assert done.returncode == 2 and "nested too deeply" in done.stderr, done.stderr[-2000:]


def test_max_defects_must_not_be_negative(tmp_path, capsys):
    (tmp_path / "p.json").write_text("[[[0, 0], [1, 0], [0, 1]]]")
    (tmp_path / "t.json").write_text("[[0, 2, 1]]")
    args = ["validate", str(tmp_path / "p.json"), str(tmp_path / "t.json")]
    assert main(args + ["--max-defects", "-1"]) == 2
    assert "--max-defects: must be at least 0" in capsys.readouterr().err
    assert main(args + ["--max-defects", "0"]) == 1
    out = capsys.readouterr().out
    assert "  - " not in out and "... and 4 more" in out
