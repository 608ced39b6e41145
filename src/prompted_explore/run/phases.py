"""A run as a sequence of named phases, decided once at its start (``plan``).

    plain SAC (every method without the gate)      [TrainSac]
    the gate method                                 [TrainSac, TrainGate]
    the gate, its SAC phase shared by a donor run   [ForkedSac, TrainGate]
    the gate, resumed after its SAC phase           [FinishedSac, TrainGate]
    the gate over a given low level                 [GivenLowLevel, TrainGate]

Each phase is ``run(ctx, prev) -> PhaseResult``. A low-level phase of the gate method ends at the
phase boundary with a ``RunState`` (``RunState.boundary``), which it checkpoints when it made it here;
``TrainGate`` starts from whatever state it is handed — a boundary or a checkpoint inside the gate phase —
without looking at how it came about.
"""

from __future__ import annotations

import shutil
from collections.abc import Callable
from dataclasses import dataclass, field

from stable_baselines3 import PPO, SAC
from stable_baselines3.common.monitor import Monitor

from prompted_explore.agents.callbacks import TrainingCallback
from prompted_explore.agents.checkpoint import CheckpointCallback, continue_from, restore_model
from prompted_explore.agents.guided_sac import GuidedSAC
from prompted_explore.agents.low_level_snapshot import MODEL, PROPOSALS, SnapshotCallback, donor_metrics
from prompted_explore.agents.ppo_gate import GateEnv, GatePolicy
from prompted_explore.agents.run_state import GATE, RunState
from prompted_explore.agents.run_state import SAC as SAC_PHASE
from prompted_explore.core.run_files import LOW_LEVEL
from prompted_explore.core.run_files import MODEL as RUN_MODEL
from prompted_explore.run.builders import (
    attach_metric_log,
    build_env,
    build_gate,
    build_gate_env,
    build_model,
    gate_config,
    load_low_level,
    set_torch_threads,
)
from prompted_explore.run.context import RunContext


@dataclass
class PhaseResult:
    """What a phase leaves: its model, the evaluation policy, the method's env steps so far, where the
    executed actions came from, the periodic evaluations, and (gate method) the run state it ends in."""

    model: object
    policy: Callable
    steps: int
    sources: dict = field(default_factory=dict)
    history: list = field(default_factory=list)
    state: RunState | None = None


def deterministic(model) -> Callable:
    return lambda obs, info: model.predict(obs, deterministic=True)[0]


class TrainSac:
    """Guided SAC for ``steps`` env steps, from scratch or from the run's SAC-phase checkpoint. As the
    gate method's first phase it ends at the boundary; otherwise it may leave the snapshot a gate run
    of the same seed forks from."""

    def __init__(self, steps: int, boundary: bool) -> None:
        self.steps, self.boundary = steps, boundary

    def run(self, ctx: RunContext, prev: PhaseResult | None) -> PhaseResult:
        cfg, state = ctx.cfg, ctx.resumed
        env = build_env(cfg, training=True)
        ctx.closing.append(env)
        rec = ctx.recorder
        cb = TrainingCallback(ctx.eval_env, ctx.monitoring(), rec.log, reached=ctx.reached)
        if state is not None:
            model = restore_model(ctx.ckpt_dir, GuidedSAC, env)
            model.mixer = ctx.mixer
            continue_from(state, ctx.mixer, cb)
            attach_metric_log(model, rec.log)
        else:
            model = build_model(cfg, env, ctx.mixer, rec.log)
        done = state.num_timesteps if state is not None else 0
        model.learn(total_timesteps=self.steps - done, callback=self._callbacks(ctx, cb, done),
                    reset_num_timesteps=state is None)
        model.save(rec.path(LOW_LEVEL if self.boundary else RUN_MODEL))
        result = PhaseResult(model, deterministic(model), self.steps, dict(model.action_sources), list(cb.history))
        metrics = rec.take()
        if self.boundary:
            result.state = RunState.boundary(ctx.run_id, self.steps, ctx.reached, result.history, result.sources,
                                             ctx.mixer_state())
            ctx.write_boundary(result.state, metrics)
        else:
            rec.write(metrics)
        return result

    def _callbacks(self, ctx: RunContext, cb: TrainingCallback, done: int) -> list:
        every = ctx.cfg.budget.checkpoint_every
        callbacks = [cb]
        if every > 0:
            callbacks.append(CheckpointCallback(ctx.recorder.checkpoint, every, lambda n: RunState(
                ctx.run_id, SAC_PHASE, n, n, cb.state(), ctx.mixer_state())))
        snap_dir, fork = ctx.snapshot_dir(), ctx.gate_boundary
        if snap_dir is not None and not self.boundary and done < fork < self.steps:
            # this run's first `fork` steps are the gate method's SAC phase: leave them to share
            callbacks.append(SnapshotCallback(snap_dir, fork, ctx.run_id, cb, ctx.mixer, ctx.recorder.path(PROPOSALS)))
        return callbacks


class ForkedSac:
    """The gate method's SAC phase taken from a finished donor's snapshot: its low level and proposal
    records, its metrics up to the boundary (copied into this run), its boundary state as this run's."""

    def __init__(self, snapshot: RunState) -> None:
        self.snapshot = snapshot

    def run(self, ctx: RunContext, prev: PhaseResult | None) -> PhaseResult:
        snap_dir, donor, rec = ctx.snapshot_dir(), self.snapshot.run_id, ctx.recorder
        shutil.copyfile(snap_dir / MODEL, rec.path(LOW_LEVEL))
        if (snap_dir / PROPOSALS).exists():
            shutil.copyfile(snap_dir / PROPOSALS, rec.path(PROPOSALS))
        rec.set_tags({"low_level_forked_from": donor})
        state = self.snapshot.with_run(ctx.run_id)
        ctx.write_boundary(state, donor_metrics(rec.client, donor, state.low_steps))
        return _low_level_at(ctx, state)


class FinishedSac:
    """A gate run resumed after its SAC phase: the low level and the phase's counts are on disk."""

    def run(self, ctx: RunContext, prev: PhaseResult | None) -> PhaseResult:
        return _low_level_at(ctx, ctx.resumed)


def _low_level_at(ctx: RunContext, state: RunState) -> PhaseResult:
    set_torch_threads(ctx.cfg)
    low_level = SAC.load(ctx.recorder.path(LOW_LEVEL), device="cpu")
    return PhaseResult(low_level, deterministic(low_level), state.low_steps, dict(state.sac_sources),
                       list(state.sac_history), state)


class GivenLowLevel:
    """``gate.low_level``: a trained SAC low level (path or runs:/ URI); the gate gets the whole budget."""

    def run(self, ctx: RunContext, prev: PhaseResult | None) -> PhaseResult:
        low_level = load_low_level(ctx.cfg.gate.low_level, ctx.cfg.logger.tracking_uri)
        state = ctx.resumed or RunState(ctx.run_id, GATE, mixer=ctx.mixer_state())
        return PhaseResult(low_level, deterministic(low_level), 0, {}, [], state)


class TrainGate:
    """PPO over the low level for the rest of the budget, from the run state it is handed (the phase
    boundary, or a checkpoint inside the gate phase). Checkpointed like the SAC phase: PPO model,
    dual variable, counters, RNG."""

    def run(self, ctx: RunContext, prev: PhaseResult) -> PhaseResult:
        cfg, state, offset, low_level = ctx.cfg, prev.state, prev.steps, prev.model
        gate_cfg = gate_config(cfg)
        env = build_gate_env(cfg, low_level, gate_cfg, ctx.mixer)
        ctx.closing.append(env)
        env.t = offset  # the guidance window counts env steps of the whole method
        gate, prior = None, gate_cfg.mode_prior
        rec = ctx.recorder
        cb = TrainingCallback(ctx.eval_env, ctx.monitoring(), rec.log, make_policy=lambda: GatePolicy(gate, low_level, prior),
                              step_offset=offset, reached=ctx.reached)
        if state.phase_timesteps > 0:
            gate = restore_model(ctx.ckpt_dir, PPO, Monitor(env))
        continue_from(state, ctx.mixer, cb)
        if state.gate_env is not None:
            env.load_state(state.gate_env)
        if gate is None:
            gate = build_gate(cfg, env)
        attach_metric_log(gate, rec.log, step_offset=offset)
        done = state.phase_timesteps
        gate.learn(total_timesteps=ctx.total_steps - offset - done, callback=self._callbacks(ctx, cb, env, prev),
                   reset_num_timesteps=done == 0)
        rec.commit()
        gate.save(rec.path(RUN_MODEL))
        if rec.path(LOW_LEVEL).exists():
            rec.log_artifact(LOW_LEVEL)
        sources = dict(prev.sources)
        for k, v in env.sources.items():
            sources[k] = sources.get(k, 0) + v
        return PhaseResult(gate, GatePolicy(gate, low_level, prior), ctx.total_steps, sources, prev.history + cb.history)

    @staticmethod
    def _callbacks(ctx: RunContext, cb: TrainingCallback, env: GateEnv, prev: PhaseResult) -> list:
        every, offset = ctx.cfg.budget.checkpoint_every, prev.steps
        if every <= 0:
            return [cb]
        return [cb, CheckpointCallback(ctx.recorder.checkpoint, every, lambda n: RunState(
            ctx.run_id, GATE, offset + n, n, cb.state(), ctx.mixer_state(), low_steps=offset,
            sac_sources=dict(prev.sources), sac_history=list(prev.history), gate_env=env.state()), step_offset=offset)]



def plan(ctx: RunContext) -> list:
    """The run's phases, from its config and the checkpoint it continues (if any) — decided here, once."""
    cfg, state = ctx.cfg, ctx.resumed
    if not cfg.gate.enabled:
        return [TrainSac(ctx.total_steps, boundary=False)]
    if cfg.gate.low_level:
        return [GivenLowLevel(), TrainGate()]
    if state is not None and state.phase == GATE:
        return [FinishedSac(), TrainGate()]
    snapshot = ctx.donor_snapshot() if state is None else None
    if snapshot is not None:
        return [ForkedSac(snapshot), TrainGate()]
    return [TrainSac(ctx.gate_boundary, boundary=True), TrainGate()]
