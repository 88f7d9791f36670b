"""The command line: ``python -m fuzz run|replay|summary|atheris ...``.

Exit codes: 0 done (``run``, ``replay``: no earclip_exact case failed), 1 an earclip_exact case
failed (a bug in our triangulator: please report it), 2 usage errors, a target that cannot be
loaded, a missing path or a missing optional dependency.
"""
import argparse
import importlib.util
import os
import sys

from .families import ALL_FAMILIES

EXIT_CODES = ("exit codes: 0 done (no earclip_exact case failed), 1 an earclip_exact case failed "
              "(a bug: please report it), 2 usage error, unknown or unloadable target, missing path "
              "or missing dependency")
PEER_NAMES = "earclip_exact, mapbox_earcut, earcut_py, triangle, shapely, manifold3d"


class UsageError(ValueError):
    """A command line that cannot be run as given: exit 2 with the message."""


def positive_seconds(text):
    """argparse type: a number of seconds greater than zero."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a positive, finite number of seconds, got {text}")
    return value


def non_negative(kind):
    def parse(text):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a {kind.__name__}") from None
        if not value >= 0:
            raise argparse.ArgumentTypeError(f"must be at least 0, got {text}")
        return value
    return parse


def build_parser():
    parser = argparse.ArgumentParser(
        prog="python -m fuzz", epilog=EXIT_CODES,
        description="Fuzz polygon triangulators against the exact validator. Findings are saved "
                    "under ./fuzz-findings/TARGET/ by default; the corpus shipped with the package "
                    "is read-only.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    run = sub.add_parser(
        "run", help="fuzz one target for a time budget, saving shrunk failures", epilog=EXIT_CODES,
        description="Draw polygons from the strategy families, run the target on each in a capped "
                    "worker subprocess, judge the answer with the exact validator, shrink each new "
                    "kind of failure and save it (a rings file and a .meta.json description).")
    run.add_argument("--target", default="earclip_exact",  # also earclip_exact_monotone, _earclip
                     help=f"what to fuzz: a built-in target ({PEER_NAMES}) or module:function, "
                          "a function of rings importable from the current directory "
                          "(default earclip_exact)")
    run.add_argument("--family", action="append", choices=ALL_FAMILIES, dest="families",
                     metavar="FAMILY", help="a strategy family (repeatable); all well-formed "
                                            f"families by default; one of: {', '.join(ALL_FAMILIES)}")
    run.add_argument("--seconds", type=positive_seconds, default=60.0,
                     help="time budget in seconds, shrinking excluded (default 60)")
    run.add_argument("--seed", type=int, default=0, help="campaign seed: same seed, same cases (default 0)")
    run.add_argument("--out", default=None,
                     help="directory for the findings (default ./fuzz-findings/TARGET, TARGET with "
                          "':' written '_')")
    run.add_argument("--per-kind", type=non_negative(int), default=3,
                     help="shrunk examples to keep per defect kind (default 3)")
    run.add_argument("--shrink-seconds", type=non_negative(float), default=60.0,
                     help="time allowed to shrink one failure (default 60)")
    where = run.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=None, metavar="N",
                       help="run N shards of the campaign in local processes (seeds SEED*1000+k)")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="run the shards on the Dask cluster at ADDRESS (one a worker thread)")
    add_caps(run)
    run.set_defaults(handler=run_command)
    rep = sub.add_parser(
        "replay", help="re-run saved cases; exit 1 if an earclip_exact case still fails", epilog=EXIT_CODES,
        description="Re-run the cases of a findings directory, one case file, or a corpus shipped "
                    "with the package (give its name: " + PEER_NAMES + ").")
    rep.add_argument("path", help="a findings directory (e.g. fuzz-findings/my_tri_triangulate), a "
                                  "case file (rings JSON), or the name of a shipped corpus")
    rep.add_argument("--target", default=None,
                     help="replay against this target instead of the one recorded in each case's "
                          ".meta.json (needed for a rings file without one)")
    add_caps(rep)
    rep.set_defaults(handler=replay_command)
    table = sub.add_parser(
        "summary", help="print a markdown table of a corpus root", epilog=EXIT_CODES,
        description="One row per target directory: the saved defect kinds and example names.")
    table.add_argument("path", nargs="?", default=None,
                       help="a corpus root holding one directory per target (default: the corpus "
                            "shipped with the package; ./fuzz-findings for your own)")
    table.set_defaults(handler=summary_command)
    guided = sub.add_parser(
        "atheris", help="coverage-guided fuzzing in-process with atheris (optional)", epilog=EXIT_CODES,
        description="libFuzzer mutations through atheris, turned into polygons of the families; "
                    "the target runs in this process, without caps.")
    guided.add_argument("--target", default="earclip_exact", help="earclip_exact or module:function")
    guided.add_argument("--family", action="append", choices=ALL_FAMILIES, dest="families",
                        metavar="FAMILY", help="a strategy family (repeatable)")
    guided.add_argument("--seconds", type=positive_seconds, default=60.0, help="time budget (default 60)")
    guided.add_argument("--seed", type=int, default=0, help="seed (default 0)")
    guided.add_argument("--out", default=None, help="directory for the findings (default ./fuzz-findings/TARGET)")
    guided.set_defaults(handler=atheris_command)
    return parser


def require_hypothesis():
    try:
        import hypothesis  # noqa: F401
    except ImportError:
        raise UsageError("fuzzing needs hypothesis, which is not installed: "
                         "pip install 'earclip-exact[fuzz]' (or pip install hypothesis)") from None


def atheris_command(args):
    if importlib.util.find_spec("atheris") is None:
        raise UsageError("atheris is not installed (pip install atheris); use `run` instead")
    require_hypothesis()
    from .guided import run_atheris
    run_atheris(args.target, args.families, args.seconds, args.seed, args.out)
    return 0


def summary_command(args):
    from .campaign import SHIPPED_CORPUS, summarize_corpus
    root = args.path or SHIPPED_CORPUS
    if not os.path.isdir(root):
        raise UsageError(f"{root}: not a directory (summary takes a corpus root holding one "
                         "directory per target)")
    rows = summarize_corpus(root)
    if not rows:
        raise UsageError(f"{root}: no target directories in it (summary takes a corpus root, "
                         "e.g. fuzz-findings, not one target's directory)")
    print("| target | defect kinds (saved examples) | examples |")
    print("|---|---|---|")
    for target, kinds, files in rows:
        shown = ", ".join(f"{k} ({n})" for k, n in sorted(kinds.items()))
        print(f"| {target} | {shown or 'none'} | {', '.join(files[:4])} |")
    return 0


def add_caps(parser):
    parser.add_argument("--timeout", type=positive_seconds, default=10.0,
                        help="seconds one case may take before the worker is killed (default 10)")
    parser.add_argument("--memory-mb", type=non_negative(float), default=2048,
                        help="address-space cap of the worker in MiB, 0 for none (default 2048)")


def run_command(args):
    require_hypothesis()
    from .targets import Target
    Target(args.target)  # an unknown name is a usage error before anything starts
    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers must be at least 1, got {args.workers}")
    caps = dict(per_kind=args.per_kind, shrink_seconds=args.shrink_seconds,
                timeout=args.timeout, memory_mb=args.memory_mb)
    if args.scheduler or (args.workers or 1) > 1:
        from .parallel import run_parallel
        tally = run_parallel(args.target, args.families, args.seconds, args.seed, args.out,
                             workers=args.workers, scheduler=args.scheduler, **caps)
    else:
        from .campaign import run_campaign
        tally = run_campaign(args.target, args.families, args.seconds, args.seed, args.out, **caps)
    print(f"{args.target}: {tally.cases} cases, {tally.failing} failing")
    for kind, count in sorted(tally.by_kind.items()):
        print(f"  {kind}: {count}")
    print("  by family (failing/cases): " + ", ".join(
        f"{family} {failing}/{cases}" for family, (cases, failing) in sorted(tally.by_family.items())))
    for path in tally.saved:
        print(f"  saved {path}")
    if tally.saved:
        print(f"  replay them: python -m fuzz replay {os.path.dirname(tally.saved[0])}")
    return 1 if tally.failing and args.target.startswith("earclip_exact") else 0


def resolve_replay_path(path):
    """The path to replay: as given when it exists, else the shipped corpus of that name."""
    from .campaign import SHIPPED_CORPUS
    if os.path.exists(path):
        return path
    shipped = os.path.join(SHIPPED_CORPUS, os.path.basename(os.path.normpath(path)))
    if os.sep not in os.path.normpath(path) and os.path.isdir(shipped):
        return shipped
    known = ", ".join(sorted(os.listdir(SHIPPED_CORPUS))) if os.path.isdir(SHIPPED_CORPUS) else "none"
    raise UsageError(f"{path}: no such file or directory (nor a shipped corpus: {known})")


def replay_command(args):
    from .campaign import replay
    path = resolve_replay_path(args.path)
    results = replay(path, args.target, timeout=args.timeout, memory_mb=args.memory_mb)
    if not results:
        raise UsageError(f"{path}: no case files in it (rings .json files)")
    failed_ours = False
    for file, target, kinds in results:
        print(f"{'FAIL' if kinds else 'pass'} {target} {os.path.basename(file)}"
              + (f" ({', '.join(kinds)})" if kinds else ""))
        failed_ours |= bool(kinds) and target.startswith("earclip_exact")
    print(f"{len(results)} cases, {sum(1 for r in results if r[2])} failing")
    return 1 if failed_ours else 0


def main(argv=None):
    """Run the fuzz command line; return the exit status.

    Examples
    --------
    >>> main(["replay", "/nonexistent"])
    2
    """
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as stop:  # argparse has printed the usage or the help
        return 0 if stop.code in (0, None) else 2
    try:
        return args.handler(args)
    except ValueError as exc:  # UsageError, TargetError, bad case files
        print(f"python -m fuzz {args.command}: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
