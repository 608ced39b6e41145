"""A small synthetic MLflow store shaped like real training runs (params, tags, final metrics and
the periodic eval/success_rate history), for the analysis tests and the notebook test."""

from __future__ import annotations

# method -> seed -> (t_guide, final success, final avg steps, eval history [(step, success)])
RUNS = {
    "llm_sac_shaping": {
        0: (500, 0.9, 2.5, [(500, 0.2), (1000, 0.7), (1500, 0.9)]),
        1: (500, 0.8, 3.0, [(500, 0.4), (1000, 0.6), (1500, 0.8)]),
        2: (500, 1.0, 2.0, [(500, 0.3), (1000, 0.8), (1500, 1.0)]),
    },
    "sac_shaping": {
        0: (0, 0.6, 3.5, [(500, 0.0), (1000, 0.3), (1500, 0.6)]),
        1: (0, 0.7, 3.0, [(500, 0.1), (1000, 0.5), (1500, 0.7)]),
    },
    "heuristic_sac_shaping": {0: (500, 0.75, 2.8, [(500, 0.5), (1000, 0.75), (1500, 0.75)])},
}
# the guidance-window sweep: llm_sac_shaping at another window
WINDOW = {0: (1000, 0.5, 3.2, [(500, 0.1), (1000, 0.3), (1500, 0.5)]),
          1: (1000, 0.9, 2.9, [(500, 0.2), (1000, 0.7), (1500, 0.9)])}


def build(uri: str) -> None:
    from mlflow.tracking import MlflowClient

    client = MlflowClient(tracking_uri=uri)
    exp = client.create_experiment("prompted-explore")

    def add(method, seed, t_guide, succ, steps, history):
        run = client.create_run(exp, tags={"method": method, "seed": str(seed)})
        rid = run.info.run_id
        client.log_param(rid, "guidance.t_guide", str(t_guide))
        client.log_param(rid, "guidance.name", "off" if t_guide == 0 else "window")
        client.log_param(rid, "budget.name", "quick")
        client.log_param(rid, "budget.t_guide", "500")
        if t_guide:
            client.log_param(rid, "proposer.model", "embedded/gemma-3-270m")
        for step, value in history:
            client.log_metric(rid, "eval/success_rate", value, step=step)
        client.log_metric(rid, "final/success_rate", succ, step=1500)
        client.log_metric(rid, "final/avg_steps", steps, step=1500)
        client.log_metric(rid, "final/success_rate/high", succ - 0.1, step=1500)
        client.log_metric(rid, "final/llm_actions", 100.0 if t_guide else 0.0, step=1500)
        client.set_terminated(rid)

    for method, seeds in RUNS.items():
        for seed, row in seeds.items():
            add(method, seed, *row)
    for seed, row in WINDOW.items():
        add("llm_sac_shaping", seed, *row)
    failed = client.create_run(exp, tags={"method": "sac_shaping", "seed": "9"})
    client.log_metric(failed.info.run_id, "final/success_rate", 0.0)
    client.set_terminated(failed.info.run_id, status="FAILED")  # failed runs never enter the analysis
    parent = client.create_run(exp, tags={"sweep": "true"})
    client.set_terminated(parent.info.run_id)
