"""The command line ``earclip-exact COMMAND``: ``main`` (in ``main``) and one module a command
(``demo``, ``triangulate``, ``validate``, ``render``), each with ``add_parser(sub)``.

May import anything in ``earclip_exact`` through its public modules; nothing imports the CLI.
"""
from .main import main

__all__ = ["main"]
