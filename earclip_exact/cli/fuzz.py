"""``earclip-exact fuzz run|replay|summary ...``: the fuzzing harness, ``python -m fuzz``.

The harness is its own package (``fuzz`` imports ``earclip_exact``, not the other way round), so
it runs as ``python -m fuzz`` in a child process with the arguments as they are.
"""
HELP = "fuzz a triangulator against the exact validator (python -m fuzz; see earclip-exact fuzz --help)"


def add_parser(subparsers):
    """Listed in the top-level help; ``main`` hands the arguments to ``run_delegated`` untouched."""
    return subparsers.add_parser("fuzz", help=HELP, add_help=False)


def run_delegated(argv):
    import subprocess
    import sys
    return subprocess.call([sys.executable, "-m", "fuzz"] + list(argv))
