"""Adapters: call one triangulator on rings and return its answer in one form.

The peers' adapters are ``earclip_exact.peers.adapters`` (one set for compare, fuzz and the
benchmarks); this module adds earclip_exact itself, the self-tests and user targets. Each adapter
takes rings (lists of ``(x, y)``) and returns a dict with ``triangles`` (a list of
index triples into ``vertices``) and ``vertices`` (a list of ``[x, y]``, or None when the indices
refer to the concatenated input vertices, ring by ring). They run inside the worker subprocess
(``fuzz.worker``), never in the fuzzing process, so a crash takes down only the worker.

A user target is any ``"module:function"`` whose function takes rings and returns an (m, 3)
index array into the concatenated input vertices, a flat list of 3m indices, or such a dict.
"""
import functools
import importlib

import numpy as np
from earclip_exact.peers import adapters as peers


def run_earclip_exact(rings, method=None):
    from earclip_exact import triangulate
    return {"triangles": triangulate(rings, method=method).triangles.tolist(), "vertices": None}


def run_selftest_hang(rings):
    """A target that never answers, to test that hangs are recorded."""
    import time
    while True:
        time.sleep(1)


def run_selftest_crash(rings):
    """A target that kills its process, to test that crashes are recorded."""
    import os
    os.abort()


def run_selftest_memory(rings):
    """A target that allocates without bound, to test the memory cap."""
    hog = []
    while True:
        hog.append(bytearray(1 << 26))


def run_selftest_wrong(rings):
    """A target that answers with one fixed triangle: wrong for almost every polygon."""
    return {"triangles": [[0, 1, 2]], "vertices": None}


BUILTIN = {
    "earclip_exact": run_earclip_exact,  # the default method ("auto")
    "earclip_exact_monotone": functools.partial(run_earclip_exact, method="monotone"),
    "earclip_exact_earclip": functools.partial(run_earclip_exact, method="earclip"),
    **{name: functools.partial(peers.run, name) for name in peers.PREPARE},  # the peers, raw input
    "selftest_hang": run_selftest_hang,
    "selftest_crash": run_selftest_crash,
    "selftest_memory": run_selftest_memory,
    "selftest_wrong": run_selftest_wrong,
}
PEER_MODULES = {**peers.MODULES, "earclip_exact": "earclip_exact",
                "earclip_exact_monotone": "earclip_exact", "earclip_exact_earclip": "earclip_exact"}


def resolve(name):
    """Return the adapter function for a built-in target name or a ``module:function`` spec."""
    if name in BUILTIN:
        return BUILTIN[name]
    module, sep, attr = name.partition(":")
    if not sep:
        raise ValueError(f"unknown target {name!r}: use one of {', '.join(BUILTIN)} or module:function")
    if not module or not attr:
        raise ValueError(f"target {name!r} is not of the form module:function")
    function = getattr(importlib.import_module(module), attr, None)
    if not callable(function):
        raise ValueError(f"module {module!r} has no function {attr!r}")
    return lambda rings: normalize_answer(function(rings))


def normalize_answer(answer):
    """Turn a user function's answer (array, flat list, or dict) into the adapters' dict."""
    if isinstance(answer, dict):
        return answer
    if hasattr(answer, "triangles"):  # a Triangulation-like object
        return {"triangles": np.asarray(answer.triangles).tolist(),
                "vertices": np.asarray(answer.vertices).tolist()}
    return {"triangles": np.asarray(answer, dtype=np.int64).reshape(-1, 3).tolist(), "vertices": None}
