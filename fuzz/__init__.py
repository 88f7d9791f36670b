"""A fuzzing harness for polygon triangulators, with the exact validator as its oracle.

Modules
-------
strategies
    Hypothesis strategies for polygons: simple ones, ones with holes, and named families of hard
    input (needs hypothesis, a test extra).
targets
    One interface, ``Target(name).run(rings) -> Outcome``, over earclip_exact, the installed
    peers and any ``module:function`` you name, each run in a capped worker subprocess.
judge
    Turns an ``Outcome`` into defect kinds, with ``earclip_exact.validate`` as the oracle.
campaign
    The ``python -m fuzz run`` loop (generate, judge, shrink, save) and ``replay``.

Importing ``fuzz`` imports none of them, so it works without hypothesis.
"""
