"""Behaviour is kept across refactors of the run orchestration: short runs of every shape a run can
take reproduce, metric for metric, the fingerprints committed for this CPU's numeric domain in
``tests/fingerprints/`` (``tests/run_fingerprint.py`` says how they were made and how to regenerate them)."""

import json

import pytest

from run_fingerprint import DIR, SHAPES, committed_file, run_all


def committed_fingerprints() -> dict:
    """This numeric domain's committed fingerprints; a domain without them is skipped, saying so (its bits were
    never recorded: there is nothing to compare with)."""
    path = committed_file()
    if not path.exists():
        pytest.skip(f"no fingerprints committed for this CPU's numeric domain {path.stem!r} (committed: "
                    f"{sorted(p.stem for p in DIR.glob('*.json'))}); make them here with "
                    "`python tests/run_fingerprint.py --write` and check them on a second CPU of the domain")
    return json.loads(path.read_text())


def test_every_run_shape_reproduces_its_committed_fingerprint(tmp_path):
    want = committed_fingerprints()
    assert sorted(want) == sorted(SHAPES)
    got = json.loads(json.dumps(run_all(tmp_path)))  # the same JSON round trip as the committed file
    for shape in SHAPES:
        assert sorted(got[shape]["metrics"]) == sorted(want[shape]["metrics"]), shape
        for key, history in want[shape]["metrics"].items():
            assert got[shape]["metrics"][key] == history, (shape, key)
        for key in ("success_rate", "avg_steps", "action_sources"):
            assert got[shape][key] == want[shape][key], (shape, key)
