"""``earclip-exact compare FOLDER ...``: certify the installed peer triangulators on a folder.

The same as ``python -m earclip_exact.peers.compare``: the arguments are handed over as they are.
"""
HELP = "certify the installed peer triangulators on a folder of rings files"


def add_parser(subparsers):
    """Listed in the top-level help; ``main`` hands the arguments to ``run_delegated`` untouched."""
    return subparsers.add_parser("compare", help=HELP + " (see earclip-exact compare --help)",
                                 add_help=False)


def run_delegated(argv):
    from ..peers.compare import main
    return main(argv)
