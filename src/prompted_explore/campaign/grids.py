"""The grids of the studies, read from the sweep files that ``python -m prompted_explore.train -m sweep=...``
runs (conf/sweep/), so a grid is written once: ``method_seeds`` (Table I: methods x seeds) and
``t_guide_seeds`` (the guidance window: T_guide x seeds). ``reproduce`` plans its runs from them."""

from __future__ import annotations

from omegaconf import OmegaConf

from prompted_explore.core.project import CONF

# the guides of the window study: the LLM, and its heuristic candidates without it (the attribution control)
WINDOW_GUIDES = ("heuristic_sac_shaping", "llm_sac_shaping")


def sweep_params(name: str) -> dict[str, list[str]]:
    """conf/sweep/<name>.yaml's ``hydra.sweeper.params``, each a list of the values Hydra sweeps."""
    path = CONF / "sweep" / f"{name}.yaml"
    params = OmegaConf.select(OmegaConf.load(path), "hydra.sweeper.params")
    if not params:
        raise ValueError(f"{path}: no hydra.sweeper.params")
    return {str(k): [v.strip() for v in str(val).split(",")] for k, val in params.items()}


def budget_t_guide(budget: str) -> int:
    """The budget's default guidance window (conf/budget/<budget>.yaml ``t_guide``)."""
    return int(OmegaConf.load(CONF / "budget" / f"{budget}.yaml").t_guide)


def table_methods() -> list[str]:
    return sweep_params("method_seeds")["+experiment"]


def paper_seeds() -> list[int]:
    """Table I's seeds; the window study's are the same (checked by a test)."""
    return [int(s) for s in sweep_params("method_seeds")["seed"]]


def window_t_guides(budget: str) -> list[int]:
    """The window study's T_guide values other than 0 (the unguided run) and the budget's default (the
    guided runs every part shares)."""
    default = budget_t_guide(budget)
    return [t for t in (int(v) for v in sweep_params("t_guide_seeds")["guidance.t_guide"]) if t not in (0, default)]


def guide_quality_grid() -> dict:
    """The guide-quality study (conf/sweep/guide_quality.yaml, issue 46): its guide, seeds, qualities q and the
    overrides every run of it shares (the held-out evaluation set); its unguided pairs run on the same seeds."""
    params = sweep_params("guide_quality")
    fixed = {k: v[0] for k, v in params.items() if k not in ("+experiment", "seed", "proposer.q")}
    if any(len(params[k]) != 1 for k in fixed):
        raise ValueError("conf/sweep/guide_quality.yaml: only experiment, seed and proposer.q may take several values")
    return {"guide": params["+experiment"][0], "seeds": [int(s) for s in params["seed"]],
            "q": [str(q) for q in params["proposer.q"]], "fixed": tuple(f"{k}={v}" for k, v in fixed.items())}
