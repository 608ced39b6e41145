"""Greedy generation with prompt-lookup drafting on llama-cpp-python's low-level API.

A proposal mostly copies numbers that are already in the prompt, so the model is asked to *verify*
guessed tokens (a draft) several per forward pass instead of producing them one pass each; the
longest prefix of the draft that matches the model's own greedy choices is kept. The output is what
plain greedy decoding produces, bit for bit — only faster: on the build ``make install`` makes
(``model.batch_invariant``) a token's logits do not depend on how tokens are split into passes
(``experiments/bench_lookup.py`` counts the answers equal to plain greedy decoding; on a build with
llamafile's sgemm and REPACK a near-tie flipped in ~2 % of answers).

What a forward pass costs here (Gemma 3 270M on its full vocabulary, 2 threads;
``experiments/bench_lookup.py``): ~15 ms per pass whatever its size (reading the 262k-way output
layer), ~2.5 ms per token and ~2.7 ms more per token whose logits are needed (the pruned vocabulary,
:mod:`pruned_vocab`, removes most of the output layer's share). So the draft policy minimises passes
and wasted logits rows:

- the *opening* draft is verified in the same pass that evaluates the new part of the prompt: the
  tokens that every earlier occurrence of the prompt's last three tokens continued with — for a
  few-shot prompt, the answer opening all examples share (``{"u":``), never an example's numbers;
- later drafts follow the *latest* occurrence of the last (up to) four tokens — the scene, which
  comes after the examples — for up to 48 tokens, so a whole candidate is verified in one pass;
- drafts end before a stop or end-of-sequence token, whose logits would be wasted.

(llama-cpp-python's ``LlamaPromptLookupDecoding`` drafts from the *first* match — a few-shot
example, usually wrong — and needs ``logits_all``, which computes the output layer for every prompt
token; measured slower than plain decoding for this model.)
"""

from __future__ import annotations

import re

import numpy as np

# the contract's parameter keys per value of u (envs.primitive_schema: 1 = grasp, 0 = push)
KEYS_OF_U = {"1": ("x", "y", "z", "yaw"), "0": ("x", "y", "direction", "length")}
_U = re.compile(r'"u"\s*:\s*([01])\b')
_IN_KEY = re.compile(r'[{,]\s*"([A-Za-z_]*)$')


class KeyConstraint:
    """Constrained decoding of the keys only: once ``"u"`` is written, a key the model opens must be one
    of that primitive's keys (the embedded model's commonest contract failure is ``u: 1`` followed by
    the push candidate's keys). Numbers and everything else stay the model's greedy choice; where the
    greedy token already fits, the output is unchanged."""

    def __init__(self, top_k: int = 64) -> None:
        self.top_k = top_k

    def keys(self, prefix: str) -> tuple[tuple[str, ...], str] | None:
        """(allowed keys, the key written so far) when ``prefix`` ends inside a key after u, else None."""
        u, at = _U.search(prefix), _IN_KEY.search(prefix)
        if u is None or at is None or at.start() < u.end():
            return None
        return KEYS_OF_U[u.group(1)], at.group(1)

    @staticmethod
    def allows(keys: tuple[str, ...], partial: str, piece: str) -> bool:
        """Whether ``piece`` continues the key ``partial`` towards (or closes it on) an allowed key."""
        name, quote, _ = (partial + piece).partition('"')
        return name in keys if quote else any(k.startswith(name) for k in keys)

    def pick(self, row: np.ndarray, prefix: str, text_of) -> int:
        """The greedy token of ``row``, or inside a key the best of the top-k that keeps it allowed."""
        best = int(np.argmax(row))
        at = self.keys(prefix)
        if at is None or self.allows(*at, text_of(best)):
            return best
        top = np.argpartition(-row, self.top_k)[: self.top_k]
        for tok in top[np.argsort(-row[top])]:
            if self.allows(*at, text_of(int(tok))):
                return int(tok)
        return best


def _occurrences(arr: np.ndarray, size: int) -> np.ndarray:
    """Start indices of earlier occurrences of the last ``size`` tokens of ``arr``."""
    n = len(arr)
    if size < 1 or n <= size:
        return np.empty(0, dtype=np.int64)
    windows = np.lib.stride_tricks.sliding_window_view(arr[: n - 1], size)
    return np.nonzero(np.all(windows == arr[n - size :], axis=1))[0]


class LookupGenerator:
    """Greedy decoding with prompt-lookup drafts on one llama context (see the module docstring)."""

    def __init__(self, llm, ngram: int = 4, max_draft: int = 48, opening_ngram: int = 3, vocab=None,
                 constraint: KeyConstraint | None = None) -> None:
        self.llm = llm  # computes: its context, batch and logits
        self.vocab = vocab if vocab is not None else llm  # tokenises (a PrunedVocabulary maps ids)
        self.constraint = constraint  # None: plain greedy choices
        self.ngram = ngram
        self.max_draft = max_draft
        self.opening_ngram = opening_ngram
        self.n_vocab = llm.n_vocab()
        self.passes = 0  # forward passes and logits rows, for the benchmark
        self.rows = 0
        self.keep_first_logits = False  # tests and benchmarks: keep a copy of each call's first logits row
        self.first_logits: np.ndarray | None = None

    @property
    def cached(self) -> list[int]:
        """The tokens whose keys and values the KV cache holds, in order: kept on the llama context, which
        generators may share (the benchmarks run several policies on one)."""
        return getattr(self.llm, "_kv_tokens", [])

    @cached.setter
    def cached(self, tokens: list[int]) -> None:
        self.llm._kv_tokens = list(tokens)

    def invalidate(self) -> None:
        """Forget the KV cache (the next call evaluates its prompt from position 0)."""
        self.llm._ctx.kv_cache_seq_rm(-1, 0, -1)
        self.cached = []

    def _decode(self, tokens: list[int], pos: int, n_logits: int) -> np.ndarray:
        """Evaluate ``tokens`` at ``pos``; logits (n_logits, vocab) of the last n_logits tokens."""
        llm = self.llm
        n_batch = llm.n_batch
        tail = min(len(tokens), n_batch)
        lead = len(tokens) - tail
        for i in range(0, lead, n_batch):
            chunk = tokens[i : min(i + n_batch, lead)]
            llm._batch.set_batch(chunk, n_past=pos + i, logits_all=False)
            llm._batch.batch.logits[len(chunk) - 1] = 0
            llm._ctx.decode(llm._batch)
            self.passes += 1
        chunk = tokens[lead:]
        llm._batch.set_batch(chunk, n_past=pos + lead, logits_all=False)
        for i in range(len(chunk)):
            llm._batch.batch.logits[i] = int(i >= len(chunk) - n_logits)
        llm._ctx.decode(llm._batch)
        self.passes += 1
        self.rows += n_logits
        return np.ctypeslib.as_array(llm._ctx.get_logits(), shape=(n_logits * self.n_vocab,)).reshape(n_logits, self.n_vocab)

    def _opening(self, ctx: list[int]) -> list[int]:
        """The continuation all earlier occurrences of the context's last tokens share (>= 2 of them)."""
        arr = np.asarray(ctx, dtype=np.int64)
        size = self.opening_ngram
        hits = _occurrences(arr, size)
        if len(hits) < 2:
            return []
        out: list[int] = []
        for j in range(self.max_draft):
            at = hits + size + j
            if np.any(at >= len(arr) - size):  # ran into a later occurrence or the end
                break
            vals = arr[at]
            if np.any(vals != vals[0]):
                break
            out.append(int(vals[0]))
        return out

    def _draft(self, ctx: list[int]) -> list[int]:
        """What followed the latest occurrence of the longest recent n-gram (<= self.ngram tokens)."""
        arr = np.asarray(ctx, dtype=np.int64)
        for size in range(min(self.ngram, len(arr) - 1), 0, -1):
            hits = _occurrences(arr, size)
            if len(hits):
                start = int(hits[-1]) + size
                return arr[start : start + self.max_draft].tolist()
        return []

    def _choice(self, row: np.ndarray, out: list[int]) -> int:
        """The next token: greedy, or the key constraint's pick given the answer so far."""
        if self.constraint is None:
            return int(np.argmax(row))
        text = self.vocab.detokenize(out).decode("utf-8", errors="ignore")
        return self.constraint.pick(row, text, lambda t: self.vocab.detokenize([t]).decode("utf-8", errors="ignore"))

    def _until_stop(self, draft: list[int], stop: bytes) -> list[int]:
        eos = self.vocab.token_eos()
        for i, tok in enumerate(draft):
            if tok == eos or stop in self.vocab.detokenize([tok]):
                return draft[:i]
        return draft

    def _reuse(self, tokens: list[int]) -> int:
        """Keep the longest prefix of ``tokens`` that the KV cache holds (leaving one token to evaluate);
        drop the rest; return its length. Exact on a build whose logits do not depend on batching
        (``model.batch_invariant``): a token's keys and values are then the same whichever passes computed
        them, so an answer is a function of its prompt alone whatever was asked before (on a batching-
        dependent build, reusing the previous prompt's prefix moved first-pass logits by up to 0.9)."""
        common = 0
        limit = min(len(self.cached), len(tokens) - 1)
        while common < limit and self.cached[common] == tokens[common]:
            common += 1
        self.llm._ctx.kv_cache_seq_rm(-1, common, -1)
        self.cached = self.cached[:common]
        return common

    def generate(self, prompt: str, max_tokens: int, stop: str = "\n") -> tuple[str, int, int]:
        """Greedy continuation of ``prompt`` up to ``stop`` (excluded); returns (text, n_prompt, n_out).
        The prompt's tokens stay in the KV cache for the next call (``_reuse``)."""
        vocab = self.vocab
        stop_b = stop.encode()
        eos = vocab.token_eos()
        tokens = vocab.tokenize(prompt.encode("utf-8"), add_bos=True, special=False)
        common = self._reuse(tokens)
        try:
            out = self._continue(tokens, common, max_tokens, stop_b, eos)
        except BaseException:
            self.invalidate()
            raise
        self.llm._ctx.kv_cache_seq_rm(-1, len(tokens), -1)  # keep the prompt, drop the answer
        self.cached = list(tokens)
        return vocab.detokenize(out).decode("utf-8", errors="ignore"), len(tokens), len(out)

    def _continue(self, tokens: list[int], common: int, max_tokens: int, stop_b: bytes, eos: int) -> list[int]:
        """The drafting loop from position ``common`` (the KV cache holds the tokens before it)."""
        llm, vocab = self.llm, self.vocab
        ctx = list(tokens)
        out: list[int] = []
        draft = self._until_stop(self._opening(ctx), stop_b)[:max_tokens]
        logits = self._decode(tokens[common:] + draft, common, n_logits=len(draft) + 1)
        if self.keep_first_logits:
            self.first_logits = logits[0].copy()
        pos = len(tokens)  # tokens before the draft; the KV cache holds them and the draft
        while True:
            accepted = 0
            while accepted < len(draft) and self._choice(logits[accepted], out) == draft[accepted]:
                out.append(draft[accepted])
                ctx.append(draft[accepted])
                accepted += 1
            pos += accepted
            llm._ctx.kv_cache_seq_rm(-1, pos, -1)  # drop the rejected part of the draft
            nxt = self._choice(logits[accepted], out)
            if len(out) >= max_tokens or nxt == eos or (stop_b in vocab.detokenize([nxt]) and out):
                break
            out.append(nxt)
            ctx.append(nxt)
            if len(out) >= max_tokens:
                llm._ctx.kv_cache_seq_rm(-1, pos, -1)
                break
            draft = self._until_stop(self._draft(ctx), stop_b)[: max_tokens - len(out)]
            logits = self._decode([nxt, *draft], pos, n_logits=len(draft) + 1)
            pos += 1
        return out
