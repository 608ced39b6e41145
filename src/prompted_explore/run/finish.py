"""The end of a run: the final evaluation (deterministic, LLM off, unshaped task reward, the seeded
scenes plus the shipped scene files), its ``final/*`` metrics, and the run's artifacts in MLflow."""

from __future__ import annotations

import csv
from pathlib import Path

from prompted_explore.core.run_files import EPISODE_GIF, EVAL_HISTORY, FINAL_EVAL, MODEL, PROPOSAL_REASONS, PROPOSALS
from prompted_explore.envs.rendering import record_episode
from prompted_explore.envs.scene import load_scene_dir
from prompted_explore.evaluation.evaluator import evaluate_policy, metrics_from_summary
from prompted_explore.run.builders import build_env
from prompted_explore.run.context import RunContext
from prompted_explore.run.phases import PhaseResult
from prompted_explore.run.seeds import RunSeeds


def final_metrics(ctx: RunContext, result: PhaseResult, summary: dict, episodes: int) -> dict:
    """final/* (and the guide's wall time, perf/proposal_s): eval/* and train/* at the last step come from the
    periodic callbacks."""
    final = {f"final/{k.split('/', 1)[1]}": v for k, v in metrics_from_summary(summary).items()}
    final["final/llm_actions"] = float(result.sources.get("llm", 0))
    mixer = ctx.mixer
    if mixer is not None and mixer.reasons:  # every answer of the run by reason (proposers.reason_kind)
        final.update({f"final/proposals/{k}": float(v) for k, v in sorted(mixer.reasons.items())})
        final["final/proposals_valid_rate"] = float(mixer.valid_rate())
        final["perf/proposal_s"] = float(mixer.proposal_seconds)  # wall clock: perf/, never compared as a result
    final["final/episodes"] = float(episodes)
    return final


def log_artifacts(ctx: RunContext, result: PhaseResult, rows: list[dict]) -> None:
    rec = ctx.recorder
    with rec.path(FINAL_EVAL).open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=sorted({k for r in rows for k in r}))
        w.writeheader()
        w.writerows(rows)
    rec.write_json(EVAL_HISTORY, result.history)
    if ctx.mixer is not None and ctx.mixer.reasons:
        rec.write_json(PROPOSAL_REASONS, dict(sorted(ctx.mixer.reasons.items())))
    for name in (PROPOSAL_REASONS, FINAL_EVAL, EVAL_HISTORY, MODEL):
        if rec.path(name).exists():
            rec.log_artifact(name)
    if ctx.proposer is not None:
        ctx.proposer.close()
        if rec.path(PROPOSALS).exists():
            rec.log_artifact(PROPOSALS)
    if ctx.cfg.logger.gif:
        record_gif(ctx, result)
        rec.log_artifact(EPISODE_GIF)


def record_gif(ctx: RunContext, result: PhaseResult) -> Path:
    """One high-occlusion episode of the final policy, rendered in the policy's own action frame and
    observation scaling."""
    env = build_env(ctx.cfg, training=False, render_mode="rgb_array")
    path = ctx.recorder.path(EPISODE_GIF)
    record_episode(env, result.policy, path, seed=RunSeeds.of(ctx.cfg.seed).gif, options={"occlusion": "high"})
    env.close()
    return path


def finish(ctx: RunContext, result: PhaseResult) -> dict:
    """Evaluate the final policy, write final/* once (even if a kill came after it), log the artifacts."""
    cfg = ctx.cfg
    scenes = load_scene_dir(Path(cfg.paths.eval_scenes)) if cfg.budget.eval_scene_files else []
    summary, rows = evaluate_policy(result.policy, ctx.eval_env, cfg.budget.final_eval_episodes, RunSeeds.of(cfg.seed).evaluation,
                                    cfg.eval_set.seed_offset, scenes)
    final = final_metrics(ctx, result, summary, len(rows))
    ctx.recorder.write_missing([(k, v, ctx.total_steps) for k, v in final.items()])
    log_artifacts(ctx, result, rows)
    out = {"run_id": ctx.run_id, "success_rate": summary["all"]["success_rate"],
           "avg_steps": summary["all"]["avg_steps"], "action_sources": result.sources}
    if ctx.mixer is not None and ctx.mixer.reasons:  # what the guide cost this run (make train's closing lines)
        out.update(proposals=int(sum(ctx.mixer.reasons.values())), proposal_s=round(ctx.mixer.proposal_seconds, 1))
    return out
