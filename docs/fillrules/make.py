"""Draw the fill-rule pictures of the README: ``python docs/fillrules/make.py`` from the top folder."""
import numpy as np

from earclip_exact.api import triangulate
from earclip_exact.io.render import render_svg

RINGS = [[(0, 10), (6, -8), (-10, 3), (10, 3), (-6, -8)],  # a pentagram, clockwise
         [(14, -8), (24, -8), (24, 2), (14, 2)], [(19, -3), (29, -3), (29, 7), (19, 7)],  # CCW squares
         [(26, 0), (26, 10), (34, 10), (34, 0)]]  # a clockwise square
WHAT = {"evenodd": "w odd", "nonzero": "w != 0", "positive": "w > 0", "negative": "w < 0",
        "abs_geq_two": "|w| >= 2"}

for rule, what in WHAT.items():
    t = triangulate(RINGS, fill_rule=rule)
    xy = np.array([[t.vertices[v] for v in tri] for tri in t.triangles.tolist()]).reshape(-1, 3, 2)
    title = f'fill_rule="{rule}": {what} ({len(t)} triangles, {len(t.vertices) - t.n_input} new vertices)'
    with open(f"docs/fillrules/{rule}.svg", "w", encoding="utf-8") as handle:
        handle.write(render_svg(RINGS, xy, check=False, width=640, title=title))
