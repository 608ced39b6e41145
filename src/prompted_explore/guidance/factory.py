"""Build a proposer from its config (``conf/proposer/*.yaml``)."""

from __future__ import annotations

import hashlib
from pathlib import Path

from prompted_explore.guidance.proposers import BaseProposer, HeuristicProposer, LLMProposer, RandomProposer
from prompted_explore.guidance.validator import Validator, ValidatorConfig

LLM_KEYS = {
    "kind", "model", "api_base", "api_key_env", "prompt", "temperature", "max_tokens", "stop", "timeout_s",
    "num_retries", "response_format", "max_calls", "max_cost_usd", "cache", "embedded", "endpoint",
}


def build_proposer(cfg: dict, output_dir: str | Path | None = None, seed: int = 0, validator: Validator | None = None,
                   cache_path: str | Path | None = None) -> BaseProposer:
    """``cache_path``: a proposal cache shared with other runs; None keeps one in ``output_dir``."""
    cfg = dict(cfg)
    kind = cfg.get("kind")
    out = Path(output_dir) if output_dir else None
    log_path = out / "proposals.jsonl" if out else None
    validator = validator or Validator(ValidatorConfig())
    if kind == "heuristic":
        return HeuristicProposer(validator=validator, log_path=log_path)
    if kind == "random":
        return RandomProposer(seed=int(cfg.get("seed", 0)) + seed, validator=validator, log_path=log_path)
    if kind != "llm":
        raise ValueError(f"proposer kind must be 'llm', 'heuristic' or 'random', got {kind!r}")
    unknown = set(cfg) - LLM_KEYS
    if unknown:
        raise ValueError(f"unknown proposer option(s) {sorted(unknown)}")
    from prompted_explore.guidance.backends import LiteLLMBackend
    from prompted_explore.guidance.cache import ProposalCache
    from prompted_explore.guidance.prompt import PromptTemplate

    model = cfg["model"]
    temperature = float(cfg.get("temperature", 0.0))
    # What identifies an answer beyond model name, prompt and sampling: a sampled (T > 0) answer belongs
    # to its run's seed, so a shared cache never hands one seed's draw to another; the embedded model
    # is named by its weights file.
    scope: dict = {"seed": seed} if temperature > 0 else {}
    if model.startswith("embedded/"):
        from prompted_explore.guidance import embedded

        weights = embedded.model_path()
        scope["weights"] = f"{weights.name}:{weights.stat().st_size}"

        emb = cfg.get("embedded") or {}
        unknown_emb = set(emb) - {"n_threads", "n_ctx", "prompt_lookup", "pruned_vocab", "key_constraint"}
        if unknown_emb:
            raise ValueError(f"unknown embedded option(s) {sorted(unknown_emb)}")
        prompt_lookup, pruned = bool(emb.get("prompt_lookup", True)), bool(emb.get("pruned_vocab", True))
        keys = bool(emb.get("key_constraint", False)) and prompt_lookup and temperature == 0.0
        if keys:
            scope["decoding"] = "keys"  # constrained answers get their own cache entries
        if prompt_lookup and pruned and temperature == 0.0:
            # greedy answers come from the pruned-vocabulary model: its own cache entries, named by the
            # text its vocabulary is built from
            from prompted_explore.guidance.prompt import vocabulary_text
            from prompted_explore.guidance.pruned_vocab import FORMAT_VERSION

            digest = hashlib.sha256(vocabulary_text() + f"v{FORMAT_VERSION}".encode()).hexdigest()[:12]
            scope["vocab"] = f"pruned:{digest}"
        embedded.register(
            n_threads=int(emb.get("n_threads", 2)), n_ctx=int(emb.get("n_ctx", 2048)),
            prompt_lookup=prompt_lookup, seed=seed, pruned_vocab=pruned, key_constraint=keys,
        )
    backend = LiteLLMBackend(
        model=model,
        api_base=cfg.get("api_base"),
        api_key_env=cfg.get("api_key_env"),
        temperature=temperature,
        max_tokens=int(cfg.get("max_tokens", 64)),
        timeout_s=float(cfg.get("timeout_s", 30)),
        num_retries=int(cfg.get("num_retries", 2)),
        response_format=cfg.get("response_format"),
        stop=list(cfg["stop"]) if cfg.get("stop") else None,
        endpoint=str(cfg.get("endpoint") or "chat"),
    )
    cache = None
    if cfg.get("cache", True) and (cache_path or out):
        cache = ProposalCache(cache_path or out / "proposal_cache.sqlite")
    return LLMProposer(
        backend,
        PromptTemplate.load(cfg.get("prompt", "compact_v1")),
        validator=validator,
        cache=cache,
        cache_scope=scope,
        log_path=log_path,
        max_calls=cfg.get("max_calls"),
        max_cost_usd=cfg.get("max_cost_usd"),
    )


def load_proposer_config(name_or_path: str) -> dict:
    """A proposer config as Hydra composes it: a ``defaults`` list names configs of the same folder
    that this one is merged over (``_self_`` last), so a variant states only what it changes."""
    import yaml
    from omegaconf import OmegaConf

    path = Path(name_or_path)
    if not path.suffix:
        path = Path(__file__).resolve().parents[3] / "conf" / "proposer" / f"{name_or_path}.yaml"
    if not path.exists():
        raise FileNotFoundError(f"no proposer config {name_or_path!r} ({path})")
    data = yaml.safe_load(path.read_text()) or {}
    parents = [d for d in data.pop("defaults", []) if d != "_self_"]
    if not parents:
        return data
    merged = OmegaConf.merge(*(load_proposer_config(str(path.parent / f"{d}.yaml")) for d in parents), data)
    return OmegaConf.to_container(merged)
