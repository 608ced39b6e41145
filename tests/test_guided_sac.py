"""GuidedSAC's update is SB3's SAC update, bit for bit (it only skips gradients SB3 throws away)."""

import gymnasium as gym
import numpy as np
import pytest
import torch as th
from stable_baselines3 import SAC
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.utils import set_random_seed

from prompted_explore.agents.guided_sac import GuidedSAC, polyak_update_


def _filled(cls, seed: int = 3):
    env = gym.make("Pendulum-v1")
    model = cls("MlpPolicy", env, seed=seed, learning_starts=0, batch_size=64, policy_kwargs={"net_arch": [32, 32]})
    model.set_logger(Logger(folder=None, output_formats=[]))
    gen = np.random.default_rng(seed)
    for _ in range(300):
        obs = gen.normal(size=(1, 3)).astype(np.float32)
        act = gen.uniform(-1, 1, size=(1, 1)).astype(np.float32)
        model.replay_buffer.add(obs, gen.normal(size=(1, 3)).astype(np.float32), act,
                                gen.normal(size=1).astype(np.float32), np.array([gen.random() < 0.1]), [{}])
    return model


def _state(model) -> dict[str, th.Tensor]:
    out = {f"policy.{k}": v.clone() for k, v in model.policy.state_dict().items()}
    out["log_ent_coef"] = model.log_ent_coef.detach().clone()
    for name, opt in (("actor", model.actor.optimizer), ("critic", model.critic.optimizer)):
        for i, st in enumerate(opt.state.values()):
            for k, v in st.items():
                out[f"{name}.opt{i}.{k}"] = th.as_tensor(v).clone()
    return out


def test_train_is_bit_identical_to_sb3():
    ours, ref = _filled(GuidedSAC), _filled(SAC)
    start = _state(ours)
    assert all(th.equal(v, _state(ref)[k]) for k, v in start.items())
    for round_ in range(3):  # SB3 samples batches and actions from the global generators: same seed for both
        set_random_seed(round_)
        ours.train(gradient_steps=2, batch_size=64)
        set_random_seed(round_)
        ref.train(gradient_steps=2, batch_size=64)
    a, b = _state(ours), _state(ref)
    assert a.keys() == b.keys() and len(a) > 10
    assert all(th.equal(a[k], b[k]) for k in a), [k for k in a if not th.equal(a[k], b[k])]
    assert any(not th.equal(a[k], start[k]) for k in start)  # the updates did change the networks
    assert all(p.requires_grad for p in ours.critic.parameters())  # critic unfrozen again
    assert ours._n_updates == ref._n_updates == 6


def test_polyak_update_matches_the_two_op_rule():
    gen = th.Generator().manual_seed(0)
    params = [th.randn(4, 3, generator=gen), th.randn(5, generator=gen)]
    targets = [th.randn(4, 3, generator=gen), th.randn(5, generator=gen)]
    expected = [t * (1 - 0.005) + 0.005 * q for q, t in zip(params, targets)]
    polyak_update_(params, targets, 0.005)
    assert all(th.allclose(t, e, atol=0, rtol=1e-6) for t, e in zip(targets, expected))
    with pytest.raises(ValueError, match="target parameters"):
        polyak_update_(params, targets[:1], 0.005)


def test_frozen_restores_trainability_after_an_error():
    from prompted_explore.agents.guided_sac import frozen

    params = [th.zeros(2, requires_grad=True), th.zeros(3, requires_grad=True)]
    with pytest.raises(RuntimeError, match="boom"), frozen(params):
        assert not any(p.requires_grad for p in params)
        raise RuntimeError("boom")
    assert all(p.requires_grad for p in params)
