"""Regenerate tests/data/validator/: one exactly valid triangulation per earcut fixture.

For every fixture, the first peer whose result the validator accepts (mapbox_earcut, then
Triangle without Steiner points, then manifold3d) gives the triangles, stored as (m, 3) indices
into the concatenated input vertices. Fixtures that no peer triangulates validly (ill-formed
input) are listed with "triangles": null. Run: python benchmarks/make_validator_data.py
"""
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
FIXTURES = os.path.join(HERE, "..", "tests", "data", "earcut")
OUT = os.path.join(HERE, "..", "tests", "data", "validator")


def to_input_indices(rings, result):
    """Peer result -> (m, 3) indices into the input rows, or None when it has new vertices."""
    triangles = np.asarray(result["triangles"], dtype=np.int64).reshape(-1, 3)
    if result.get("vertices") is None:
        return triangles
    rows = {}
    for k, p in enumerate(p for ring in rings for p in ring):
        rows.setdefault((float(p[0]), float(p[1])), k)
    try:
        mapping = np.array([rows[(x, y)] for x, y in result["vertices"]], dtype=np.int64)
    except KeyError:
        return None
    return mapping[triangles]


def main(argv=None):
    import argparse
    import importlib.util
    argparse.ArgumentParser(description=__doc__.splitlines()[0] + " Overwrites tests/data/validator/; "
                            "needs mapbox_earcut, triangle and manifold3d (pip install -e '.[peers]')."
                            ).parse_args(argv)
    missing = [m for m in ("mapbox_earcut", "triangle", "manifold3d") if importlib.util.find_spec(m) is None]
    if missing:
        print(f"make_validator_data: {', '.join(missing)} not installed (pip install -e '.[peers]'); "
              "nothing written", file=sys.stderr)
        return 2
    from earclip_exact.peers.adapters import run
    from earclip_exact import validate
    os.makedirs(OUT, exist_ok=True)
    summary = {}
    for name in sorted(os.listdir(FIXTURES)):
        if not name.endswith(".json") or name == "expected.json":
            continue
        with open(os.path.join(FIXTURES, name), encoding="utf-8") as handle:
            rings = json.load(handle)
        chosen = None
        for peer in ("mapbox_earcut", "triangle", "manifold3d"):
            try:
                triangles = to_input_indices(rings, run(peer, rings, **(
                    {"merge_duplicates": True} if peer == "triangle" else {})))
            except Exception:
                continue
            if triangles is not None and validate(rings, triangles).valid:
                chosen = (peer, triangles.tolist())
                break
        summary[name] = chosen[0] if chosen else None
        document = {"fixture": name, "peer": chosen[0] if chosen else None,
                    "triangles": chosen[1] if chosen else None}
        with open(os.path.join(OUT, name), "w", encoding="utf-8") as handle:
            json.dump(document, handle, separators=(",", ":"))
            handle.write("\n")
    print(json.dumps(summary, indent=1))
    return 0


if __name__ == "__main__":
    sys.path.insert(0, os.path.join(HERE, ".."))
    sys.exit(main())
