"""LLMProposer through litellm with ``mock_response`` (no network): parsing, failures, budgets,
cache, records, secrets. The same paths run against real backends in test_proposers_real.py."""

import json

import pytest

from prompted_explore.guidance.backends import LiteLLMBackend, MissingAPIKeyError, import_litellm
from prompted_explore.guidance.cache import ProposalCache
from prompted_explore.guidance.factory import build_proposer, load_proposer_config
from prompted_explore.guidance.prompt import PromptTemplate
from prompted_explore.guidance.proposers import HeuristicProposer, LLMProposer, RandomProposer

SECRET = "sk" + "-test-DO-NOT-LOG-0123456789abcdef"
GOOD = '{"u":1,"x":0.65,"y":0.02,"z":0.025,"yaw":0.3}'


def _backend(**kw) -> LiteLLMBackend:
    """A backend with every value spelled (LiteLLMBackend has no defaults: conf/proposer/ gives them in runs)."""
    base = dict(api_base=None, api_key_env=None, temperature=0.0, max_tokens=64, timeout_s=30.0, num_retries=0,
                response_format=None, stop=None, endpoint="chat")
    return LiteLLMBackend(**{**base, **kw})


@pytest.fixture()
def key(monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", SECRET)


@pytest.fixture(scope="module")
def abstraction(env):
    return env.reset(seed=0, options={"occlusion": "low"})[1]["abstraction"]


def _proposer(tmp_path, mock, **kw):
    be = _backend(model="gpt-4o-mini", num_retries=0, timeout_s=5, extra={"mock_response": mock})
    return LLMProposer(be, PromptTemplate.load("full_v1"), log_path=tmp_path / "p.jsonl", **kw)


def test_missing_key_is_a_clear_startup_error(monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    with pytest.raises(MissingAPIKeyError, match="OPENAI_API_KEY"):
        build_proposer(load_proposer_config("gpt4o_mini"))


def test_valid_answer_becomes_a_validated_proposal(tmp_path, key, abstraction):
    prop = _proposer(tmp_path, f"Here you go:\n```json\n{GOOD}\n```")
    p = prop.propose(abstraction)
    assert p.valid and p.reason == "ok" and p.primitive.name == "grasp"
    assert p.tokens_in > 0 and p.cost_usd > 0  # litellm's price table knows gpt-4o-mini


@pytest.mark.parametrize(
    "mock, reason",
    [
        ("I would grasp the red block.", "contract"),
        ('{"u":1,"x":0.65,"y":0.02,"z":0.025}', "contract"),
        ('{"u":1,"x":1.5,"y":0.02,"z":0.025,"yaw":0.3}', "validator/workspace"),
    ],
)
def test_bad_answers_are_no_proposal(tmp_path, key, abstraction, mock, reason):
    p = _proposer(tmp_path, mock).propose(abstraction)
    assert not p.valid and p.reason.startswith(reason)


@pytest.mark.parametrize("exc", ["RateLimitError", "Timeout", "APIConnectionError"])
def test_outages_degrade_to_no_proposal(tmp_path, key, abstraction, exc):
    lt = import_litellm()
    err = getattr(lt, exc)(message="simulated", llm_provider="openai", model="gpt-4o-mini")
    prop = _proposer(tmp_path, err)
    p = prop.propose(abstraction)
    assert not p.valid and p.reason.startswith("backend:") and exc in p.reason
    assert prop.failures == 1


def test_call_budget_stops_and_warns_once(tmp_path, key, abstraction, caplog, env):
    prop = _proposer(tmp_path, GOOD, max_calls=2)
    scenes = [env.reset(seed=s)[1]["abstraction"] for s in range(4)]
    results = [prop.propose(a) for a in scenes]
    assert [r.valid for r in results] == [True, True, False, False]
    assert results[2].reason.startswith("budget: call budget")
    assert sum("budget" in r.message for r in caplog.records) == 1
    assert prop.calls == 2


def test_cost_budget(tmp_path, key, abstraction, env):
    prop = _proposer(tmp_path, GOOD, max_cost_usd=1e-9)
    assert prop.propose(abstraction).valid  # the first call spends the budget
    assert prop.propose(env.reset(seed=5)[1]["abstraction"]).reason.startswith("budget: cost budget")


def test_cache_hits_skip_the_call(tmp_path, key, abstraction):
    cache = ProposalCache(tmp_path / "c.sqlite")
    prop = _proposer(tmp_path, GOOD, cache=cache)
    a, b = prop.propose(abstraction), prop.propose(abstraction)
    assert not a.cache_hit and b.cache_hit and b.raw == a.raw
    assert prop.calls == 1 and cache.hits == 1 and cache.misses == 1
    again = ProposalCache(tmp_path / "c.sqlite")  # persistent across processes/runs
    prop2 = _proposer(tmp_path, "not used", cache=again)
    assert prop2.propose(abstraction).cache_hit and prop2.calls == 0


def test_records_hold_everything_but_the_secret(tmp_path, key, abstraction):
    prop = _proposer(tmp_path, f'{GOOD} (my key is {SECRET})')
    prop.propose(abstraction)
    prop.close()
    text = (tmp_path / "p.jsonl").read_text()
    assert SECRET not in text and "***" in text
    rec = json.loads(text.splitlines()[0])
    assert {"prompt_hash", "raw", "primitive", "valid", "reason", "latency_s", "tokens_in", "tokens_out", "cost_usd", "cache_hit"} <= set(rec)
    assert rec["primitive"]["name"] == "grasp"


def test_non_llm_proposers_share_the_interface(abstraction):
    h = HeuristicProposer().propose(abstraction)
    assert h.valid and h.primitive.name == "grasp"  # low occlusion: grasp along a free axis
    r1 = [RandomProposer(seed=3).propose(abstraction).primitive for _ in range(1)]
    r2 = [RandomProposer(seed=3).propose(abstraction).primitive for _ in range(1)]
    assert r1 == r2


def test_embedded_threads_share_the_cpus_in_a_sweep(monkeypatch):
    import os

    from prompted_explore.guidance.embedded import CONCURRENT_JOBS_ENV, thread_share

    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0, 1, 2, 3}, raising=False)
    monkeypatch.delenv(CONCURRENT_JOBS_ENV, raising=False)
    assert thread_share(2) == 2  # alone: as configured
    monkeypatch.setenv(CONCURRENT_JOBS_ENV, "2")
    assert thread_share(4) == 2  # two jobs on four CPUs: two each
    monkeypatch.setenv(CONCURRENT_JOBS_ENV, "8")
    assert thread_share(2) == 1  # never zero
    assert thread_share("auto") == 1


def test_embedded_threads_auto_take_every_core_alone_and_the_share_in_a_sweep(monkeypatch):
    """n_threads: auto (conf/proposer/embedded.yaml): a lone run uses every core it may run on, a sweep job its
    share; a count that is no count fails naming the key."""
    import os

    from prompted_explore.guidance.embedded import CONCURRENT_JOBS_ENV, thread_share

    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: set(range(16)), raising=False)
    monkeypatch.delenv(CONCURRENT_JOBS_ENV, raising=False)
    assert thread_share("auto") == 16
    monkeypatch.setenv(CONCURRENT_JOBS_ENV, "3")
    assert thread_share("auto") == 5
    for bad in (0, -2, "four", 2.5, True):
        with pytest.raises(ValueError, match="n_threads"):
            thread_share(bad)


def test_a_shared_cache_serves_later_runs_but_never_another_seeds_draw(tmp_path, key, abstraction):
    shared = tmp_path / "shared.sqlite"
    first = _proposer(tmp_path, GOOD, cache=ProposalCache(shared), cache_scope={"seed": 1})
    assert not first.propose(abstraction).cache_hit and first.calls == 1
    same_seed = _proposer(tmp_path, "not used", cache=ProposalCache(shared), cache_scope={"seed": 1})
    hit = same_seed.propose(abstraction)
    assert hit.cache_hit and hit.valid and same_seed.calls == 0
    other_seed = _proposer(tmp_path, GOOD, cache=ProposalCache(shared), cache_scope={"seed": 2})
    assert not other_seed.propose(abstraction).cache_hit and other_seed.calls == 1


def test_factory_scopes_the_cache_key_and_places_the_cache(tmp_path):
    from prompted_explore.guidance.factory import build_proposer, load_proposer_config

    cfg = load_proposer_config("openai_compatible")
    cfg.update(api_base="http://127.0.0.1:9/v1", api_key_env=None)
    greedy = build_proposer({**cfg, "temperature": 0.0}, tmp_path / "run", seed=4, cache_path=tmp_path / "shared.sqlite")
    sampled = build_proposer({**cfg, "temperature": 0.7}, tmp_path / "run", seed=4)
    assert greedy.cache.path == tmp_path / "shared.sqlite" and greedy.cache_scope == {}
    assert sampled.cache.path == tmp_path / "run" / "proposal_cache.sqlite" and sampled.cache_scope == {"seed": 4}
    embedded = build_proposer(load_proposer_config("embedded"), tmp_path / "emb")
    name, size = embedded.cache_scope["weights"].rsplit(":", 1)
    assert name.endswith(".gguf") and int(size) > 100_000_000  # the weights file names the embedded model
    # and the build whose kernels compute its logits (the earlier build's answers differ: issue 25.1)
    assert embedded.cache_scope["kernels"].startswith("llama-cpp-python 0.") and "AVX2 = 1" in embedded.cache_scope["kernels"]
    # greedy answers from the pruned-vocabulary copy are cached apart from the full model's
    assert embedded.cache_scope["vocab"].startswith("pruned:")
    full_cfg = load_proposer_config("embedded")
    full_cfg["embedded"] = {**full_cfg["embedded"], "pruned_vocab": False}
    full = build_proposer(full_cfg, tmp_path / "emb_full")
    assert "vocab" not in full.cache_scope and full.cache_scope["weights"] == embedded.cache_scope["weights"]
    other = build_proposer({**load_proposer_config("embedded"), "prompt": "full_v1"}, tmp_path / "emb_full_v1")
    assert other.cache_scope["vocab"] != embedded.cache_scope["vocab"]  # each template's answers: its own vocabulary
    other.close()
    bad = {**full_cfg, "embedded": {**full_cfg["embedded"], "prune": True}}
    with pytest.raises(ValueError, match=r"proposer\.embedded\.prune: Key 'prune' not in 'EmbeddedConf'"):
        build_proposer(bad, tmp_path / "emb_bad")
    for prop in (greedy, sampled, embedded, full):
        prop.close()


def test_a_templates_pruned_vocabulary_is_its_own(tmp_path, monkeypatch):
    """The pruned vocabulary is built from the template in use, so a new template under conf/prompt/ leaves the
    default prompt's vocabulary (hence its answers and cache entries) unchanged; and the text holds what the
    model reads: the schema filled in, the examples, the user text and the renderers' words."""
    from prompted_explore.guidance import prompt as prompt_module
    from prompted_explore.guidance.prompt import RENDERER_PHRASES, PromptTemplate

    compact = PromptTemplate.load("compact_v1").vocabulary_text()
    assert compact != PromptTemplate.load("full_v1").vocabulary_text()
    text = compact.decode()
    assert "{schema}" not in text and '{"u":0,' in text and PromptTemplate.load("compact_v1").static_text() in text
    assert all(p in text for p in RENDERER_PHRASES["compact"])
    extra = tmp_path / "prompt"
    extra.mkdir()
    for f in prompt_module.PROMPT_DIR.glob("*.yaml"):
        (extra / f.name).write_bytes(f.read_bytes())
    (extra / "zebra_v1.yaml").write_text("name: zebra\nversion: 1\nrenderer: compact\nsystem: Zebra giraffe okapi.\n"
                                         "user: '{scene}'\n")
    monkeypatch.setattr(prompt_module, "PROMPT_DIR", extra)
    assert PromptTemplate.load("compact_v1").vocabulary_text() == compact
    assert b"okapi" in PromptTemplate.load("zebra_v1").vocabulary_text()


def test_the_proposer_values_live_in_the_yaml_alone():
    """No second set of defaults: a key the YAML leaves out fails naming it (the typed config has no value of
    its own), except an absence: the embedded block of an API model."""
    import dataclasses

    from omegaconf import MISSING

    from prompted_explore.guidance.factory import build_proposer, load_proposer_config
    from prompted_explore.guidance.proposer_conf import KINDS, EmbeddedConf, proposer_conf

    defaults = {(cls.__name__, f.name) for cls in (*KINDS.values(), EmbeddedConf) for f in dataclasses.fields(cls)
                if f.default is not MISSING}
    assert defaults == {("LLMProposerConf", "embedded")}
    cfg = load_proposer_config("embedded")
    del cfg["num_retries"]
    with pytest.raises(ValueError, match="num_retries"):
        proposer_conf(cfg)
    cfg = load_proposer_config("embedded")
    del cfg["embedded"]["key_constraint"]
    with pytest.raises(ValueError, match="key_constraint"):
        proposer_conf(cfg)
    no_block = {k: v for k, v in load_proposer_config("embedded").items() if k != "embedded"}
    with pytest.raises(ValueError, match="needs the embedded: block"):
        build_proposer(no_block)
    assert proposer_conf(load_proposer_config("gpt4o_mini")).embedded is None


def test_a_chat_answer_that_starts_with_a_newline_is_still_read():
    """Chat endpoints get no newline stop (conf/proposer/openai_compatible.yaml), so an instruct model's
    leading newline does not end its answer; the server's chat path itself is exercised against
    llama_cpp.server in test_proposers_real.py."""
    from prompted_explore.guidance.factory import load_proposer_config

    assert load_proposer_config("openai_compatible")["stop"] is None
    answer = '\n{"u":1,"x":0.65,"y":0.0,"z":0.025,"yaw":0.1}\n'
    be = _backend(model="openai/gemma", api_base="http://127.0.0.1:9/v1", num_retries=0, timeout_s=5,
                        extra={"mock_response": answer})
    got = LLMProposer(be, PromptTemplate.load("compact_v1")).propose({"target": None, "blocks": [], "last_actions": []})
    assert got.primitive is not None and got.primitive.name == "grasp", got.reason


def test_the_text_endpoint_sends_the_flattened_few_shot_prompt(monkeypatch):
    """endpoint=text calls litellm.text_completion with the one prompt the embedded base model gets."""
    from prompted_explore.guidance.prompt import flatten

    be = _backend(model="text-completion-openai/gemma", api_base="http://127.0.0.1:9/v1", endpoint="text",
                        stop=["\n"], num_retries=0, timeout_s=5)
    seen = {}

    class _Choice:
        text = ' {"u":0,"x":0.6,"y":0.05,"direction":3.1,"length":0.1}'

    class _Resp:
        choices = [_Choice()]
        usage = None

    def fake_text_completion(**kw):
        seen.update(kw)
        return _Resp()

    monkeypatch.setattr(be._litellm, "text_completion", fake_text_completion)
    msgs = PromptTemplate.load("compact_v1").messages({"target": None, "blocks": [], "last_actions": []})
    out = be.complete(msgs)
    assert seen["prompt"] == flatten(msgs) and "messages" not in seen and seen["stop"] == ["\n"]
    assert out.text.startswith(' {"u":0') and be.sampling()["endpoint"] == "text"
    with pytest.raises(ValueError, match="endpoint"):
        _backend(model="x", endpoint="grpc")
