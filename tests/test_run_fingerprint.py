"""Behaviour is kept across refactors of the run orchestration: short runs of every shape a run can
take reproduce, metric for metric, the fingerprints committed in ``tests/fingerprints.json``
(``tests/run_fingerprint.py`` says how they were made and how to regenerate them)."""

import json

from run_fingerprint import FILE, SHAPES, run_all


def test_every_run_shape_reproduces_its_committed_fingerprint(tmp_path):
    want = json.loads(FILE.read_text())
    assert sorted(want) == sorted(SHAPES)
    got = json.loads(json.dumps(run_all(tmp_path)))  # the same JSON round trip as the committed file
    for shape in SHAPES:
        assert sorted(got[shape]["metrics"]) == sorted(want[shape]["metrics"]), shape
        for key, history in want[shape]["metrics"].items():
            assert got[shape]["metrics"][key] == history, (shape, key)
        for key in ("success_rate", "avg_steps", "action_sources"):
            assert got[shape][key] == want[shape][key], (shape, key)
