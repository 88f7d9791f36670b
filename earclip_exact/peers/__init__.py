"""Other triangulators (mapbox_earcut, earcut-py, Triangle, shapely, manifold3d): ``adapters``, the
one set of peer adapters (used by ``compare``, ``fuzz`` and ``benchmarks/``), and ``compare``
(``python -m earclip_exact.peers.compare DIR``), which runs them in workers and judges each answer
with the validator.

May import: ``predicates``' public API, ``earclip_exact.errors``, the validator, the public
``earclip_exact.api`` (to seed Triangle's holes, each seed proved exactly inside), numpy, the
standard library and the peers themselves (inside the adapters only).
"""
