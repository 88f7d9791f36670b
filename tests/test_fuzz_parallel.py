"""``python -m fuzz run --workers N``: shards of one campaign in local processes, one corpus.

The target drops a triangle, so every case with two or more triangles has a gap that the exact
validator finds; the shards' shrunk cases land in the corpus and replay as failing.
"""
import json
import os
from pathlib import Path

from fuzz.campaign import replay
from fuzz.cli import main
from fuzz.parallel import run_parallel, shard_seed

TESTS = str(Path(__file__).parent)
TARGET = "fuzz_broken_target:drop_last"


def test_shards_share_one_corpus(tmp_path, monkeypatch):
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([TESTS, os.environ.get("PYTHONPATH", "")]))
    tally = run_parallel(TARGET, ["simple"], seconds=4, seed=3, out_dir=str(tmp_path), workers=2,
                         per_kind=1, shrink_seconds=3, timeout=20, progress=None)
    assert tally.cases > 0 and tally.failing > 0 and "gap" in tally.by_kind
    assert sum(tally.by_kind.values()) == tally.failing
    assert tally.by_family["simple"][0] == tally.cases
    assert tally.saved and all(os.path.dirname(p) == str(tmp_path) for p in tally.saved)
    for path in tally.saved:
        meta = json.loads(Path(path[:-len(".json")] + ".meta.json").read_text())
        assert meta["seed"] in (shard_seed(3, 0), shard_seed(3, 1))
        assert os.path.relpath(path) in meta["reproduce"]
    replayed = replay(str(tmp_path), timeout=20)
    assert replayed and all("gap" in kinds for _, _, kinds in replayed)


def test_cli_workers(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([TESTS, os.environ.get("PYTHONPATH", "")]))
    code = main(["run", "--target", TARGET, "--family", "simple", "--seconds", "3", "--workers", "2",
                 "--out", str(tmp_path), "--shrink-seconds", "2", "--timeout", "20"])
    assert code == 0  # failures of a user target are findings, not an error of the harness
    out = capsys.readouterr().out
    assert "failing" in out and "gap" in out
    assert main(["run", "--workers", "0", "--seconds", "1"]) == 2
