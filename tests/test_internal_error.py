"""InternalError: the one type of every "cannot happen" in the triangulator, carrying its input.

The attachment of the input is checked by breaking one stage on purpose (the fill-rule builder,
which stays in Python) and evaluating the reproduction the error offers.
"""
from fractions import Fraction

import pytest

import earclip_exact.triangulator.fillrule as fillrule
from earclip_exact import InternalError, triangulate
from earclip_exact.cli import main


def broken_windings(net, points):
    raise InternalError("winding numbers disagree around point (0, 0)", "fill rule")


@pytest.mark.parametrize("rings, options", [
    ([[(0, 0), (Fraction(7, 3), 0), (2, 2), (0, 2)]], {"fill_rule": "nonzero"}),
    ([[(0, 0), (4, 0), (4, 4), (0, 4)], [(1, 1), (1, 2), (2, 2)]], {"fill_rule": "evenodd", "refine": True}),
    ({"type": "MultiPolygon", "coordinates": [[[(0, 0), (1, 0), (0, 1)]], [[(5, 5), (6, 5), (5, 6)]]]},
     {"fill_rule": "positive"}),
])
def test_an_internal_error_carries_an_input_that_reproduces_the_call(monkeypatch, rings, options):
    expected = triangulate(rings, **options)
    monkeypatch.setattr(fillrule, "left_windings", broken_windings)
    with pytest.raises(InternalError) as info:
        triangulate(rings, **options)
    error = info.value
    assert error.stage == "fill rule" and error.call == "triangulate"
    assert error.input["fill_rule"] == options["fill_rule"]
    assert "please report it with the input" in str(error) and "the input: triangulate(" in str(error)
    monkeypatch.undo()
    again = eval(error.reproduce(), {"triangulate": triangulate, "Fraction": Fraction})
    assert again.triangles.tolist() == expected.triangles.tolist()
    assert again.exact_vertices == expected.exact_vertices


def test_the_cli_exits_3_on_an_internal_error_and_names_the_input(monkeypatch, tmp_path, capsys):
    path = tmp_path / "square.json"
    path.write_text("[[[0, 0], [1, 0], [1, 1], [0, 1]]]")
    monkeypatch.setattr(fillrule, "left_windings", broken_windings)
    assert main(["triangulate", str(path), "--fill-rule", "nonzero", "-o", str(tmp_path / "out.json")]) == 3
    err = capsys.readouterr().err
    assert "internal error in the fill rule" in err and "triangulate([[(0.0, 0.0), (1.0, 0.0)" in err
