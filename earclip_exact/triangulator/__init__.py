"""The triangulator: from input rings to triangles, one module a step, in call order.

1. ``inputs``       read rings, GeoJSON or ``__geo_interface__`` into exact coordinate lists;
2. ``boundary``     the strict builder: clean and orient rings, split edges at points, cancel,
                    check w in {0, 1} (``sweep`` and ``candidates`` find crossings), trace loops;
   ``witness``      the exact witness point of an ill-formed polygon, and winding numbers;
   ``planar``       the boundary layer shared by both builders (``Boundary``, cancelling, tracing);
3. ``fillrule``     the fill-rule builder, on the exact segment arrangement (``arrangement``);
4. ``bridge``       join each hole to its face's ring;
5. ``ring``         doubly linked rings in flat arrays (no geometry);
6. ``clip``         clip ears (``spatial``: the float candidate grid, a filter only).

The per-vertex and per-edge work is moving into the compiled core (``csrc/``, extension
``_core``); ``core`` is its Python glue.

May import: ``predicates``' public API, ``earclip_exact.errors``, numpy and the standard library;
never the validator, the mesh tools, I/O or the CLI.
"""
