"""The command line: ``python -m fuzz run ...`` and ``python -m fuzz replay ...``."""
import argparse
import sys

from .families import ALL_FAMILIES


def build_parser():
    parser = argparse.ArgumentParser(prog="python -m fuzz",
                                     description="Fuzz polygon triangulators against the exact validator.")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="fuzz one target for a time budget, saving shrunk failures")
    run.add_argument("--target", default="earclip_exact",
                     help="earclip_exact, a peer (mapbox_earcut, earcut_py, triangle, shapely, "
                          "manifold3d) or module:function")
    run.add_argument("--family", action="append", choices=ALL_FAMILIES, dest="families",
                     help="a strategy family (repeatable); all well-formed families by default")
    run.add_argument("--seconds", type=float, default=60.0, help="time budget (default 60)")
    run.add_argument("--seed", type=int, default=0)
    run.add_argument("--out", default=None, help="corpus directory (default fuzz/corpus/TARGET)")
    run.add_argument("--per-kind", type=int, default=3, help="shrunk examples to keep per defect kind")
    run.add_argument("--shrink-seconds", type=float, default=60.0)
    where = run.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=None, metavar="N",
                       help="run N shards of the campaign in local processes (seeds SEED*1000+k)")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="run the shards on the Dask cluster at ADDRESS (one a worker thread)")
    add_caps(run)
    run.set_defaults(handler=run_command)
    rep = sub.add_parser("replay", help="replay a corpus directory or file; exit 1 if an "
                                        "earclip_exact case still fails")
    rep.add_argument("path")
    rep.add_argument("--target", default=None, help="replay against this target instead of the recorded one")
    add_caps(rep)
    rep.set_defaults(handler=replay_command)
    table = sub.add_parser("summary", help="print a markdown table of a corpus root (fuzz/corpus by default)")
    table.add_argument("path", nargs="?", default=None)
    table.set_defaults(handler=summary_command)
    guided = sub.add_parser("atheris", help="coverage-guided fuzzing in-process with atheris (optional)")
    guided.add_argument("--target", default="earclip_exact")
    guided.add_argument("--family", action="append", choices=ALL_FAMILIES, dest="families")
    guided.add_argument("--seconds", type=float, default=60.0)
    guided.add_argument("--seed", type=int, default=0)
    guided.add_argument("--out", default=None)
    guided.set_defaults(handler=atheris_command)
    return parser


def atheris_command(args):
    import importlib.util
    if importlib.util.find_spec("atheris") is None:
        print("atheris is not installed (pip install atheris); use `run` instead", file=sys.stderr)
        return 2
    from .guided import run_atheris
    run_atheris(args.target, args.families, args.seconds, args.seed, args.out)
    return 0


def summary_command(args):
    import os

    from .campaign import summarize_corpus
    root = args.path or os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
    print("| target | defect kinds (saved examples) | examples |")
    print("|---|---|---|")
    for target, kinds, files in summarize_corpus(root):
        shown = ", ".join(f"{k} ({n})" for k, n in sorted(kinds.items()))
        print(f"| {target} | {shown or 'none'} | {', '.join(files[:4])} |")
    return 0


def add_caps(parser):
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds per case (default 10)")
    parser.add_argument("--memory-mb", type=float, default=2048, help="worker address-space cap")


def run_command(args):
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
    return 1 if tally.failing and args.target == "earclip_exact" else 0


def replay_command(args):
    import os

    from .campaign import replay
    if not os.path.exists(args.path):
        print(f"{args.path}: no such file or directory", file=sys.stderr)
        return 2
    results = replay(args.path, args.target, timeout=args.timeout, memory_mb=args.memory_mb)
    failed_ours = False
    for path, target, kinds in results:
        print(f"{'FAIL' if kinds else 'pass'} {target} {os.path.basename(path)}"
              + (f" ({', '.join(kinds)})" if kinds else ""))
        failed_ours |= bool(kinds) and target == "earclip_exact"
    print(f"{len(results)} cases, {sum(1 for r in results if r[2])} failing")
    return 1 if failed_ours else 0


def main(argv=None):
    """Run the fuzz command line; return the exit status.

    Examples
    --------
    >>> main(["replay", "/nonexistent"])
    2
    """
    args = build_parser().parse_args(argv)
    try:
        return args.handler(args)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
