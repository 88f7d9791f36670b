"""Mesh tools on a finished triangulation: Lawson flips and point insertion (``refinement``), and
the angle / aspect / edge-length report (``quality``, floats for people, no decisions).

May import: ``predicates``' public API, ``earclip_exact.errors``, ``earclip_exact.result``,
the compiled core through its glue ``earclip_exact.triangulator.core`` (the flips run there:
``refine_triangles``), the triangulator's coordinate reader (``triangulator.inputs.read_point``,
so that inserted points are read as the rings are), numpy and the standard library; never the
triangulator's other internals or the validator.
"""
