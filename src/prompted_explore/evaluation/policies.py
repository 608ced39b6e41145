"""Policies the evaluator can run: a trained SB3 model, the geometric heuristic, or uniform random."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np

from prompted_explore.envs.primitive_schema import ACTION_DIM, primitive_to_action
from prompted_explore.guidance.heuristic import heuristic_primitive

Policy = Callable[[np.ndarray, dict], np.ndarray]


def random_policy(seed: int) -> Policy:
    rng = np.random.default_rng(seed)
    return lambda obs, info: rng.uniform(-1.0, 1.0, ACTION_DIM).astype(np.float32)


def heuristic_policy(encode: Callable = primitive_to_action) -> Policy:
    """The geometric push-then-grasp rule; ``encode`` writes its primitive in the env's action frame
    (pass ``env.encode_primitive`` for an env whose frame is not the world's)."""

    def act(obs: np.ndarray, info: dict) -> np.ndarray:
        prim = heuristic_primitive(info["abstraction"])
        if prim is None:
            return np.zeros(ACTION_DIM, dtype=np.float32)
        return encode(prim, None)

    return act


def sb3_policy(path: str | Path) -> Policy:
    """A saved stable-baselines3 model (SAC or PPO zip), run deterministically."""
    from stable_baselines3 import PPO, SAC

    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"no model at {path}")
    errors = []
    for cls in (SAC, PPO):
        try:
            model = cls.load(path, device="cpu")
            break
        except Exception as err:  # noqa: BLE001 - try the next algorithm, report all if none loads
            errors.append(f"{cls.__name__}: {err}")
    else:
        raise ValueError(f"{path} is not a loadable SAC/PPO model: {'; '.join(errors)}")
    return lambda obs, info: model.predict(obs, deterministic=True)[0]


def make_policy(spec: str, seed: int = 0, encode: Callable = primitive_to_action) -> Policy:
    """``random``, ``heuristic`` or a path to an SB3 ``.zip``."""
    if spec == "random":
        return random_policy(seed)
    if spec == "heuristic":
        return heuristic_policy(encode)
    return sb3_policy(spec)
