"""The worker subprocess: ``python -m fuzz.worker TARGET MEMORY_MB``, one JSON request per line.

It caps its own address space (``resource.setrlimit(RLIMIT_AS)``), answers ``{"ready": true}``
once the target is imported (or ``{"ready": false, "error": ...}`` when it cannot be, and exits), then reads one ``{"rings": ...}`` line at a time and answers one line
with the target's triangles or the error it raised. The protocol uses a private copy of the
original standard output; file descriptor 1 is pointed at standard error, so that a target that
prints cannot corrupt the answers.
"""
import json
import os
import sys
import time


def cap_memory(megabytes):
    """Limit this process's address space, so a runaway target fails here and not in the machine.

    Not under AddressSanitizer (its runtime preloaded, as in the sanitizer job of .ci/run): ASan
    reserves terabytes of shadow address space and cannot start under such a cap.
    """
    import os
    import resource
    if "libasan" in os.environ.get("LD_PRELOAD", ""):
        return
    if megabytes > 0:
        limit = int(megabytes) << 20
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def error_answer(exc):
    """Describe an exception raised by a target, with the witness of an InvalidPolygonError."""
    answer = {"error_type": type(exc).__name__, "error": str(exc)[:2000]}
    witness = getattr(exc, "witness", None)
    if witness is not None and getattr(exc, "winding", None) is not None:
        from fractions import Fraction
        answer["witness"] = [str(Fraction(v)) for v in witness]
        answer["winding"] = int(exc.winding)
    return answer


def answer_one(run, request):
    start = time.perf_counter()
    try:
        answer = run(request["rings"])
    except (Exception, RecursionError, MemoryError) as exc:
        answer = error_answer(exc)
    answer["seconds"] = time.perf_counter() - start
    return answer


def serve(target, megabytes):
    """Answer requests on standard input until it closes."""
    out = os.fdopen(os.dup(1), "w", encoding="utf-8")
    os.dup2(2, 1)
    cap_memory(megabytes)
    from .adapters import PEER_MODULES, resolve
    try:
        run = resolve(target)
        if target in PEER_MODULES:
            __import__(PEER_MODULES[target])
    except Exception as exc:  # the target cannot be imported: say why, then stop
        out.write(json.dumps({"ready": False, "error": f"{type(exc).__name__}: {exc}"}) + "\n")
        out.flush()
        return
    out.write(json.dumps({"ready": True}) + "\n")
    out.flush()
    for line in sys.stdin:
        out.write(json.dumps(answer_one(run, json.loads(line))) + "\n")
        out.flush()


if __name__ == "__main__":
    serve(sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 0)
