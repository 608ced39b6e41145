"""``EmbeddedLlama``: the litellm custom provider that answers from the in-process GGUF."""

from __future__ import annotations

import json
import logging
import threading
import time
from dataclasses import dataclass

from prompted_explore.core.cpu_share import thread_share
from prompted_explore.guidance.backends import import_litellm
from prompted_explore.guidance.embedded import pruned_vocab
from prompted_explore.guidance.embedded.lookup_decoding import KeyConstraint, LookupGenerator
from prompted_explore.guidance.embedded.model import load_llama, model_path, set_threads
from prompted_explore.guidance.embedded.pruned_vocab import OutsideVocabulary
from prompted_explore.guidance.prompt import PromptTemplate, flatten

CustomLLM = import_litellm().CustomLLM  # litellm imported with the project's settings (no telemetry, local cost map)
log = logging.getLogger(__name__)
PROVIDER = "embedded"
MODEL = "gemma-3-270m"


@dataclass(frozen=True)
class EmbeddedOptions:
    """The proposer config's ``embedded:`` block (conf/proposer/embedded.yaml says what each does)."""

    n_threads: int | str  # a count or auto (core/cpu_share.thread_share)
    n_ctx: int
    prompt_lookup: bool
    seed: int
    pruned_vocab: bool
    key_constraint: bool
    prompt: str  # the template (name or path) whose words the pruned vocabulary keeps: the proposer's prompt


class EmbeddedLlama(CustomLLM):
    """A litellm CustomLLM that runs the GGUF in-process (loaded on first use).

    Greedy answers come from the pruned-vocabulary copy of the model (:mod:`pruned_vocab`) when
    ``pruned_vocab`` and ``prompt_lookup`` are on; the full model is loaded only for a prompt with a
    token outside that vocabulary, for sampling and for grammar-constrained decoding. ``key_constraint``:
    greedy decoding with the keys constrained to the primitive that ``u`` selected
    (:class:`lookup_decoding.KeyConstraint`)."""

    def __init__(self, options: EmbeddedOptions) -> None:
        super().__init__()
        self.options = options
        self._llm = None  # the full model and its generator
        self._lookup = None
        self._pruned = None  # (model, generator, vocabulary) over the pruned vocabulary
        self._grammars: dict = {}
        self._call_lock = threading.Lock()
        self.outside_vocab_calls = 0
        self.pruned_failed = False
        self.last_threads: int | None = None  # the threads the last call ran on

    def _constraint(self) -> KeyConstraint | None:
        return KeyConstraint() if self.options.key_constraint else None

    def _fit_threads(self, llm) -> None:
        """This call's threads: the share of the CPUs the machine's other jobs leave now (``cpu_share``), so a
        core that a sweep's other job frees is used from the next call on."""
        want = thread_share(self.options.n_threads)
        if llm.n_threads != want:
            set_threads(llm, want)
        self.last_threads = want

    def _load(self, path):
        o = self.options
        return load_llama(path, o.n_ctx, o.n_threads, o.seed)

    def _model(self):
        if self._llm is None:
            self._llm = self._load(model_path())
            self._lookup = LookupGenerator(self._llm, constraint=self._constraint())
        return self._llm

    def _pruned_generator(self) -> LookupGenerator:
        if self._pruned is None:
            path, vocab = pruned_vocab.prepare(model_path(), PromptTemplate.load(self.options.prompt).vocabulary_text())
            llm = self._load(path)
            self._pruned = (llm, LookupGenerator(llm, vocab=vocab, constraint=self._constraint()), vocab)
        return self._pruned[1]

    def _greedy(self, prompt: str, max_tokens: int) -> tuple[str, int, int]:
        if self.options.pruned_vocab and not self.pruned_failed:
            try:
                generator = self._pruned_generator()
            except Exception as err:  # noqa: BLE001 - a broken cache file or an odd GGUF: the full model still works
                self.pruned_failed = True
                log.warning("embedded model: cannot prepare the pruned-vocabulary copy (%s: %s); using the full "
                            "model (slower) for the rest of this run", type(err).__name__, err)
            else:
                try:
                    self._fit_threads(generator.llm)
                    return generator.generate(prompt, max_tokens, stop="\n")
                except OutsideVocabulary:
                    self.outside_vocab_calls += 1
                    if self.outside_vocab_calls == 1:
                        log.warning("embedded model: the prompt has tokens outside the pruned vocabulary; the "
                                    "full model answers such prompts (slower). Add the prompt's words to a "
                                    "template under conf/prompt/ or prompt.RENDERER_PHRASES to keep them fast.")
        self._fit_threads(self._model())
        return self._lookup.generate(prompt, max_tokens, stop="\n")

    def _grammar(self, schema: dict):
        from llama_cpp import LlamaGrammar

        key = json.dumps(schema, sort_keys=True)
        if key not in self._grammars:
            self._grammars[key] = LlamaGrammar.from_json_schema(key, verbose=False)
        return self._grammars[key]

    def _sampled(self, prompt: str, max_tokens: int, temperature: float, stops: list, grammar):
        """Sampling, other stops or a grammar: llama-cpp-python's own completion on the full model."""
        llm = self._model()
        self._fit_threads(llm)
        self._lookup.invalidate()  # llama-cpp-python manages the KV cache on this path
        llm.reset()
        out = llm.create_completion(prompt, max_tokens=max_tokens, temperature=temperature, stop=stops or None,
                                    grammar=grammar, seed=self.options.seed)
        return out["choices"][0]["text"], out["usage"], out["choices"][0].get("finish_reason") or "stop"

    def completion(self, model, messages, api_base, custom_prompt_dict, model_response, print_verbose, encoding,
                   api_key, logging_obj, optional_params, acompletion=None, litellm_params=None, logger_fn=None,
                   headers=None, timeout=None, client=None):
        params = optional_params or {}
        fmt = params.get("response_format")
        grammar = self._grammar(fmt["schema"]) if isinstance(fmt, dict) and fmt.get("schema") else None
        stop = params.get("stop")
        stops = [stop] if isinstance(stop, str) else list(stop or [])
        temperature = float(params.get("temperature") or 0.0)
        max_tokens = int(params.get("max_tokens") or 64)
        prompt = flatten(messages)
        with self._call_lock:  # one llama context: calls are serialised
            t0 = time.perf_counter()
            if self.options.prompt_lookup and grammar is None and temperature == 0.0 and stops in ([], ["\n"]):
                text, n_in, n_out = self._greedy(prompt, max_tokens)
                usage = {"prompt_tokens": n_in, "completion_tokens": n_out, "total_tokens": n_in + n_out}
                finish = "stop"
            else:
                text, usage, finish = self._sampled(prompt, max_tokens, temperature, stops, grammar)
            elapsed = time.perf_counter() - t0
        model_response.choices[0].message.content = text
        model_response.choices[0].finish_reason = finish
        model_response.model = f"{PROVIDER}/{MODEL}"
        model_response.usage = import_litellm().Usage(
            prompt_tokens=usage["prompt_tokens"], completion_tokens=usage["completion_tokens"],
            total_tokens=usage["total_tokens"],
        )
        model_response._hidden_params["embedded_latency_s"] = elapsed
        model_response._hidden_params["embedded_threads"] = self.last_threads
        return model_response

    def close(self) -> None:
        """Free the llama contexts (their __del__ fails once the interpreter tears modules down)."""
        if self._llm is not None:
            self._llm.close()
            self._llm = None
        if self._pruned is not None:
            self._pruned[0].close()
            self._pruned[2].close()
            self._pruned = None
