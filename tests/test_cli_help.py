"""The command line explains itself: --version, every command and exit code in the help."""
import io
import json
import subprocess
import sys
from pathlib import Path

import pytest

import earclip_exact
from earclip_exact.cli import main
from earclip_exact.cli.main import COMMANDS
from earclip_exact.peers import compare

ROOT = Path(__file__).resolve().parent.parent
OWN_COMMANDS = [c.replace("_", "-") for c in COMMANDS if c not in ("compare", "fuzz")]  # module -> command


def test_version(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"earclip-exact {earclip_exact.__version__}"


def test_the_top_level_help_lists_every_command_and_the_exit_codes(capsys):
    assert main(["--help"]) == 0
    out = capsys.readouterr().out
    for command in ("demo", "triangulate", "validate", "render", "compare", "fuzz"):
        assert f"\n    {command} " in out or f"\n    {command}\n" in out, command
    for code in ("0  success", "1  a rejected polygon", "2  unusable input", "3  an internal error"):
        assert code in out


@pytest.mark.parametrize("command", OWN_COMMANDS)
def test_every_command_help_lists_exit_codes_and_explains_every_argument(command, capsys):
    assert main([command, "--help"]) == 0
    out = capsys.readouterr().out
    assert "exit codes:" in out and "  0  " in out and "  2  " in out
    parser = main.__globals__["build_parser"]()
    sub = parser._subparsers._group_actions[0].choices[command]
    for action in sub._actions:
        assert action.help, f"{command}: {action.dest} has no help"


def test_delegated_commands_get_their_own_help(capsys):
    assert main(["compare", "--help"]) == 0
    out = capsys.readouterr().out
    assert "exit codes: 0 the table was printed" in out and "--peer" in out
    done = subprocess.run([sys.executable, "-m", "earclip_exact", "fuzz", "--help"],
                          env={"PYTHONPATH": str(ROOT)}, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and "replay" in done.stdout and "exit codes: 0 done" in done.stdout


def test_help_and_version_in_a_real_process():
    run = [sys.executable, "-m", "earclip_exact"]
    done = subprocess.run(run + ["--version"], env={"PYTHONPATH": str(ROOT)}, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0 and done.stdout.startswith("earclip-exact ")
    done = subprocess.run(run + ["validate", "--help"], env={"PYTHONPATH": str(ROOT)},
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and "1  invalid" in done.stdout


def test_compare_says_when_no_peer_is_installed(tmp_path, capsys, monkeypatch):
    (tmp_path / "square.json").write_text(json.dumps([[[0, 0], [1, 0], [1, 1], [0, 1]]]))
    monkeypatch.setattr(compare, "installed_peers", lambda: [])
    assert main(["compare", str(tmp_path)]) == 2
    assert "no peer installed" in capsys.readouterr().err
    assert main(["compare", str(tmp_path / "nothing")]) == 2
    (tmp_path / "empty").mkdir()
    assert main(["compare", str(tmp_path / "empty")]) == 2
    assert "no rings .json files" in capsys.readouterr().err


def test_compare_says_when_no_peer_is_installed_in_a_real_process(tmp_path):
    (tmp_path / "square.json").write_text(json.dumps([[[0, 0], [1, 0], [1, 1], [0, 1]]]))
    block = "; ".join(f"sys.modules[{m!r}] = None" for m in compare.MODULES.values())
    code = (f"import sys; {block}\n"
            "from earclip_exact.peers.compare import main\n"
            "sys.exit(main(sys.argv[1:]))\n")
    done = subprocess.run([sys.executable, "-c", code, str(tmp_path)], env={"PYTHONPATH": str(ROOT)},
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 2, done.stderr
    assert "no peer installed" in done.stderr and "earclip-exact[peers]" in done.stderr


def test_compare_progress_lines():
    stream = io.StringIO()
    progress = compare.Progress(stream, every=0.0)
    progress.update("mapbox_earcut", 1, 3, 0.0)
    progress.update("mapbox_earcut", 3, 3, 0.0, force=True)
    lines = stream.getvalue().splitlines()
    assert [line.split(",")[0] for line in lines] == ["compare: mapbox_earcut: 1/3 fixtures",
                                                      "compare: mapbox_earcut: 3/3 fixtures"]


def test_compare_shows_progress_with_a_real_peer(tmp_path, capsys):
    if not compare.installed_peers():
        pytest.skip("no peer installed")
    peer = compare.installed_peers()[0]
    for name in ("dude.json", "building.json"):
        (tmp_path / name).write_text((ROOT / "tests" / "data" / "earcut" / name).read_text())
    assert main(["compare", str(tmp_path), "--peer", peer]) == 0
    captured = capsys.readouterr()
    assert f"compare: {peer}: 2/2 fixtures" in captured.err and f"| {peer} | 2 |" in captured.out


HELPERS = ("common.py", "glyphs.py")  # modules the benchmarks import, not scripts
BENCHMARKS = sorted(p.name for p in (ROOT / "benchmarks").glob("*.py") if p.name not in HELPERS)


@pytest.mark.parametrize("script", BENCHMARKS)
def test_every_benchmark_prints_help_and_does_nothing_else(script):
    data = ROOT / "tests" / "data" / "validator"
    before = {p.name: p.read_bytes() for p in data.glob("*.json")}
    done = subprocess.run([sys.executable, str(ROOT / "benchmarks" / script), "--help"],
                          env={"PYTHONPATH": str(ROOT)}, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and done.stdout.startswith("usage:"), (done.stdout[:300], done.stderr[-500:])
    assert {p.name: p.read_bytes() for p in data.glob("*.json")} == before
