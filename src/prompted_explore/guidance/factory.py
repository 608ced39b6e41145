"""Build a proposer from its config (``conf/proposer/*.yaml``)."""

from __future__ import annotations

import hashlib
from pathlib import Path

from prompted_explore.core.project import CONF
from prompted_explore.core.run_environment import llama_cpu_features, package_versions
from prompted_explore.core.run_files import PROPOSALS
from prompted_explore.guidance.backends import LiteLLMBackend
from prompted_explore.guidance.cache import ProposalCache
from prompted_explore.guidance.prompt import PromptTemplate
from prompted_explore.guidance.proposer_conf import (
    HeuristicProposerConf,
    LLMProposerConf,
    MixtureProposerConf,
    RandomProposerConf,
    proposer_conf,
)
from prompted_explore.guidance.proposers import (
    BaseProposer,
    HeuristicProposer,
    LLMProposer,
    MixtureProposer,
    RandomProposer,
)
from prompted_explore.guidance.validator import Validator, ValidatorConfig


def build_proposer(cfg, output_dir: str | Path | None = None, seed: int = 0, validator: Validator | None = None,
                   cache_path: str | Path | None = None) -> BaseProposer:
    """A proposer from its config mapping (checked against its kind's dataclass, ``proposer_conf``).
    ``cache_path``: a proposal cache shared with other runs; None keeps one in ``output_dir``."""
    conf = proposer_conf(cfg)
    out = Path(output_dir) if output_dir else None
    log_path = out / PROPOSALS if out else None
    validator = validator or Validator(ValidatorConfig())
    if isinstance(conf, HeuristicProposerConf):
        return HeuristicProposer(validator=validator, log_path=log_path)
    if isinstance(conf, RandomProposerConf):
        return RandomProposer(seed=conf.seed + seed, validator=validator, log_path=log_path)
    if isinstance(conf, MixtureProposerConf):
        return MixtureProposer(conf.q, seed=conf.seed + seed, validator=validator, log_path=log_path)
    # What identifies an answer beyond model name, prompt and sampling: a sampled (T > 0) answer belongs
    # to its run's seed, so a shared cache never hands one seed's draw to another.
    scope: dict = {"seed": seed} if conf.temperature > 0 else {}
    if conf.model.startswith("embedded/"):
        scope.update(register_embedded(conf, seed))
    backend = LiteLLMBackend(
        model=conf.model, api_base=conf.api_base, api_key_env=conf.api_key_env, temperature=conf.temperature,
        max_tokens=conf.max_tokens, timeout_s=conf.timeout_s, num_retries=conf.num_retries,
        response_format=conf.response_format, stop=list(conf.stop) if conf.stop else None, endpoint=conf.endpoint,
    )
    cache = ProposalCache(cache_path or out / "proposal_cache.sqlite") if conf.cache and (cache_path or out) else None
    return LLMProposer(backend, PromptTemplate.load(conf.prompt), validator=validator, cache=cache, cache_scope=scope,
                       log_path=log_path, max_calls=conf.max_calls, max_cost_usd=conf.max_cost_usd)


def register_embedded(conf: LLMProposerConf, seed: int) -> dict:
    """Register the in-process model with litellm; returns what names its answers in the cache: the
    weights file, the llama.cpp build, and the decoding (key constraint, pruned vocabulary) that shapes greedy
    answers."""
    from prompted_explore.guidance import embedded
    from prompted_explore.guidance.embedded.pruned_vocab import FORMAT_VERSION

    if conf.embedded is None:
        raise ValueError(f"proposer.model={conf.model!r} runs in-process: its config needs the embedded: block "
                         "(n_threads, n_ctx, prompt_lookup, pruned_vocab, key_constraint; conf/proposer/embedded.yaml)")
    weights, emb, greedy = embedded.model_path(), conf.embedded, conf.temperature == 0.0
    # the kernels that compute its logits: another llama.cpp version or ISA build rounds differently, so its
    # answers get their own entries (a cache filled on one build never answers for another)
    kernels = f"llama-cpp-python {package_versions()['llama-cpp-python']}: {llama_cpu_features()}"
    scope = {"weights": f"{weights.name}:{weights.stat().st_size}", "kernels": kernels}
    keys = emb.key_constraint and emb.prompt_lookup and greedy
    if keys:
        scope["decoding"] = "keys"  # constrained answers get their own cache entries
    if emb.prompt_lookup and emb.pruned_vocab and greedy:
        # greedy answers come from the pruned-vocabulary model: its own cache entries, named by the
        # text its vocabulary is built from (the prompt template's own)
        text = PromptTemplate.load(conf.prompt).vocabulary_text()
        digest = hashlib.sha256(text + f"v{FORMAT_VERSION}".encode()).hexdigest()[:12]
        scope["vocab"] = f"pruned:{digest}"
    embedded.register(n_threads=emb.n_threads, n_ctx=emb.n_ctx, prompt_lookup=emb.prompt_lookup, seed=seed,
                      pruned_vocab=emb.pruned_vocab, key_constraint=keys, prompt=conf.prompt)
    return scope


def load_proposer_config(name_or_path: str) -> dict:
    """A proposer config as Hydra composes it: a ``defaults`` list names configs of the same folder
    that this one is merged over (``_self_`` last), so a variant states only what it changes."""
    import yaml
    from omegaconf import OmegaConf

    path = Path(name_or_path)
    if not path.suffix:
        path = CONF / "proposer" / f"{name_or_path}.yaml"
    if not path.exists():
        raise FileNotFoundError(f"no proposer config {name_or_path!r} ({path})")
    data = yaml.safe_load(path.read_text()) or {}
    parents = [d for d in data.pop("defaults", []) if d != "_self_"]
    if not parents:
        return data
    merged = OmegaConf.merge(*(load_proposer_config(str(path.parent / f"{d}.yaml")) for d in parents), data)
    return OmegaConf.to_container(merged)
