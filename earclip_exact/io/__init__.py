"""Input and output for people and files: JSON, GeoJSON and triangle files (``formats``) and SVG
drawings of rings, triangles and defects (``render``).

May import: ``earclip_exact.errors``, the validator (``render`` draws its defects), numpy and the
standard library; never the triangulator.
"""
