"""Targets run in capped workers: a hang, a crash or a memory blow-up is recorded, not fatal."""
import json

import pytest

from earclip_exact import validate
from fuzz.cli import main
from fuzz.judge import judge
from fuzz.targets import Outcome, Target, available_targets

SQUARE_WITH_HOLE = [[(0, 0), (4, 0), (4, 4), (0, 4)], [(1, 1), (1, 2), (2, 2)]]


def test_a_hanging_target_is_timed_out_and_the_worker_restarted():
    with Target("selftest_hang", timeout=1) as target:
        first = target.run(SQUARE_WITH_HOLE)
        second = target.run(SQUARE_WITH_HOLE)
    assert first.timed_out and second.timed_out and not first.crashed
    assert target.restarts == 2
    assert judge(SQUARE_WITH_HOLE, first) == ["timeout"]


def test_a_crashing_target_is_recorded_and_the_next_case_runs():
    with Target("selftest_crash", timeout=30) as target:
        outcomes = [target.run(SQUARE_WITH_HOLE) for _ in range(2)]
    assert all(o.crashed and o.returncode != 0 for o in outcomes)
    assert judge(SQUARE_WITH_HOLE, outcomes[0]) == ["crash"]


def test_the_memory_cap_stops_a_runaway_target():
    with Target("selftest_memory", timeout=60, memory_mb=400) as target:
        outcome = target.run(SQUARE_WITH_HOLE)
    assert not outcome.timed_out
    assert outcome.crashed or outcome.error_type == "MemoryError"


def test_a_user_function_is_a_target():
    with Target("earclip_exact.api:triangulate") as target:
        outcome = target.run(SQUARE_WITH_HOLE)
    assert validate(SQUARE_WITH_HOLE, outcome.triangles, outcome.vertices).valid


@pytest.mark.parametrize("name", available_targets())
def test_every_installed_target_triangulates_a_square(name):
    square = [[(0, 0), (2, 0), (2, 2), (0, 2)]]
    with Target(name) as target:
        outcome = target.run(square)
    assert judge(square, outcome) == []


def test_judge_checks_a_rejection_witness_exactly():
    bowtie_holes = [[(0, 0), (4, 0), (4, 4), (0, 4)], [(1, 1), (2, 1), (2, 2)], [(1, 1), (2, 1), (2, 2)]]
    # inside both copies of the hole the winding number is 1 - 1 - 1 = -1
    right = Outcome("earclip_exact", error_type="InvalidPolygonError", witness=["5/3", "4/3"], winding=-1)
    wrong = Outcome("earclip_exact", error_type="InvalidPolygonError", witness=["3", "3"], winding=-1)
    assert judge(bowtie_holes, right, "ill_formed") == []
    assert judge(bowtie_holes, wrong, "ill_formed") == ["bad_witness"]
    assert judge(bowtie_holes, Outcome("earclip_exact", triangles=[]), "ill_formed") == ["accepted_ill_formed"]


def test_run_saves_shrunk_failures_and_replay_reproduces_them(tmp_path, capsys):
    out = tmp_path / "wrong"
    assert main(["run", "--target", "selftest_wrong", "--family", "simple", "--family", "holes",
                 "--seconds", "3", "--shrink-seconds", "2", "--out", str(out)]) == 0
    cases = sorted(p for p in out.glob("*.json") if not p.name.endswith(".meta.json"))
    assert cases
    for case in cases:
        meta = json.loads(case.with_name(case.stem + ".meta.json").read_text())
        assert meta["target"] == "selftest_wrong" and meta["family"] in ("simple", "holes")
        rings = json.loads(case.read_text())
        # one fixed triangle over vertices 0, 1, 2 cannot tile a box polygon: the validator says why
        assert set(meta["kinds"]) & {"gap", "excess", "clockwise_triangle", "zero_area_triangle", "overlap"}
        assert len(rings) <= 2
    capsys.readouterr()
    assert main(["replay", str(out)]) == 0  # failing peers' cases do not fail the replay
    assert "FAIL selftest_wrong" in capsys.readouterr().out
    assert main(["replay", str(out), "--target", "earclip_exact"]) == 0
    capsys.readouterr()
    assert main(["summary", str(tmp_path)]) == 0
    assert "| wrong |" in capsys.readouterr().out


def test_atheris_mode_runs_when_installed(tmp_path):
    pytest.importorskip("atheris")
    import subprocess
    import sys
    done = subprocess.run([sys.executable, "-m", "fuzz", "atheris", "--family", "simple", "--seconds", "2",
                           "--out", str(tmp_path)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "DONE" in done.stderr and not list(tmp_path.glob("*.json"))
