"""Other triangulators (mapbox_earcut, earcut-py, Triangle, shapely, manifold3d), run and judged by
the validator: ``compare`` (``python -m earclip_exact.peers.compare DIR``).

May import: ``predicates``' public API, ``earclip_exact.errors``, the validator, numpy, the
standard library and the peers themselves (inside the worker functions only); never the
triangulator.
"""
