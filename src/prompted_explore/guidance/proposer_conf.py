"""The proposer config (``conf/proposer/*.yaml``) as types: one dataclass per proposer kind.

``proposer`` stays an open mapping in the Hydra schema (run.config_schema.TrainConf), so that the composed
config — and with it every run's config hash — holds exactly what the YAML says; ``proposer_conf``
checks it against its kind's dataclass (unknown keys, missing keys and wrong types fail, naming the key) at
the run's start and in ``factory.build_proposer``. The values live in the YAML alone: a field here has no
default (``MISSING``) unless its absence means something (``embedded``: no embedded block for a model that is not
the embedded one); a library caller starts
from ``factory.load_proposer_config(name)`` and changes what it needs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Union

from omegaconf import MISSING, OmegaConf
from omegaconf.errors import OmegaConfBaseException


@dataclass
class EmbeddedConf:
    """The in-process model (guidance.embedded); conf/proposer/embedded.yaml states every value."""

    n_threads: Union[int, str] = MISSING  # a count, or auto: the run's CPU share (core/cpu_share.thread_share)
    n_ctx: int = MISSING
    prompt_lookup: bool = MISSING  # greedy answers by prompt-lookup drafting
    pruned_vocab: bool = MISSING  # greedy answers from the pruned-vocabulary copy
    key_constraint: bool = MISSING  # after "u", only that primitive's keys


@dataclass
class LLMProposerConf:
    """Any model litellm can call: the embedded one, an OpenAI-compatible server, an API. Every value comes from
    the YAML (conf/proposer/); the one default here is an absence: no ``embedded`` block for a model that is not
    the embedded one."""

    kind: str = MISSING
    model: str = MISSING
    api_base: Optional[str] = MISSING
    api_key_env: Optional[str] = MISSING  # the *name* of the variable that holds the key
    prompt: str = MISSING  # conf/prompt/<name>.yaml
    temperature: float = MISSING
    max_tokens: int = MISSING
    stop: Optional[list[str]] = MISSING
    timeout_s: float = MISSING
    num_retries: int = MISSING
    response_format: Optional[str] = MISSING  # json_object | json_schema
    max_calls: Optional[int] = MISSING  # call budget per run
    max_cost_usd: Optional[float] = MISSING  # cost budget per run
    cache: bool = MISSING
    endpoint: str = MISSING  # chat | text (text-completion endpoints, base models)
    embedded: Optional[EmbeddedConf] = None


@dataclass
class HeuristicProposerConf:
    kind: str = MISSING


@dataclass
class RandomProposerConf:
    kind: str = MISSING
    seed: int = MISSING  # added to the run's seed


@dataclass
class MixtureProposerConf:
    """A guide of controlled quality (issue 46): the heuristic's primitive with probability ``q``, else the random
    guide's draw; both streams from the run's seed (``seed`` added to it, as the random guide's)."""

    kind: str = MISSING
    q: float = MISSING  # in [0, 1]: 0 is the random guide, 1 the heuristic guide, draw for draw
    seed: int = MISSING


KINDS = {"llm": LLMProposerConf, "heuristic": HeuristicProposerConf, "random": RandomProposerConf,
         "mixture": MixtureProposerConf}
ProposerConf = Union[LLMProposerConf, HeuristicProposerConf, RandomProposerConf, MixtureProposerConf]


def proposer_conf(cfg) -> ProposerConf:
    """The typed config of a proposer mapping; ValueError naming the offending key otherwise."""
    data = OmegaConf.to_container(cfg, resolve=True) if OmegaConf.is_config(cfg) else dict(cfg or {})
    kind = data.get("kind")
    if kind not in KINDS:
        raise ValueError(f"proposer kind must be one of {sorted(KINDS)}, got {kind!r}")
    try:
        conf = OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(KINDS[kind]), data))
    except OmegaConfBaseException as err:
        msg = str(getattr(err, "msg", err)).splitlines()[0]
        key = getattr(err, "full_key", None)
        raise ValueError(f"proposer ({kind}): {f'proposer.{key}: ' if key else ''}{msg}") from err
    if isinstance(conf, MixtureProposerConf) and not 0.0 <= conf.q <= 1.0:
        raise ValueError(f"proposer (mixture): proposer.q must lie in [0, 1] (the heuristic's share), got {conf.q}")
    return conf
