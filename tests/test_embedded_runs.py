"""A run guided by the embedded LLM gives the same proposals and evaluation metrics whatever the
proposal cache holds: a cache hit skips a model call, so the calls after it reuse another KV prefix
(``lookup_decoding.LookupGenerator._reuse``); on a build whose rounding depended on batching that
changed answers (Table I's LLM rows moved by up to 5 points between a warm and a cold cache)."""

import json
import sqlite3

import mlflow
from omegaconf import open_dict

from prompted_explore.core.cpu_share import thread_share
from prompted_explore.train import train
from run_fingerprint import _cfg, fingerprint

LLM_TINY = ["experiment=llm_sac_shaping", "guidance.t_guide=60"]  # the embedded default proposer


def _run(tmp, name, cache):
    cfg = _cfg(LLM_TINY, tmp, name)
    with open_dict(cfg):
        cfg.paths.proposal_cache = str(cache)
    result = train(cfg)
    records = [json.loads(line) for line in (tmp / name / "proposals.jsonl").read_text().splitlines()]
    client = mlflow.tracking.MlflowClient(tracking_uri=f"sqlite:///{tmp}/mlflow.db")
    # the threads the model got are on the run (a lone run here: its configured count, capped at the CPUs)
    assert client.get_run(result["run_id"]).data.tags["embedded_threads"] == str(thread_share(cfg.proposer.embedded.n_threads))
    return fingerprint(client, result), records


def _answers(records):
    return [(r["prompt_hash"], r["raw"], r["valid"]) for r in records]


def test_cold_and_half_warm_cache_give_the_same_run(tmp_path):
    cold_cache = tmp_path / "cold.sqlite"
    cold, cold_records = _run(tmp_path, "cold", cold_cache)
    assert len(cold_records) >= 20 and sum(r["valid"] for r in cold_records) > 0
    # half warm: every other stored answer kept, so the calls between the hits see another history
    warm_cache = tmp_path / "warm.sqlite"
    with sqlite3.connect(cold_cache) as src, sqlite3.connect(warm_cache) as dst:
        src.backup(dst)  # (the WAL's pages too: a plain copy of the file can miss them)
    with sqlite3.connect(warm_cache) as db:
        keys = [k for (k,) in db.execute("SELECT key FROM proposals ORDER BY created")]
        db.executemany("DELETE FROM proposals WHERE key = ?", [(k,) for k in keys[1::2]])
    warm, warm_records = _run(tmp_path, "warm", warm_cache)
    hits = [r.get("cache_hit") for r in warm_records]
    assert any(hits) and not all(hits), "the second run must mix cache hits and model calls"
    assert _answers(warm_records) == _answers(cold_records)
    assert warm == cold
