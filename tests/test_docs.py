"""The README and the pictures under docs/ say what the code does today."""
import importlib.util
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_the_committed_fill_rule_pictures_equal_a_fresh_run():
    spec = importlib.util.spec_from_file_location("fillrules_make", ROOT / "docs" / "fillrules" / "make.py")
    make = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(make)  # defines the pictures; writes nothing unless run as a script
    fresh = make.pictures()
    assert sorted(fresh) == sorted(p.name for p in (ROOT / "docs" / "fillrules").glob("*.svg"))
    for name, text in fresh.items():
        committed = (ROOT / "docs" / "fillrules" / name).read_text(encoding="utf-8")
        assert committed == text, f"docs/fillrules/{name} is stale: run python docs/fillrules/make.py"
    assert make.pictures() == fresh  # and a second run draws the same


def test_every_corpus_case_the_readme_names_is_shipped():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    names = set(re.findall(r"`([a-z_A-Z]+-[a-z_]+-[0-9a-f]{8})`", readme))
    assert len(names) >= 10
    shipped = {p.stem for p in (ROOT / "fuzz" / "corpus").glob("*/*.json")}
    assert names <= shipped, sorted(names - shipped)
