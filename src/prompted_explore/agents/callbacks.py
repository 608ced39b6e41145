"""Training callback: progress bar, rolling training success, guidance counters, periodic
deterministic evaluation and time-to-success — all handed to the run's metric log (the run recorder's,
which batches them into MLflow at checkpoints) under the fixed metric names the analysis reads."""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from prompted_explore.evaluation.evaluator import evaluate_policy, metrics_from_summary
from prompted_explore.tracking.sb3_writer import MetricLog


@dataclass(frozen=True)
class Monitoring:
    """What the callback watches and how often (the ``budget`` and ``logger`` groups' keys): deterministic
    evaluations every ``eval_every`` env steps of ``eval_episodes`` episodes from ``seed`` — and every
    ``eval_early_every`` steps up to ``eval_early_until``, where time-to-success is decided when a method
    learns within a few thousand steps —, the success ``thresholds`` whose first crossing is logged as
    time_to_success, training counters every ``log_every`` steps, a progress bar over ``total_steps``."""

    eval_every: int
    eval_episodes: int
    thresholds: tuple[float, ...]
    seed: int
    eval_seed_offset: int  # the evaluation set's first seed (conf/eval_set/)
    total_steps: int
    log_every: int
    progress: bool
    eval_early_every: int
    eval_early_until: int

    def evaluates_at(self, n: int) -> bool:
        """Whether env step ``n`` (> 0) ends with a periodic evaluation."""
        if n <= 0:
            return False
        early = self.eval_early_every > 0 and n <= self.eval_early_until and n % self.eval_early_every == 0
        return early or (self.eval_every > 0 and n % self.eval_every == 0)


class TrainingCallback(BaseCallback):
    def __init__(self, eval_env, monitoring: Monitoring, log: MetricLog, make_policy=None, step_offset: int = 0,
                 reached: dict | None = None) -> None:
        super().__init__()
        m = monitoring
        self.log = log  # (metrics, env step) -> None: the run recorder's
        self.make_policy = make_policy  # () -> policy(obs, info); default: the model, deterministic
        self.step_offset = step_offset  # env steps already spent by an earlier phase (the gate's low level)
        self.eval_env = eval_env
        self.monitoring = m
        self.eval_episodes = m.eval_episodes
        self.thresholds = sorted(float(t) for t in m.thresholds)
        self.reached: dict[float, int] = reached if reached is not None else {}
        self.seed = m.seed
        self.eval_seed_offset = m.eval_seed_offset
        self.total_steps = m.total_steps
        self.log_every = m.log_every
        self.progress = m.progress
        self.recent = deque(maxlen=50)
        self.history: list[dict] = []
        self._bar = None
        self._t0 = 0.0
        self._last_log = (0, 0.0)

    def _on_training_start(self) -> None:
        self._t0 = time.perf_counter()
        self._last_log = (self.num_timesteps, self._t0)
        if self.progress:
            from tqdm import tqdm

            self._bar = tqdm(total=self.total_steps, initial=self.env_steps, unit="step", dynamic_ncols=True)

    def _policy(self):
        if self.make_policy is not None:
            return self.make_policy()
        model = self.model
        return lambda obs, info: model.predict(obs, deterministic=True)[0]

    @property
    def env_steps(self) -> int:
        return self.step_offset + self.num_timesteps

    def evaluate(self, episodes: int) -> dict:
        summary, _ = evaluate_policy(self._policy(), self.eval_env, episodes, self.seed, self.eval_seed_offset)
        metrics = metrics_from_summary(summary)
        for thr in self.thresholds:
            if thr not in self.reached and metrics["eval/success_rate"] >= thr:
                self.reached[thr] = self.env_steps
                metrics[f"time_to_success/{thr:g}"] = self.env_steps
        return metrics

    def _on_step(self) -> bool:
        for info, done in zip(self.locals["infos"], self.locals["dones"]):
            if done:
                self.recent.append(1.0 if info.get("success") else 0.0)
        n = self.env_steps
        if n % self.log_every == 0:
            now = time.perf_counter()
            steps, t = self._last_log
            src = getattr(self.model, "action_sources", None)
            if src is None:  # the gate: its env wrapper counts where low-level parameters came from
                src = self.training_env.get_attr("sources")[0] if self.training_env is not None else {}
            metrics = {
                "train/epsilon": float(getattr(self.model, "last_epsilon", 0.0)),
                "train/llm_actions": float(src.get("llm", 0)),
                "train/policy_actions": float(src.get("policy", 0)),
                "perf/steps_per_s": (n - steps) / max(now - t, 1e-9),
            }
            mixer = getattr(self.model, "mixer", None)
            if mixer is not None:  # proposals asked for but not executable (outage, bad JSON, invalid)
                metrics["train/llm_fallbacks"] = float(mixer.counts.get("fallback", 0))
                if (rate := mixer.valid_rate()) is not None:
                    metrics["train/proposals_valid_rate"] = float(rate)
                if asked := mixer.counts.get("asked", 0):  # the guide's wall-clock cost so far (not a result)
                    metrics["perf/proposal_s"] = float(mixer.proposal_seconds)
                    metrics["perf/proposal_s_per_call"] = float(mixer.proposal_seconds) / asked
            if self.recent:
                metrics["train/success_rate"] = float(np.mean(self.recent))
            self.log(metrics, n)
            self._last_log = (n, now)
            if self._bar is not None:
                self._bar.set_postfix(sps=f"{metrics['perf/steps_per_s']:.1f}", eps=f"{metrics['train/epsilon']:.2f}",
                                      succ=f"{metrics.get('train/success_rate', 0):.2f}")
        if self._bar is not None:
            self._bar.update(1)
        if self.monitoring.evaluates_at(n):
            metrics = self.evaluate(self.eval_episodes)
            self.log(metrics, n)
            self.history.append({"step": n, **metrics})
        return True

    def state(self) -> dict:
        return {"reached": {str(k): v for k, v in self.reached.items()}, "history": self.history, "recent": list(self.recent)}

    def load_state(self, state: dict) -> None:
        self.reached.update({float(k): v for k, v in state["reached"].items()})
        self.history[:] = state["history"]
        self.recent.extend(state["recent"])

    def _on_training_end(self) -> None:
        if self._bar is not None:
            self._bar.close()
