"""The command line: ``earclip-exact COMMAND ...``; each command lives in its own module of ``cli``.

``main(argv) -> int`` so that tests call it directly. Exit codes: 0 success or valid, 1 a rejected
polygon or an invalid triangulation, 2 unusable input or usage, 3 an internal error (a bug: the
message asks for the input). No tracebacks for user errors.
"""
import argparse
import importlib
import sys

from ..errors import EarclipError, InternalError, InvalidPolygonError, TriangulationDefectError

COMMANDS = ("demo", "triangulate", "triangulate_many", "validate", "render", "compare", "fuzz")
DELEGATED = ("compare", "fuzz")  # commands with their own command line, handed their arguments
EXIT_CODES = """exit codes:
  0  success, or a valid triangulation
  1  a rejected polygon (not well formed, with an exact witness) or an invalid triangulation
  2  unusable input or usage: unreadable or malformed files, NaN, infinity, coordinates beyond
     the float64 range, unknown options
  3  an internal error: a bug, please report it with the input

Each command's --help lists its options and its own exit codes. '-' reads standard input."""


def build_parser():
    """The argument parser with one sub-parser per command module."""
    from .. import __version__
    parser = argparse.ArgumentParser(
        prog="earclip-exact", formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXIT_CODES,
        description="Exact polygon triangulation, validation and rendering.")
    parser.add_argument("--version", action="version", version=f"earclip-exact {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"earclip_exact.cli.{name}").add_parser(sub)
    return parser


def main(argv=None):
    """Run the CLI on `argv` (default: ``sys.argv[1:]``) and return the exit code."""
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv and argv[0] in DELEGATED:
        return importlib.import_module(f"earclip_exact.cli.{argv[0]}").run_delegated(argv[1:])
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as stop:  # argparse has printed the usage message
        return 0 if stop.code in (0, None) else 2
    if not getattr(args, "command", None):
        parser.print_help(sys.stderr)
        return 2
    try:
        return args.run(args)
    except InternalError as exc:  # a bug, never the input's fault; the message names the input
        print(f"earclip-exact {args.command}: {exc}", file=sys.stderr)
        return 3
    except (InvalidPolygonError, TriangulationDefectError) as exc:
        print(f"earclip-exact {args.command}: {exc}", file=sys.stderr)
        return 1
    except EarclipError as exc:  # InputError and the rest: unusable input
        print(f"earclip-exact {args.command}: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except AssertionError as exc:  # an internal check failed: a bug, never the input's fault
        print(f"earclip-exact {args.command}: internal error, please report it with the input: "
              f"{type(exc).__name__}: {exc}", file=sys.stderr)
        return 3


if __name__ == "__main__":
    sys.exit(main())
