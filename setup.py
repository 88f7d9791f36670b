"""Build of the compiled parts: setuptools Extensions in C++17, no other build dependency.

Environment switches (for development and CI, not for users):
  EARCLIP_SANITIZE=1  build with AddressSanitizer and UndefinedBehaviorSanitizer (and debug
                      assertions); run Python with the ASan runtime preloaded (see .ci/run).
  EARCLIP_DEBUG=1     keep assertions (no -DNDEBUG) and build without optimisation.
"""
import os
import sys
from pathlib import Path

from setuptools import Extension, setup

# -ffp-contract=off: a fused multiply-add would break the exact error terms of Two_Product.
COMPILE = ["-std=c++17", "-ffp-contract=off", "-fno-fast-math", "-fvisibility=hidden", "-pthread"]
LINK = ["-pthread"]
if os.environ.get("EARCLIP_SANITIZE") == "1":
    COMPILE += ["-O1", "-g", "-fno-omit-frame-pointer", "-fsanitize=address,undefined",
                "-fno-sanitize-recover=undefined", "-UNDEBUG"]
    LINK += ["-fsanitize=address,undefined"]
elif os.environ.get("EARCLIP_DEBUG") == "1":
    COMPILE += ["-O0", "-g", "-UNDEBUG"]
else:
    COMPILE += ["-O2", "-DNDEBUG"]
if sys.platform == "win32":  # MSVC spells these differently; strict IEEE is its default
    COMPILE = ["/std:c++17", "/O2", "/fp:strict"]
    LINK = []


def extension(name, sources, depends=()):
    return Extension(name, sources=sources, depends=list(depends), language="c++",
                     include_dirs=["predicates/csrc"], extra_compile_args=COMPILE,
                     extra_link_args=LINK)


EXTENSIONS = [
    extension("predicates._cpredicates", ["predicates/csrc/_cpredicates.cpp"],
              ["predicates/csrc/shewchuk.hpp"]),
    extension("earclip_exact.triangulator._core", ["earclip_exact/triangulator/csrc/_core.cpp"],
              ["predicates/csrc/shewchuk.hpp"]
              + sorted(str(p) for p in Path("earclip_exact/triangulator/csrc").glob("*.hpp"))),
    extension("earclip_exact.validator._vcore", ["earclip_exact/validator/csrc/_vcore.cpp"],
              ["predicates/csrc/shewchuk.hpp", "earclip_exact/validator/csrc/certify.hpp"]),
]

setup(ext_modules=EXTENSIONS)
