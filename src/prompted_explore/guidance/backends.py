"""LLM backends. Every call goes through litellm: ``litellm.completion`` (chat) for the paper's GPT-4o
mini, any OpenAI-compatible chat server (Ollama, vLLM, llama_cpp.server) via ``api_base``, and the
embedded Gemma 3 270M registered as a litellm custom provider (``embedded/...``);
``litellm.text_completion`` (``endpoint: text``) for a *base* model behind a server's /v1/completions
(``text-completion-openai/<name>``): the chat messages are flattened into the one few-shot prompt the
embedded path feeds its base model, because a chat endpoint wraps it in the model's chat template.

``import litellm`` is slow (~4 s) and can abort at interpreter exit unless
``LITELLM_LOCAL_MODEL_COST_MAP=True`` is set first; it is imported here only when a backend is built.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field


class MissingAPIKeyError(RuntimeError):
    """A hosted model was configured without its API key (raised at start-up, not mid-training)."""


class BackendError(RuntimeError):
    """A call failed after retries (rate limit, timeout, connection, server error)."""


def import_litellm():
    os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
    os.environ.setdefault("LITELLM_TELEMETRY", "False")
    import logging

    import litellm

    litellm.telemetry = False
    litellm.suppress_debug_info = True
    for name in ("LiteLLM", "LiteLLM Router", "LiteLLM Proxy", "litellm"):
        logging.getLogger(name).setLevel(logging.ERROR)  # one INFO line per call otherwise (Hydra logs INFO)
    return litellm


# Providers that need a key, and where it comes from.
KEY_ENV = {"openai": "OPENAI_API_KEY", "gpt": "OPENAI_API_KEY", "anthropic": "ANTHROPIC_API_KEY", "gemini": "GEMINI_API_KEY"}


@dataclass
class Completion:
    text: str
    tokens_in: int
    tokens_out: int
    cost: float
    latency_s: float
    threads: int | None = None  # the CPU threads an in-process model answered on (the embedded provider says)


@dataclass
class LiteLLMBackend:
    """One configured model. ``api_key_env`` names the variable holding the key (never the key)."""

    # every value from conf/proposer/ (guidance.factory passes each one): no defaults of their own to contradict it
    model: str
    api_base: str | None
    api_key_env: str | None
    temperature: float
    max_tokens: int
    timeout_s: float
    num_retries: int
    response_format: str | None  # None, "json_object" or "json_schema"
    stop: list[str] | None
    endpoint: str  # chat (messages) | text (one flattened prompt: base models behind /v1/completions)
    extra: dict = field(default_factory=dict)  # extra litellm.completion keywords (tests: mock_response)

    def __post_init__(self) -> None:
        if self.timeout_s <= 0:
            raise ValueError("timeout_s must be > 0 (litellm's own default is 6000 s)")
        if self.endpoint not in ("chat", "text"):
            raise ValueError(f"endpoint must be 'chat' or 'text', got {self.endpoint!r}")
        self._litellm = import_litellm()
        self._key = self._resolve_key()

    def _resolve_key(self) -> str | None:
        env = self.api_key_env
        if env is None and self.api_base is None:
            provider = self.model.split("/", 1)[0] if "/" in self.model else ("gpt" if self.model.startswith("gpt") else "")
            env = KEY_ENV.get(provider)
        if env is None:
            return None
        key = os.environ.get(env)
        if not key:
            raise MissingAPIKeyError(
                f"model {self.model!r} needs an API key in ${env}; set it, or pick the embedded proposer "
                "(proposer=embedded) or a local OpenAI-compatible server (proposer=openai_compatible)"
            )
        return key

    @property
    def secrets(self) -> tuple[str, ...]:
        return (self._key,) if self._key else ()

    def sampling(self) -> dict:
        """What, besides model and prompt, determines the answer (the cache key uses it)."""
        return {
            "temperature": self.temperature,
            "max_tokens": self.max_tokens,
            "response_format": self.response_format,
            "stop": self.stop,
            **({"endpoint": self.endpoint} if self.endpoint != "chat" else {}),
            **{k: v for k, v in self.extra.items() if k != "mock_response"},
        }

    def _request(self, messages: list[dict], mock_response) -> dict:
        from prompted_explore.guidance.contract import contract_json_schema

        kwargs = dict(model=self.model, temperature=self.temperature, max_tokens=self.max_tokens,
                      timeout=self.timeout_s, num_retries=self.num_retries, **self.extra)
        if self.endpoint == "text":
            from prompted_explore.guidance.prompt import flatten

            kwargs["prompt"] = flatten(messages)
        else:
            kwargs["messages"] = messages
        if self.api_base:
            kwargs["api_base"] = self.api_base
        if self._key:
            kwargs["api_key"] = self._key
        elif self.api_base:
            kwargs["api_key"] = "not-needed"  # local servers accept any key; litellm's openai/ requires one
        if self.stop:
            kwargs["stop"] = self.stop
        if self.response_format == "json_object":
            kwargs["response_format"] = {"type": "json_object"}
        elif self.response_format == "json_schema":
            kwargs["response_format"] = {"type": "json_object", "schema": contract_json_schema()}
        if mock_response is not None:
            kwargs["mock_response"] = mock_response
        return kwargs

    def complete(self, messages: list[dict], mock_response=None) -> Completion:
        lt = self._litellm
        kwargs = self._request(messages, mock_response)
        t0 = time.perf_counter()
        try:
            resp = lt.text_completion(**kwargs) if self.endpoint == "text" else lt.completion(**kwargs)
        except Exception as err:  # noqa: BLE001 - litellm maps provider errors to many types
            raise BackendError(f"{type(err).__name__}: {err}") from err
        latency = time.perf_counter() - t0
        choice = resp.choices[0]
        text = (choice.text if self.endpoint == "text" else choice.message.content) or ""
        usage = getattr(resp, "usage", None)
        t_in = int(getattr(usage, "prompt_tokens", 0) or 0)
        t_out = int(getattr(usage, "completion_tokens", 0) or 0)
        try:
            cost = float(lt.completion_cost(completion_response=resp) or 0.0)
        except Exception:  # noqa: BLE001 - unknown models have no price: count them as free
            cost = 0.0
        threads = (getattr(resp, "_hidden_params", None) or {}).get("embedded_threads")
        return Completion(text, t_in, t_out, cost, latency, threads)
