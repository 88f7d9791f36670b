"""Draw the fill-rule pictures of the README: ``python docs/fillrules/make.py`` from the top folder.

The pictures are a pure function of the code (no dates, no random numbers, no dict-order
effects): ``tests/test_docs.py`` checks that the committed ones equal a fresh run.
"""
import os

import numpy as np

from earclip_exact.api import triangulate
from earclip_exact.io.render import render_svg

HERE = os.path.dirname(os.path.abspath(__file__))
RINGS = [[(0, 10), (6, -8), (-10, 3), (10, 3), (-6, -8)],  # a pentagram, clockwise
         [(14, -8), (24, -8), (24, 2), (14, 2)], [(19, -3), (29, -3), (29, 7), (19, 7)],  # CCW squares
         [(26, 0), (26, 10), (34, 10), (34, 0)]]  # a clockwise square
WHAT = {"evenodd": "w odd", "nonzero": "w != 0", "positive": "w > 0", "negative": "w < 0",
        "abs_geq_two": "|w| >= 2"}


def pictures():
    """``{file name: SVG text}`` of every picture."""
    out = {}
    for rule, what in WHAT.items():
        t = triangulate(RINGS, fill_rule=rule)
        xy = np.array([[t.vertices[v] for v in tri] for tri in t.triangles.tolist()]).reshape(-1, 3, 2)
        title = f'fill_rule="{rule}": {what} ({len(t)} triangles, {len(t.vertices) - t.n_input} new vertices)'
        out[f"{rule}.svg"] = render_svg(RINGS, xy, check=False, width=640, title=title)
    return out


def main():
    for name, text in pictures().items():
        with open(os.path.join(HERE, name), "w", encoding="utf-8") as handle:
            handle.write(text)


if __name__ == "__main__":
    main()
