import numpy as np
import pytest

from prompted_explore.envs.primitive_schema import Primitive, action_to_primitive
from prompted_explore.guidance.mixer import EpsilonGreedyMixer
from prompted_explore.guidance.proposers import Proposal
from prompted_explore.guidance.schedule import EpsilonSchedule


def schedule(t_guide: int, eps0: float, kind: str, decay_to: float = 0.01, steps: int = 4) -> EpsilonSchedule:
    """Test numbers for the exponential and step shapes (the project's live in conf/guidance/window.yaml)."""
    return EpsilonSchedule(t_guide, eps0, kind, decay_to, steps)


@pytest.mark.parametrize("kind", ["linear", "exponential", "step", "constant"])
def test_schedules_start_at_eps0_and_reach_zero_at_t_guide(kind):
    s = schedule(t_guide=1000, eps0=0.8, kind=kind)
    assert s(0) == pytest.approx(0.8)
    values = [s(t) for t in range(0, 1200, 10)]
    assert all(a >= b for a, b in zip(values, values[1:]))  # never increases
    assert s(999) > 0.0 and s(1000) == 0.0 and s(10**6) == 0.0


def test_linear_is_the_default_and_halfway_is_half():
    s = schedule(t_guide=5000, eps0=1.0, kind="linear")
    assert s.schedule == "linear" and s(2500) == pytest.approx(0.5)


def test_zero_window_never_guides():
    assert schedule(t_guide=0, eps0=1.0, kind="linear")(0) == 0.0


@pytest.mark.parametrize("kw", [{"t_guide": -1}, {"t_guide": 10, "eps0": 1.5}, {"t_guide": 10, "kind": "cosine"}])
def test_bad_schedule_is_rejected(kw):
    with pytest.raises(ValueError):
        schedule(**{"eps0": 1.0, "kind": "linear", **kw})


class CountingProposer:  # a test double: the product's proposers are tested elsewhere
    def __init__(self, valid=True):
        self.calls = 0
        self.valid = valid

    def propose(self, abstraction):
        self.calls += 1
        prim = Primitive("grasp", {"x": 0.65, "y": 0.0, "z": 0.025, "yaw": 0.1})
        return Proposal(prim if self.valid else None, self.valid, "ok" if self.valid else "contract: x", "stub")


def test_mixer_uses_valid_proposals_and_never_calls_after_t_guide():
    prop = CountingProposer()
    mixer = EpsilonGreedyMixer(prop, schedule(t_guide=200, eps0=1.0, kind="linear"), seed=1)
    policy = np.full(9, -0.5, dtype=np.float32)
    sources = [mixer.act(t, {}, policy).source for t in range(400)]
    assert sources[0] == "llm"
    assert all(s == "policy" for s in sources[200:])
    assert prop.calls == mixer.counts["asked"] == sources.count("llm")
    assert 60 < prop.calls < 140  # linear: about half of the window
    d = mixer.act(5, {}, policy)
    if d.source == "llm":
        assert action_to_primitive(d.action).name == "grasp"
        assert np.allclose(d.action[5:9], policy[5:9])  # the unused head is the policy's


def test_invalid_proposals_fall_back_to_the_policy():
    prop = CountingProposer(valid=False)
    mixer = EpsilonGreedyMixer(prop, schedule(t_guide=100, eps0=1.0, kind="constant"), seed=0)
    policy = np.zeros(9, dtype=np.float32)
    d = mixer.act(3, {}, policy)
    assert d.source == "policy" and d.asked and np.array_equal(d.action, policy)
    assert mixer.counts["fallback"] == 1


def test_mixer_coin_is_seeded_and_restorable():
    a = EpsilonGreedyMixer(CountingProposer(), schedule(t_guide=100, eps0=1.0, kind="linear"), seed=7)
    b = EpsilonGreedyMixer(CountingProposer(), schedule(t_guide=100, eps0=1.0, kind="linear"), seed=7)
    pol = np.zeros(9, dtype=np.float32)
    sa = [a.act(t, {}, pol).source for t in range(50)]
    state = a.state()
    rest_a = [a.act(t, {}, pol).source for t in range(50, 100)]
    sb = [b.act(t, {}, pol).source for t in range(50)]
    assert sa == sb
    c = EpsilonGreedyMixer(CountingProposer(), schedule(t_guide=100, eps0=1.0, kind="linear"), seed=0)
    c.load_state(state)
    assert [c.act(t, {}, pol).source for t in range(50, 100)] == rest_a


class ScriptedProposer:  # a test double: answers with the given reasons in turn
    def __init__(self, reasons):
        self.reasons = list(reasons)

    def propose(self, abstraction):
        reason = self.reasons.pop(0)
        prim = Primitive("grasp", {"x": 0.65, "y": 0.0, "z": 0.025, "yaw": 0.1})
        return Proposal(prim if reason == "ok" else None, reason == "ok", reason, "stub")


def test_mixer_counts_every_answer_by_reason_and_checkpoints_the_counts():
    said = ["ok", "contract: field 'z': Field required", "ok", "validator/clearance: push starts within 0.005 m of block 4",
            "contract: empty answer", "backend: timeout"]
    mixer = EpsilonGreedyMixer(ScriptedProposer(said), schedule(t_guide=100, eps0=1.0, kind="constant"), seed=0)
    assert mixer.valid_rate() is None
    for t in range(len(said)):
        mixer.act(t, {}, np.zeros(9, dtype=np.float32))
    assert dict(mixer.reasons) == {"ok": 2, "contract/field_z": 1, "validator/clearance": 1, "contract/empty": 1,
                                   "backend": 1}
    assert mixer.valid_rate() == pytest.approx(2 / 6)
    assert mixer.counts["fallback"] == 4
    restored = EpsilonGreedyMixer(ScriptedProposer([]), schedule(t_guide=100, eps0=1.0, kind="linear"), seed=1)
    restored.load_state(mixer.state())
    assert restored.reasons == mixer.reasons
    old = {k: v for k, v in mixer.state().items() if k != "reasons"}  # a checkpoint from before the count
    restored.load_state(old)
    assert restored.reasons == {} and restored.valid_rate() is None


@pytest.mark.parametrize("reason, kind", [
    ("ok", "ok"), ("contract: field 'x': Field required", "contract/field_x"), ("contract: empty answer", "contract/empty"),
    ("contract: 'u' must be the integer 0 or 1, got 2", "contract/u"), ("contract: no JSON object with a 'u' key", "contract/no_json"),
    ("contract: non-finite parameter(s) x", "contract/non_finite"), ("contract: something new", "contract/other"),
    ("validator/height: grasp height 0.010", "validator/height"), ("budget: 11 calls over the cap", "budget"),
    ("backend: connection refused", "backend"), ("", "none"), ("weird", "other"),
])
def test_reason_kinds(reason, kind):
    from prompted_explore.guidance.proposers import reason_kind

    assert reason_kind(reason) == kind


def test_mixer_times_the_proposer_and_checkpoints_the_total(monkeypatch):
    from prompted_explore.guidance import mixer as mixer_mod

    clock = iter(np.arange(0.0, 100.0, 0.25))  # each perf_counter call advances 0.25 s: one call costs 0.25 s
    monkeypatch.setattr(mixer_mod.time, "perf_counter", lambda: float(next(clock)))
    m = EpsilonGreedyMixer(CountingProposer(), schedule(t_guide=100, eps0=1.0, kind="constant"), seed=0)
    for t in range(8):
        m.act(t, {}, np.zeros(9))
    assert m.counts["asked"] == 8 and m.proposal_seconds == pytest.approx(8 * 0.25)
    restored = EpsilonGreedyMixer(CountingProposer(), schedule(t_guide=100, eps0=1.0, kind="linear"), seed=1)
    restored.load_state(m.state())
    assert restored.proposal_seconds == pytest.approx(2.0)
    legacy = {k: v for k, v in m.state().items() if k != "proposal_seconds"}  # a checkpoint from before the timer
    restored.load_state(legacy)
    assert restored.proposal_seconds == 0.0
