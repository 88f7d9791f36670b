"""The fuzzing loop: draw cases, run the target, judge them exactly, shrink failures, save them.

A campaign is a sequence of hypothesis rounds (each ``ROUND_EXAMPLES`` cases, seeded from the
campaign seed) until the time budget is spent. Inside a round, a case whose primary defect kind is
new (fewer than ``per_kind`` examples saved) raises ``Finding``; hypothesis then shrinks it,
accepting only smaller cases that keep that primary kind, and the shrunk case is written to the
corpus as ``KIND-FAMILY-HASH.json`` (the rings) and ``KIND-FAMILY-HASH.meta.json`` (target, kinds,
seed, family, the command to reproduce it). Shrinking stops after ``shrink_seconds``, keeping the
smallest case found so far.
"""
import hashlib
import json
import os
import sys
import time
from dataclasses import dataclass, field

from .families import ILL_FORMED_FAMILIES
from .judge import judge, primary_kind
from .oracle import signed_area2
from .targets import Target

ROUND_EXAMPLES = 200


class Finding(Exception):
    """Raised inside a hypothesis round for a failing case, so that hypothesis shrinks it."""

    def __init__(self, family, rings, kinds, message=None):
        self.family, self.rings, self.kinds, self.message = family, rings, kinds, message
        super().__init__(f"{primary_kind(kinds)} on a {family} polygon")


@dataclass
class Tally:
    """Counts of one campaign: cases run, failing cases by primary kind, files written."""

    cases: int = 0
    failing: int = 0
    by_kind: dict = field(default_factory=dict)
    saved: list = field(default_factory=list)
    saved_by_kind: dict = field(default_factory=dict)
    flaky: int = 0
    by_family: dict = field(default_factory=dict)  # family -> [cases, failing]

    def add(self, kinds, family=None):
        self.cases += 1
        counts = self.by_family.setdefault(family, [0, 0])
        counts[0] += 1
        if kinds:
            self.failing += 1
            counts[1] += 1
            kind = primary_kind(kinds)
            self.by_kind[kind] = self.by_kind.get(kind, 0) + 1

    def line(self, target, left):
        kinds = ", ".join(f"{k}: {n}" for k, n in sorted(self.by_kind.items()))
        return (f"[{target}] {self.cases} cases, {self.failing} failing ({kinds or 'none'}), "
                f"{len(self.saved)} saved, {max(0, left):.0f} s left")


def case_name(family, rings, kinds):
    digest = hashlib.sha1(json.dumps(rings_to_json(rings)).encode()).hexdigest()[:8]
    return f"{primary_kind(kinds).replace(':', '_')}-{family}-{digest}"


def rings_to_json(rings):
    return [[list(p) for p in ring] for ring in rings]


def save_case(out_dir, target, family, rings, kinds, seed, message=None):
    """Write one failing case (rings and description) to ``out_dir``; return the rings file path."""
    os.makedirs(out_dir, exist_ok=True)
    name = case_name(family, rings, kinds)
    path = os.path.join(out_dir, name + ".json")
    with open(path, "w", encoding="utf-8") as handle:
        json.dump(rings_to_json(rings), handle)
        handle.write("\n")
    meta = {"target": target, "kinds": list(kinds), "primary": primary_kind(kinds), "family": family,
            "seed": seed, "rings": len(rings), "vertices": sum(len(r) for r in rings),
            "reproduce": f"python -m fuzz replay {os.path.relpath(path)} --target {target}"}
    if message:
        meta["message"] = message[:500]
    with open(os.path.join(out_dir, name + ".meta.json"), "w", encoding="utf-8") as handle:
        json.dump(meta, handle, indent=1)
        handle.write("\n")
    return path


FINDINGS_DIR = "fuzz-findings"
SHIPPED_CORPUS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def default_out_dir(target_name):
    """Where ``run`` saves the findings for a target by default: ``fuzz-findings/TARGET`` here."""
    return os.path.join(FINDINGS_DIR, target_name.replace(":", "_"))


def run_campaign(target_name, families=None, seconds=60.0, seed=0, out_dir=None, per_kind=3,
                 shrink_seconds=60.0, timeout=10.0, memory_mb=2048, progress=sys.stderr):
    """Fuzz one target for ``seconds``; save each new failure, shrunk; return the ``Tally``.

    Parameters
    ----------
    target_name : str
        A target of ``fuzz.targets`` (``earclip_exact``, a peer, or ``module:function``).
    families : list of str, optional
        Strategy families to draw from (all well-formed ones by default).
    out_dir : str, optional
        Where failures go; ``fuzz-findings/TARGET`` under the current directory by default (the
        corpus shipped in the package is never written to).
    per_kind : int
        At most this many shrunk examples are saved per primary defect kind.
    progress : file or None
        Where the progress line goes (standard error by default).
    """
    from hypothesis.errors import Flaky

    from .strategies import check_families
    families = check_families(families)
    out_dir = out_dir or default_out_dir(target_name)
    tally = Tally()
    deadline = time.monotonic() + seconds
    show = Progress(progress, tally, target_name, deadline)
    with Target(target_name, timeout=timeout, memory_mb=memory_mb) as target:
        target.start()  # a target that cannot be imported fails here, with its import error
        round_number = 0
        while time.monotonic() < deadline:
            search = Search(target, tally, show, deadline, per_kind, shrink_seconds)
            try:
                search.run_round(families, seed * 100003 + round_number)
            except Flaky:  # a target that answers differently on the same input: go on
                tally.flaky += 1
            except Finding as found:
                keep_finding(target, found, out_dir, target_name, seed, shrink_seconds, tally)
            round_number += 1
    show.finish()
    return tally


class Progress:
    """The progress line of a campaign: rewritten in place on a terminal, every 10 s otherwise."""

    def __init__(self, out, tally, target_name, deadline):
        self.out, self.tally, self.target_name, self.deadline = out, tally, target_name, deadline
        self.live = out is not None and out.isatty()
        self.last = 0.0

    def __call__(self, force=False):
        now = time.monotonic()
        if self.out is None or not (force or now - self.last > (0.5 if self.live else 10)):
            return
        self.last = now
        line = self.tally.line(self.target_name, self.deadline - now)
        self.out.write("\r" + line + " " * 4 if self.live else line + "\n")
        self.out.flush()

    def finish(self):
        self(force=True)
        if self.live:
            self.out.write("\n")


class Search:
    """One hypothesis round: run and judge each case; raise ``Finding`` on a new failure, then
    accept only shrinks that keep its primary kind, until ``shrink_seconds`` have passed."""

    def __init__(self, target, tally, show, deadline, per_kind, shrink_seconds):
        self.target, self.tally, self.show = target, tally, show
        self.deadline, self.per_kind, self.shrink_seconds = deadline, per_kind, shrink_seconds
        self.kind = None  # the primary kind being shrunk, once a failure is found
        self.since = None
        self.failing = {}  # rings as JSON -> (kinds, message) of every failing case seen

    def run_round(self, families, seed):
        from hypothesis import HealthCheck, Phase, Verbosity, given, settings
        from hypothesis import seed as hypothesis_seed

        from .strategies import cases

        @settings(max_examples=ROUND_EXAMPLES, deadline=None, database=None,
                  suppress_health_check=list(HealthCheck), report_multiple_bugs=False,
                  phases=(Phase.generate, Phase.shrink), verbosity=Verbosity.quiet)
        @hypothesis_seed(seed)
        @given(cases(families))
        def one_round(case):
            self.examine(*case)

        one_round()

    def examine(self, family, rings):
        key = json.dumps(rings_to_json(rings))
        shrinking = self.kind is not None
        if shrinking and time.monotonic() - self.since > self.shrink_seconds:
            if key in self.failing:  # keep the smallest failure reproducible
                raise Finding(family, rings, *self.failing[key])
            return
        if not shrinking and time.monotonic() >= self.deadline:
            return
        outcome = self.target.run(rings)
        kinds = judge(rings, outcome, family)
        if not shrinking:
            self.tally.add(kinds, family)
        self.show()
        if not kinds or not self.worth_keeping(primary_kind(kinds), shrinking):
            return
        self.failing[key] = (kinds, outcome.error)
        raise Finding(family, rings, kinds, outcome.error)

    def worth_keeping(self, kind, shrinking):
        """A shrink must keep the primary kind; a new failure needs room under ``per_kind``."""
        if shrinking:
            return kind == self.kind
        if self.tally.saved_by_kind.get(kind, 0) >= self.per_kind:
            return False
        self.kind, self.since = kind, time.monotonic()
        return True


def keep_finding(target, found, out_dir, target_name, seed, shrink_seconds, tally):
    """Reduce a shrunk finding greedily, save it to the corpus and count it."""
    kind = primary_kind(found.kinds)
    rings, kinds, message = reduce_case(target, found.family, found.rings, found.kinds,
                                        found.message, time.monotonic() + shrink_seconds)
    path = save_case(out_dir, target_name, found.family, rings, kinds, seed, message)
    if path not in tally.saved:  # the same shrunk case can be found twice
        tally.saved.append(path)
    tally.saved_by_kind[kind] = tally.saved_by_kind.get(kind, 0) + 1


def region_area2(rings):
    """Twice the area of a well-formed polygon's region: |outer| minus the holes, exactly."""
    areas = [abs(signed_area2(ring)) for ring in rings]
    return areas[0] - sum(areas[1:])


def is_well_formed(rings):
    """Whether the rings define a region under the strict rule, by the exact validator."""
    from earclip_exact import validate
    try:
        report = validate(rings_to_json(rings), [])
    except ValueError:
        return False
    return not any(d.kind == "ill_formed_input" for d in report.defects)


def smaller_cases(rings):
    """Yield the rings with one hole removed, then with one vertex removed (rings keep 3)."""
    for k in range(len(rings) - 1, 0, -1):
        yield rings[:k] + rings[k + 1:]
    for k, ring in enumerate(rings):
        if len(ring) > 3:
            for v in range(len(ring)):
                yield rings[:k] + [ring[:v] + ring[v + 1:]] + rings[k + 1:]


def reduce_case(target, family, rings, kinds, message, deadline):
    """Greedily delete holes and vertices while the case stays well formed and keeps its kind.

    Hypothesis shrinks the draws of the strategies; this shrinks the polygon itself, which finds
    what the construction cannot remove (a guard vertex, a hole that plays no part). A region of
    positive area keeps a positive area, so that the reduction does not drift into the different
    (and less telling) failures of empty polygons.
    """
    kind = primary_kind(kinds)
    if family in ILL_FORMED_FAMILIES or kind == "timeout":
        return rings, kinds, message
    rings = [[tuple(p) for p in ring] for ring in rings]
    keep_area = region_area2(rings) > 0
    progress = True
    while progress and time.monotonic() < deadline:
        progress = False
        for candidate in smaller_cases(rings):
            if time.monotonic() >= deadline:
                break
            if (keep_area and region_area2(candidate) <= 0) or not is_well_formed(candidate):
                continue
            outcome = target.run(candidate)
            got = judge(candidate, outcome, family)
            if got and primary_kind(got) == kind:
                rings, kinds, message, progress = candidate, got, outcome.error, True
                break
    return rings, kinds, message


def corpus_files(path):
    """Return the rings files of a corpus directory (or the one file given), sorted."""
    if os.path.isfile(path):
        return [path]
    return sorted(os.path.join(path, f) for f in os.listdir(path)
                  if f.endswith(".json") and not f.endswith(".meta.json"))


def read_meta(path):
    meta_path = path[:-len(".json")] + ".meta.json"
    if os.path.exists(meta_path):
        with open(meta_path, encoding="utf-8") as handle:
            return json.load(handle)
    return {}


def replay(path, target_name=None, timeout=10.0, memory_mb=2048):
    """Replay a corpus (directory or file); return a list of ``(file, target, kinds)``.

    The target is ``target_name`` if given, else the one in each case's description, else the
    name of the directory when that is a built-in target; otherwise ``ValueError`` says to name
    one. A case file that is not JSON raises ``ValueError`` naming it.
    """
    from .adapters import BUILTIN
    results = []
    targets = {}
    try:
        for file in corpus_files(path):
            meta = read_meta(file)
            folder = os.path.basename(os.path.dirname(os.path.abspath(file)))
            name = target_name or meta.get("target") or (folder if folder in BUILTIN else None)
            if name is None:
                raise ValueError(f"{file}: no target recorded for this case (no .meta.json beside "
                                 "it naming one); pass --target NAME")
            if name not in targets:
                targets[name] = Target(name, timeout=timeout, memory_mb=memory_mb)
            try:
                with open(file, encoding="utf-8") as handle:
                    rings = json.load(handle)
            except (OSError, ValueError) as exc:
                raise ValueError(f"{file}: not a readable rings file ({exc})") from None
            family = meta.get("family")
            kinds = judge(rings, targets[name].run(rings), family if family in ILL_FORMED_FAMILIES else None)
            results.append((file, name, kinds))
    finally:
        for target in targets.values():
            target.close()
    return results


def summarize_corpus(root):
    """Return ``(target, {kind: saved cases}, [file names])`` for each target directory of a corpus root."""
    rows = []
    for name in sorted(os.listdir(root)):
        directory = os.path.join(root, name)
        if not os.path.isdir(directory):
            continue
        kinds, files = {}, []
        for path in corpus_files(directory):
            meta = read_meta(path)
            kind = meta.get("primary", "unknown")
            kinds[kind] = kinds.get(kind, 0) + 1
            files.append(os.path.basename(path))
        rows.append((name, kinds, files))
    return rows
