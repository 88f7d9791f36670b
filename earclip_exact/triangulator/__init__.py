"""The triangulator's pipeline: input reading, the boundary pre-pass, bridging and clipping.

The per-vertex and per-edge work is the compiled core (``csrc/``, extension ``_core``); ``core.py``
is its Python glue. Imports ``predicates``' public API and ``earclip_exact.errors`` only.
"""
