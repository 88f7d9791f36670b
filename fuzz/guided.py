"""Coverage-guided fuzzing with atheris (optional): ``python -m fuzz atheris --target NAME``.

libFuzzer (through atheris) mutates byte strings; hypothesis turns each into a case of the chosen
families (``fuzz_one_input``), so every input is still a well-formed polygon built from small
integers. Coverage is only seen in this process, so the target runs in-process here (no worker,
no caps): use it for earclip_exact or a ``module:function`` you trust not to crash the process.
Failures are reduced (holes, then vertices) and written under ``fuzz-findings/TARGET`` as in ``run``.
"""
import sys
import time

from .adapters import resolve
from .campaign import default_out_dir, reduce_case, save_case
from .judge import judge, primary_kind
from .targets import Outcome
from .worker import error_answer


class InProcessTarget:
    """A target called directly in this process, with the ``Target.run`` interface."""

    def __init__(self, name):
        self.name = name
        self.function = resolve(name)

    def run(self, rings):
        start = time.perf_counter()
        try:
            answer = self.function([[tuple(p) for p in ring] for ring in rings])
        except Exception as exc:
            answer = error_answer(exc)
        fields = {k: answer.get(k) for k in ("triangles", "vertices", "error", "error_type", "witness", "winding")}
        return Outcome(self.name, coordinates=bool(answer.get("coordinates")),
                       seconds=time.perf_counter() - start, **fields)


def run_atheris(target_name, families=None, seconds=60, seed=0, out_dir=None, per_kind=3):
    """Run libFuzzer over hypothesis-built cases for ``seconds``; exits the process at the end."""
    import importlib

    import atheris
    from hypothesis import HealthCheck, given, settings
    packages = ["earclip_exact", "predicates"] + ([target_name.split(":")[0].split(".")[0]] if ":" in target_name else [])
    with atheris.instrument_imports(include=packages):  # coverage of the code under test only
        for module in ("earclip_exact.api", "earclip_exact.validator") + tuple(
                [target_name.split(":")[0]] if ":" in target_name else []):
            importlib.import_module(module)

    from .strategies import cases, check_families
    families = check_families(families)
    out_dir = out_dir or default_out_dir(target_name)
    target = InProcessTarget(target_name)
    saved = {}

    @settings(deadline=None, database=None, suppress_health_check=list(HealthCheck))
    @given(cases(families))
    def one_case(case):
        family, rings = case
        outcome = target.run(rings)
        kinds = judge(rings, outcome, family)
        if kinds and saved.get(primary_kind(kinds), 0) < per_kind:
            rings, kinds, message = reduce_case(target, family, rings, kinds, outcome.error,
                                                time.monotonic() + 30)
            path = save_case(out_dir, target_name, family, rings, kinds, seed, message)
            saved[primary_kind(kinds)] = saved.get(primary_kind(kinds), 0) + 1
            print(f"\nsaved {path}", file=sys.stderr)

    atheris.Setup([sys.argv[0], f"-max_total_time={int(seconds)}", f"-seed={seed}", "-rss_limit_mb=4096",
                   "-max_len=4096", "-len_control=20"],
                  one_case.hypothesis.fuzz_one_input)
    atheris.Fuzz()
