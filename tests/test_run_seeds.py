"""run.seeds: the offsets every committed run used, spelled once."""

from prompted_explore.run.seeds import RunSeeds


def test_the_streams_keep_the_offsets_the_committed_runs_used():
    s = RunSeeds.of(3)
    assert (s.learner, s.proposer, s.mixer, s.evaluation, s.gif) == (3, 3, 20, 3, 3)
    assert len({s.learner, s.mixer}) == 2  # the coin never shares the learner's stream
