"""The training app: ``python -m prompted_explore.train [group=option ...] [experiment=NAME]``.

Composes env / shaping / guidance / proposer / algo / gate / budget / logger / paths (``conf/train.yaml``),
then runs the phases the config and the checkpoint decide (``run.phases.plan``: guided SAC, and for the
gate method the PPO gate after it), evaluates on the unshaped task reward with the LLM off
(``run.finish``), and records everything in MLflow.
"""

from __future__ import annotations

import json
import logging
import sys
import traceback
from pathlib import Path

import hydra
import numpy as np
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig

from prompted_explore.core.config_domains import check_domains
from prompted_explore.core.run_identity import check_method
from prompted_explore.guidance.proposer_conf import proposer_conf
from prompted_explore.run.config_schema import register
from prompted_explore.run.context import open_run
from prompted_explore.run.finish import finish
from prompted_explore.run.phases import plan
from prompted_explore.tracking.sweep import report_failed_job

register()


def check_consistency(cfg: DictConfig) -> None:
    """Cross-group rules a schema cannot express; fail before any work is done."""
    check_domains(cfg)  # numeric settings in their domains (guidance.t_guide=-5 is refused, not run unguided)
    check_method(cfg)
    proposer_conf(cfg.proposer)  # unknown or mistyped proposer keys fail here, naming the key
    if cfg.budget.eval_scene_files and not (cfg.paths.eval_scenes and Path(cfg.paths.eval_scenes).is_dir()):
        raise ValueError(f"budget.eval_scene_files needs the scene folder paths.eval_scenes ({cfg.paths.eval_scenes!r} "
                         "is not a directory; experiments/make_scenes.py writes one)")
    if cfg.gate.enabled and cfg.algo.get("ppo") is None:
        raise ValueError("gate=ppo needs algo=ppo_gate (the gate's PPO hyperparameters); experiment=llm_sac_ppo_gate sets both")
    if not cfg.gate.enabled and cfg.algo.get("ppo") is not None:
        raise ValueError("algo=ppo_gate trains a PPO gate: use it with gate=ppo")


def train(cfg: DictConfig) -> dict:
    """One run: its phases in order, each handed the previous one's result, then the final evaluation."""
    check_consistency(cfg)
    with open_run(cfg) as ctx:
        result = None
        for phase in plan(ctx):
            result = phase.run(ctx, result)
        summary = finish(ctx, result)
    print(json.dumps(summary))
    if summary.get("proposals"):
        n, seconds = summary["proposals"], summary["proposal_s"]
        print(f"proposer:    {n:,} calls, {seconds:,.0f} s in the proposer ({seconds / n:.2f} s a call)", file=sys.stderr)
    print(ctx.recorder.where_to_look(cfg.logger.tracking_uri), file=sys.stderr)  # where a newcomer looks next
    return summary


@hydra.main(version_base="1.3", config_path="../../conf", config_name="train")
def main(cfg: DictConfig) -> float:
    np.seterr(all="ignore")
    try:
        return float(train(cfg)["success_rate"])
    except Exception as err:
        # In a sweep a failing job is recorded (its MLflow run ends FAILED, the traceback is logged, the sweep's
        # callback is told) and the other jobs go on; the sweep then exits non-zero naming it. A single run fails loudly.
        if HydraConfig.get().mode != RunMode.MULTIRUN:
            raise
        logging.getLogger(__name__).error("job %s failed:\n%s", cfg.run_name, traceback.format_exc())
        report_failed_job(cfg, err)
        return float("nan")


if __name__ == "__main__":
    main()
