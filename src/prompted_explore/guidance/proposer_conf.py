"""The proposer config (``conf/proposer/*.yaml``) as types: one dataclass per proposer kind.

``proposer`` stays an open mapping in the Hydra schema (config_schema.TrainConf), so that the composed
config — and with it every run's config hash — holds exactly what the YAML says; ``proposer_conf``
checks it against its kind's dataclass (unknown keys and wrong types fail, naming the key) at the run's
start and in ``factory.build_proposer``. The defaults below serve library callers that pass a partial
mapping; the shipped YAML files state every value.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional, Union

from omegaconf import OmegaConf
from omegaconf.errors import OmegaConfBaseException


@dataclass
class EmbeddedConf:
    """The in-process model (guidance.embedded)."""

    n_threads: int = 2
    n_ctx: int = 2048
    prompt_lookup: bool = True  # greedy answers by prompt-lookup drafting
    pruned_vocab: bool = True  # greedy answers from the pruned-vocabulary copy
    key_constraint: bool = False  # after "u", only that primitive's keys


@dataclass
class LLMProposerConf:
    """Any model litellm can call: the embedded one, an OpenAI-compatible server, an API."""

    kind: str = "llm"
    model: str = "embedded/gemma-3-270m"
    endpoint: str = "chat"  # chat | text (text-completion endpoints, base models)
    api_base: Optional[str] = None
    api_key_env: Optional[str] = None  # the *name* of the variable that holds the key
    prompt: str = "compact_v1"  # conf/prompt/<name>.yaml
    temperature: float = 0.0
    max_tokens: int = 64
    stop: Optional[list[str]] = None
    timeout_s: float = 30.0
    num_retries: int = 2
    response_format: Optional[str] = None  # json_object | json_schema
    max_calls: Optional[int] = None  # call budget per run
    max_cost_usd: Optional[float] = None  # cost budget per run
    cache: bool = True
    embedded: EmbeddedConf = field(default_factory=EmbeddedConf)


@dataclass
class HeuristicProposerConf:
    kind: str = "heuristic"


@dataclass
class RandomProposerConf:
    kind: str = "random"
    seed: int = 0  # added to the run's seed


KINDS = {"llm": LLMProposerConf, "heuristic": HeuristicProposerConf, "random": RandomProposerConf}
ProposerConf = Union[LLMProposerConf, HeuristicProposerConf, RandomProposerConf]


def proposer_conf(cfg) -> ProposerConf:
    """The typed config of a proposer mapping; ValueError naming the offending key otherwise."""
    data = OmegaConf.to_container(cfg, resolve=True) if OmegaConf.is_config(cfg) else dict(cfg or {})
    kind = data.get("kind")
    if kind not in KINDS:
        raise ValueError(f"proposer kind must be one of {sorted(KINDS)}, got {kind!r}")
    try:
        return OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(KINDS[kind]), data))
    except OmegaConfBaseException as err:
        msg = str(getattr(err, "msg", err)).splitlines()[0]
        key = getattr(err, "full_key", None)
        raise ValueError(f"proposer ({kind}): {f'proposer.{key}: ' if key else ''}{msg}") from err
