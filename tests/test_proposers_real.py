"""Real backends: the embedded Gemma through litellm's custom provider, and litellm's openai/
provider against llama_cpp.server started on loopback by the test."""

import socket
import subprocess
import sys
import time
import urllib.request

import pytest

from prompted_explore.guidance.backends import LiteLLMBackend
from prompted_explore.guidance.contract import parse_answer
from prompted_explore.guidance.embedded import model_path
from prompted_explore.guidance.factory import build_proposer, load_proposer_config
from prompted_explore.guidance.prompt import PromptTemplate
from prompted_explore.guidance.proposers import LLMProposer


def _backend(**kw) -> LiteLLMBackend:
    """A backend with every value spelled (LiteLLMBackend has no defaults: conf/proposer/ gives them in runs)."""
    base = dict(api_base=None, api_key_env=None, temperature=0.0, max_tokens=64, timeout_s=30.0, num_retries=0,
                response_format=None, stop=None, endpoint="chat")
    return LiteLLMBackend(**{**base, **kw})


@pytest.fixture(scope="module")
def scenes(env):
    return {lv: env.reset(seed=3, options={"occlusion": lv})[1]["abstraction"] for lv in ("low", "high")}


@pytest.fixture(scope="module")
def embedded(tmp_path_factory):
    prop = build_proposer(load_proposer_config("embedded"), tmp_path_factory.mktemp("emb"))
    yield prop
    prop.close()


def test_embedded_end_to_end(embedded, scenes):
    low = embedded.propose(scenes["low"])
    assert low.valid, low.reason
    assert low.primitive.name == "grasp"
    high = embedded.propose(scenes["high"])
    assert high.valid, high.reason
    assert high.primitive.name == "push"  # boxed in: the model picks the clearing push
    assert high.tokens_in > 100 and high.tokens_out > 10 and high.cost_usd == 0.0


def test_embedded_answers_are_shared_through_a_project_cache(scenes, tmp_path):
    """Two runs of the same seed ask the same question: the second is served from the shared cache."""
    cfg, shared = load_proposer_config("embedded"), tmp_path / "shared.sqlite"
    first = build_proposer(cfg, tmp_path / "run_a", cache_path=shared)
    a = first.propose(scenes["high"])
    first.close()
    second = build_proposer(cfg, tmp_path / "run_b", cache_path=shared)
    b = second.propose(scenes["high"])
    second.close()
    assert not a.cache_hit and b.cache_hit and b.raw == a.raw and b.primitive == a.primitive
    assert second.calls == 0 and not (tmp_path / "run_b" / "proposal_cache.sqlite").exists()


def test_embedded_schema_constrained_decoding(scenes):
    from prompted_explore.guidance import embedded as emb

    emb.register(n_threads=2, n_ctx=2048, prompt_lookup=True, seed=0, pruned_vocab=True, key_constraint=False, prompt="compact_v1")
    be = _backend(model="embedded/gemma-3-270m", max_tokens=64, response_format="json_schema")
    prop = LLMProposer(be, PromptTemplate.load("compact_v1"))
    p = prop.propose(scenes["low"])
    assert p.primitive is not None, p.reason  # the grammar guarantees the contract's shape


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def llama_server(tmp_path_factory):
    port = _free_port()
    log = (tmp_path_factory.mktemp("server") / "server.log").open("w+")  # a pipe would fill up and block it
    proc = subprocess.Popen(
        [sys.executable, "-m", "llama_cpp.server", "--model", str(model_path()), "--host", "127.0.0.1",
         "--port", str(port), "--n_ctx", "2048", "--n_threads", "2", "--model_alias", "gemma"],
        stdout=log, stderr=subprocess.STDOUT,
    )
    url = f"http://127.0.0.1:{port}/v1"
    for _ in range(120):  # up to ~60 s for the server to come up
        if proc.poll() is not None:
            log.seek(0)
            pytest.fail(f"llama_cpp.server exited: {log.read()[-2000:]}")
        try:
            urllib.request.urlopen(url + "/models", timeout=1)
            break
        except OSError:
            time.sleep(0.5)
    else:
        proc.kill()
        pytest.fail("llama_cpp.server did not answer")
    yield url
    proc.terminate()
    proc.wait(timeout=10)
    log.close()


def test_openai_compatible_server_round_trip(llama_server, scenes, tmp_path):
    cfg = load_proposer_config("openai_compatible")
    cfg.update(model="openai/gemma", api_base=llama_server, response_format="json_schema", stop=None)
    prop = build_proposer(cfg, tmp_path)
    p = prop.propose(scenes["low"])
    assert p.primitive is not None, p.reason
    assert parse_answer(p.raw) == p.primitive
    assert p.tokens_in > 100
    prop.close()


def test_server_key_never_reaches_records_and_cache_hits(llama_server, scenes, tmp_path, monkeypatch):
    secret = "sk" + "-local-SECRET-abcdef0123456789"
    monkeypatch.setenv("LLM_API_KEY", secret)
    cfg = load_proposer_config("openai_compatible")
    cfg.update(model="openai/gemma", api_base=llama_server, api_key_env="LLM_API_KEY", max_calls=1)
    prop = build_proposer(cfg, tmp_path)
    first = prop.propose(scenes["low"])
    second = prop.propose(scenes["low"])  # identical request: served from the SQLite cache
    third = prop.propose(scenes["high"])  # a new request beyond the call budget
    prop.close()
    assert not first.cache_hit and second.cache_hit and second.raw == first.raw
    assert third.reason.startswith("budget")
    for path in tmp_path.rglob("*"):
        if path.is_file():
            assert secret.encode() not in path.read_bytes(), path


def test_unreachable_server_is_no_proposal(scenes, tmp_path):
    cfg = load_proposer_config("openai_compatible")
    cfg.update(model="openai/gemma", api_base=f"http://127.0.0.1:{_free_port()}/v1", num_retries=1, timeout_s=2)
    prop = build_proposer(cfg, tmp_path)
    p = prop.propose(scenes["low"])
    assert not p.valid and p.reason.startswith("backend:")
    assert prop.failures == 1


def test_embedded_model_keeps_to_its_share_of_the_cpus(monkeypatch):
    """Prompt evaluation (n_threads_batch) as well as generation: both capped when a sweep runs jobs in parallel."""
    from prompted_explore.guidance.embedded import CONCURRENT_JOBS_ENV, make_handler, thread_share

    monkeypatch.setenv(CONCURRENT_JOBS_ENV, "64")
    handler = make_handler(n_threads=2, n_ctx=2048, prompt_lookup=True, seed=0, pruned_vocab=True, key_constraint=False, prompt="compact_v1")
    llm = handler._model()
    assert thread_share(2) == 1
    assert llm.n_threads == 1 and llm.n_threads_batch == 1
    assert llm.context_params.n_threads == 1 and llm.context_params.n_threads_batch == 1
    llm.close()


def test_text_endpoint_for_a_base_model_is_as_usable_as_the_embedded_path(llama_server, embedded, env, tmp_path):
    """The packaged base model behind llama_cpp.server's /v1/completions (litellm text-completion-openai/):
    on the same seeded scenes its validity is within 10 points of the embedded path's — and usable."""
    scenes = [env.reset(seed=60 + i, options={"occlusion": lv})[1]["abstraction"]
              for lv in ("low", "medium", "high") for i in range(4)]
    cfg = load_proposer_config("openai_text")
    cfg.update(model="text-completion-openai/gemma", api_base=llama_server)
    prop = build_proposer(cfg, tmp_path)
    served = [prop.propose(s) for s in scenes]
    prop.close()
    local = [embedded.propose(s) for s in scenes]
    v_served = sum(p.valid for p in served) / len(scenes)
    v_local = sum(p.valid for p in local) / len(scenes)
    assert abs(v_served - v_local) <= 0.10, ([p.reason for p in served], [p.reason for p in local])
    assert v_served >= 0.5, [p.reason for p in served]  # usable answers, not only a returned call
    assert all(p.tokens_in > 100 and p.tokens_out > 5 for p in served if p.valid)



def test_the_guide_quality_benchmark_scores_a_model_behind_a_server(llama_server, tmp_path):
    """make eval-proposer against an OpenAI-compatible server (the packaged model behind llama_cpp.server on
    loopback): a user's model is scored through litellm on the fixed decision set, its cost counted."""
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location("eval_proposer", Path(__file__).resolve().parents[1] / "experiments" / "eval_proposer.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    cfg = {**mod.proposer_config("openai_text", llama_server), "model": "text-completion-openai/gemma"}
    summary, rows = mod.evaluate("openai_text", cfg, 2, 0, tmp_path, "decisions")
    assert summary["n"] == summary["calls"] == 6 and {r["scenes"] for r in rows} == {"decisions"}
    assert summary["tokens_in_mean"] > 100 and summary["latency_total_s"] > 0
    assert summary["valid_pct"] > 0  # answers that were executed and scored, not only returned calls
    assert 0 <= summary["progress_pct"] + summary["worse_pct"] <= summary["valid_pct"] + 1e-9
