"""The fuzz command line as a user meets it: findings in the current directory, clear errors."""
import json
import os
import subprocess
import sys
from pathlib import Path

from fuzz.campaign import SHIPPED_CORPUS
from fuzz.cli import main

ROOT = Path(__file__).resolve().parent.parent
FAN = ("def triangulate(rings):\n"
       "    n = len(rings[0])\n"
       "    return [[0, i, i + 1] for i in range(1, n - 1)]  # a fan: wrong on holes\n")


def shipped_files():
    return sorted(str(p) for p in Path(SHIPPED_CORPUS).rglob("*") if p.is_file())


def test_run_saves_findings_under_the_current_directory_and_replay_finds_them(tmp_path):
    (tmp_path / "my_tri.py").write_text(FAN)
    before = shipped_files()
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    done = subprocess.run([sys.executable, "-m", "fuzz", "run", "--target", "my_tri:triangulate",
                           "--family", "holes", "--seconds", "20", "--shrink-seconds", "2"],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    found = tmp_path / "fuzz-findings" / "my_tri_triangulate"
    cases = [p for p in found.glob("*.json") if not p.name.endswith(".meta.json")]
    assert cases, done.stdout  # a fan over a polygon with a hole covers the hole
    assert shipped_files() == before  # the shipped corpus is not written to
    assert "python -m fuzz replay fuzz-findings/my_tri_triangulate" in done.stdout
    again = subprocess.run([sys.executable, "-m", "fuzz", "replay", "fuzz-findings/my_tri_triangulate"],
                           cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert again.returncode == 0, again.stderr[-2000:]
    assert f"{len(cases)} cases, {len(cases)} failing" in again.stdout


def test_a_target_that_cannot_be_imported_shows_the_import_error(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["run", "--target", "typo_module_xyz:fn", "--seconds", "1"]) == 2
    err = capsys.readouterr().err
    assert "ModuleNotFoundError" in err and "typo_module_xyz" in err and "did not start" not in err
    (tmp_path / "my_tri.py").write_text(FAN)
    assert main(["run", "--target", "my_tri:no_such_function", "--seconds", "1"]) == 2
    assert "has no function 'no_such_function'" in capsys.readouterr().err
    (tmp_path / "broken.py").write_text("import no_such_dependency_xyz\ndef f(rings): pass\n")
    assert main(["run", "--target", "broken:f", "--seconds", "1"]) == 2
    assert "no_such_dependency_xyz" in capsys.readouterr().err
    assert not (tmp_path / "fuzz-findings").exists()


def test_usage_errors_are_exit_2_with_a_message(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["run", "--seconds", "-5"]) == 2
    assert "positive" in capsys.readouterr().err
    assert main(["run", "--seconds", "nan"]) == 2
    assert main(["run", "--target", "no_such_target"]) == 2
    assert "unknown target 'no_such_target'" in capsys.readouterr().err
    assert main(["summary", "/nonexistent"]) == 2
    assert "/nonexistent: not a directory" in capsys.readouterr().err
    (tmp_path / "plain_rings.json").write_text(json.dumps([[[0, 0], [1, 0], [0, 1]]]))
    assert main(["replay", "plain_rings.json"]) == 2
    assert "pass --target" in capsys.readouterr().err
    assert main(["replay", "plain_rings.json", "--target", "earclip_exact"]) == 0
    assert "1 cases, 0 failing" in capsys.readouterr().out
    (tmp_path / "not_json.json").write_text("{")
    assert main(["replay", "not_json.json", "--target", "earclip_exact"]) == 2
    assert "not_json.json: not a readable rings file" in capsys.readouterr().err
    assert main(["replay", "fuzz-findings/nothing_here"]) == 2
    assert "no such file or directory" in capsys.readouterr().err


def test_replay_and_summary_of_the_shipped_corpus_by_name(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)  # not the repository: the shipped corpus is found in the package
    assert main(["replay", "earclip_exact"]) == 0
    out = capsys.readouterr().out
    shipped = [p for p in Path(SHIPPED_CORPUS, "earclip_exact").glob("*.json")
               if not p.name.endswith(".meta.json")]
    assert f"{len(shipped)} cases, 0 failing" in out
    assert main(["summary"]) == 0
    assert "| earclip_exact |" in capsys.readouterr().out
