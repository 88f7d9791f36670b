"""Triangulators behind one interface, each run in a capped worker subprocess.

``Target(name).run(rings)`` returns an ``Outcome``: the triangles, or the error the target raised,
or the record of a crash (the worker died) or a timeout (the worker was killed). The worker is
persistent: it is started on first use, answers one case after another, and is restarted after a
crash or a timeout, so a hang or a segmentation fault in a peer is one recorded outcome, not the
end of the campaign.

Names: ``earclip_exact``, the installed peers (``mapbox_earcut``, ``earcut_py``, ``triangle`` in
'p' mode, ``shapely`` (constrained_delaunay_triangles), ``manifold3d``), the self-test targets
``selftest_hang``, ``selftest_crash``, ``selftest_memory``, ``selftest_wrong``, or any
``"module:function"`` importable by the worker.
"""
import importlib.util
import json
import os
import select
import subprocess
import sys
import time
from dataclasses import dataclass, field

from .adapters import BUILTIN, PEER_MODULES

class TargetError(ValueError):
    """A target that cannot be run at all: an unknown name, or a module or function that does not import."""


PEERS = ("mapbox_earcut", "earcut_py", "triangle", "shapely", "manifold3d")
STARTUP_SECONDS = 120.0


@dataclass
class Outcome:
    """What one run of a target on one polygon gave.

    Attributes
    ----------
    triangles : list or None
        Index triples (into ``vertices``, or into the concatenated input vertices when
        ``vertices`` is None), or coordinate triples when ``coordinates``; None when no answer.
    error, error_type : str or None
        The exception the target raised, if any.
    witness, winding : optional
        For an ``InvalidPolygonError``: the exact witness (strings of Fractions) and its winding.
    crashed, timed_out : bool
        The worker died (``returncode`` says how) or was killed at the time cap.
    seconds : float
        Wall time of the call, as measured in the worker (or up to the kill).
    """

    target: str
    triangles: list = None
    vertices: list = None
    coordinates: bool = False
    error: str = None
    error_type: str = None
    witness: list = None
    winding: int = None
    crashed: bool = False
    timed_out: bool = False
    returncode: int = None
    seconds: float = 0.0
    extra: dict = field(default_factory=dict)

    @property
    def answered(self):
        return self.triangles is not None


def available_targets():
    """Return the built-in targets whose module is importable here (earclip_exact always)."""
    return [name for name in ("earclip_exact",) + PEERS
            if importlib.util.find_spec(PEER_MODULES[name]) is not None]


class Target:
    """A triangulator run in a persistent, capped worker subprocess.

    Parameters
    ----------
    name : str
        A built-in target name or ``"module:function"``.
    timeout : float
        Seconds one case may take before the worker is killed and the case recorded as timed out.
    memory_mb : float
        Address-space cap of the worker (RLIMIT_AS), in MiB; 0 for none.

    Examples
    --------
    >>> with Target("earclip_exact") as target:
    ...     outcome = target.run([[(0, 0), (1, 0), (0, 1)]])
    >>> len(outcome.triangles), outcome.error, outcome.crashed, outcome.timed_out
    (1, None, False, False)
    """

    def __init__(self, name, timeout=10.0, memory_mb=2048):
        if name not in BUILTIN and ":" not in name:
            raise TargetError(f"unknown target {name!r}: use one of {', '.join(BUILTIN)} or module:function")
        self.name = name
        self.timeout = timeout
        self.memory_mb = memory_mb
        self.process = None
        self.buffer = b""
        self.restarts = 0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def start(self):
        """Start the worker and wait until it has imported the target."""
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", PYTHONHASHSEED="0")
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        env["PYTHONPATH"] = os.pathsep.join([root, os.getcwd()] + [p for p in [env.get("PYTHONPATH")] if p])
        self.process = subprocess.Popen(
            [sys.executable, "-m", "fuzz.worker", self.name, str(self.memory_mb)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env)
        self.buffer = b""
        line = self.read_line(STARTUP_SECONDS)
        answer = json.loads(line) if line is not None else {}
        if not answer.get("ready"):
            self.kill()
            if "error" in answer:
                raise TargetError(f"target {self.name!r} cannot be loaded: {answer['error']}")
            raise TargetError(f"the worker for target {self.name!r} did not start within "
                              f"{STARTUP_SECONDS:.0f} s")

    def read_line(self, seconds):
        """Return one line from the worker, or None at EOF or after ``seconds``."""
        deadline = time.monotonic() + seconds
        fd = self.process.stdout.fileno()
        while b"\n" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([fd], [], [], left)[0]:
                return None
            chunk = os.read(fd, 1 << 20)
            if not chunk:
                return None
            self.buffer += chunk
        line, _, self.buffer = self.buffer.partition(b"\n")
        return line

    def run(self, rings):
        """Run the target on rings (lists of (x, y)) and return an ``Outcome``; never raises for it."""
        if self.process is None or self.process.poll() is not None:
            self.start()
        request = json.dumps({"rings": [[list(map(float_or_int, p)) for p in ring] for ring in rings]})
        started = time.monotonic()
        try:
            self.process.stdin.write(request.encode() + b"\n")
            self.process.stdin.flush()
        except (BrokenPipeError, OSError):
            return self.record_death(started)
        line = self.read_line(self.timeout)
        if line is None:
            if self.process.poll() is None and time.monotonic() - started >= self.timeout:
                self.kill()
                return Outcome(self.name, timed_out=True, seconds=time.monotonic() - started)
            return self.record_death(started)
        answer = json.loads(line)
        return Outcome(self.name, triangles=answer.get("triangles"), vertices=answer.get("vertices"),
                       coordinates=bool(answer.get("coordinates")), error=answer.get("error"),
                       error_type=answer.get("error_type"), witness=answer.get("witness"),
                       winding=answer.get("winding"), seconds=answer.get("seconds", 0.0))

    def record_death(self, started):
        code = self.process.wait()
        self.process = None
        self.restarts += 1
        return Outcome(self.name, crashed=True, returncode=code, seconds=time.monotonic() - started)

    def kill(self):
        if self.process is not None:
            self.process.kill()
            self.process.wait()
            self.process = None
            self.restarts += 1

    def close(self):
        """Stop the worker (it exits when its input closes)."""
        if self.process is not None:
            try:
                self.process.stdin.close()
                self.process.wait(timeout=5)
            except (OSError, subprocess.TimeoutExpired):
                self.process.kill()
                self.process.wait()
            self.process = None


def float_or_int(value):
    """Keep ints as ints (exact in JSON) and turn every other number into a float."""
    return value if isinstance(value, int) else float(value)
