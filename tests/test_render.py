"""The SVG picture: well-formed XML, defects drawn and named in the legend, the render command."""
import json
import xml.etree.ElementTree as ET

from earclip_exact.cli import main
from earclip_exact.io.render import render_svg
from earclip_exact import validate

SQUARE = [[[0, 0], [2, 0], [2, 2], [0, 2]]]
NS = "{http://www.w3.org/2000/svg}"


def legend(svg):
    return [t.text for t in ET.fromstring(svg).iter(NS + "text")]


def test_valid_picture_has_rings_triangles_and_legend():
    svg = render_svg(SQUARE, [[0, 1, 2], [0, 2, 3]])
    root = ET.fromstring(svg)
    assert root.tag == NS + "svg"
    texts = legend(svg)
    assert "triangle" in texts and "ring (outer / hole)" in texts and "valid, conforming" in texts


def test_defects_are_highlighted_with_counts():
    rings = [[[0, 0], [1, 0], [2, 0], [2, 2], [0, 2]]]
    triangles = [[0, 2, 3], [0, 3, 4], [0, 3, 2], [0, 2, 3], [0, 1, 2]]  # flip, duplicate, sliver
    svg = render_svg(rings, triangles)
    texts = " ".join(legend(svg))
    for words in ("clockwise triangle (1)", "zero-area triangle (1)", "overlapping triangles", "INVALID"):
        assert words in texts
    texts = " ".join(legend(render_svg(rings, [[0, 2, 3], [0, 3, 4]])))
    assert "T-junction (input vertex inside an edge) (1)" in texts and "not conforming" in texts
    titles = [t.text for t in ET.fromstring(svg).iter(NS + "title")]
    assert any("is clockwise" in t for t in titles) and any("overlap" in t for t in titles)


def test_gap_and_ill_formed_witness_are_drawn():
    svg = render_svg(SQUARE, [[0, 1, 2]])
    assert "gap (uncovered boundary piece) (3)" in legend(svg)
    bad = [[[0, 0], [4, 0], [4, 4], [0, 4]], [[3, 1], [6, 1], [6, 3], [3, 3]]]
    svg = render_svg(bad, [], report=validate(bad, []))
    assert any("ill-formed" in t for t in legend(svg))


def test_rings_only_and_the_command(tmp_path, capsys):
    assert render_svg(SQUARE).count("<path") == 1
    polygon, triangles, out = tmp_path / "p.json", tmp_path / "t.json", tmp_path / "out.svg"
    polygon.write_text(json.dumps(SQUARE))
    triangles.write_text(json.dumps([0, 1, 2]))
    assert main(["render", str(polygon), str(triangles), "-o", str(out)]) == 0
    assert ET.parse(out).getroot().tag == NS + "svg"
    assert main(["render", str(polygon), "-o", str(tmp_path / "rings.svg")]) == 0
    assert main(["render", str(tmp_path / "missing.json"), "-o", str(out)]) == 2
    assert "Traceback" not in capsys.readouterr().err
