"""One number domain: finite reals whose nearest float64 is finite, in every entry point."""
import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from earclip_exact import InputError, triangulate, validate
from earclip_exact.cli import main
from earclip_exact.io.render import render_svg

ROOT = Path(__file__).resolve().parent.parent
MAX_EXACT = 2 ** 1024 - 2 ** 971   # the largest float64, as an integer: accepted
TOO_BIG = [10 ** 400, -10 ** 400, 2 ** 1024 - 2 ** 970, Fraction(10 ** 400, 3)]


def triangle(v):
    return [[(0, 0), (v, 0), (0, 1)]]


@pytest.mark.parametrize("value", TOO_BIG, ids=repr)
def test_beyond_the_float_range_every_entry_point_raises_input_error_naming_the_vertex(value):
    rings = triangle(value)
    for call in (lambda: triangulate(rings), lambda: validate(rings, [[0, 1, 2]]),
                 lambda: render_svg(rings, [[0, 1, 2]])):
        with pytest.raises(InputError, match="ring 0, vertex 1: .*beyond the float64 range"):
            call()


def test_up_to_the_largest_float_both_sides_agree_and_vertices_are_finite():
    big = [2 ** 1010, MAX_EXACT, Fraction(MAX_EXACT, 3) + Fraction(1, 7)]
    for v in big:
        rings = [[(0, 0), (v, 0), (v, v), (0, v)], [(1, 1), (1, 2), (2, 2)]]
        t = triangulate(rings)
        assert np.isfinite(t.vertices).all()
        assert t.vertices[1, 0] == float(v)        # the nearest float64 (Python's rounding)
        assert t.exact_vertices[1] == (Fraction(v), 0)
        report = validate(rings, t)
        assert report.valid and report.conforming
        assert validate(rings, t.triangles).valid   # exact rows read from the rings themselves


def test_distinct_exact_vertices_on_one_float_row_are_kept_apart_exactly():
    a, b = Fraction(1, 3), Fraction(1, 3) + Fraction(1, 10 ** 30)   # the same nearest float
    rings = [[(0, 0), (1, 0), (b, 1), (a, 1)]]
    t = triangulate(rings)
    assert t.vertices[2].tolist() == t.vertices[3].tolist()
    assert t.exact_vertices[2] != t.exact_vertices[3]
    assert len(t.triangles) == 2 and validate(rings, t).valid


def test_the_cli_refuses_a_400_digit_integer_and_1e400_with_exit_2(tmp_path, capsys):
    (tmp_path / "big.json").write_text("[[[0, 0], [1" + "0" * 400 + ", 0], [0, 1]]]")
    (tmp_path / "inf.json").write_text("[[[0, 0], [1e400, 0], [0, 1]]]")  # JSON reads inf
    (tmp_path / "t.json").write_text("[[0, 1, 2]]")
    for name in ("big.json", "inf.json"):
        path = str(tmp_path / name)
        for argv in (["triangulate", path], ["validate", path, str(tmp_path / "t.json")],
                     ["render", path, "-o", str(tmp_path / "o.svg")]):
            assert main(argv) == 2, argv
            err = capsys.readouterr().err
            assert "ring 0, vertex 1" in err and "Traceback" not in err, err
    done = subprocess.run([sys.executable, "-m", "earclip_exact", "triangulate", "big.json"],
                          cwd=tmp_path, env={"PYTHONPATH": str(ROOT)}, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 2 and "beyond the float64 range" in done.stderr, done.stderr


def picture_paths(svg):
    return [line for line in svg.splitlines() if line.startswith("<path")]


def test_render_of_subnormal_input_is_framed_by_the_exact_box():
    tiny = 5e-324                                     # the smallest subnormal
    rings = [[(0, 0), (8 * tiny, 0), (8 * tiny, 4 * tiny), (0, 4 * tiny)]]
    svg = render_svg(rings, [[0, 1, 2], [0, 2, 3]], width=200)
    # by hand: margin 24, inner width 152 for an extent of 8 ulps, so 19 px an ulp; y flipped
    # from the top edge at 24 + 8 = 32
    assert 'd="M24.00,108.00 L176.00,108.00 L176.00,32.00 L24.00,32.00 Z"' in svg
    assert ">valid, conforming<" in svg


def test_render_of_a_box_wider_than_the_float_range():
    v = MAX_EXACT
    rings = [[(-v, -v), (v, -v), (v, v), (-v, v)]]
    svg = render_svg(rings, width=200)
    assert 'd="M24.00,184.00 L176.00,184.00 L176.00,32.00 L24.00,32.00 Z"' in svg
