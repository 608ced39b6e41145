"""Greedy generation with prompt-lookup drafting on llama-cpp-python's low-level API.

A proposal mostly copies numbers that are already in the prompt. After each token the latest
occurrence in the context of the longest recent n-gram proposes the tokens that followed it; the
whole draft is verified in one forward pass (logits only for those positions), and the longest
prefix that matches the model's own greedy choices is kept. The output is what plain greedy decoding
produces — only faster — up to llama.cpp's float rounding, which depends on the batch shape
(measured: 30 of 30 answers equal to plain greedy decoding; one of 30 flipped under a different
draft schedule). The static prompt prefix stays in the KV cache across calls.

(llama-cpp-python's ``LlamaPromptLookupDecoding`` drafts from the *first* match — here a few-shot
example, usually wrong — and needs ``logits_all``, which computes the 262k-way output layer for
every prompt token; measured slower than plain decoding for this model.)
"""

from __future__ import annotations

import numpy as np


class LookupGenerator:
    def __init__(self, llm, max_ngram: int = 8, max_draft: int = 16) -> None:
        self.llm = llm
        self.max_ngram = max_ngram
        self.max_draft = max_draft
        self.cached: list[int] = []  # tokens whose keys/values are in the KV cache, in order
        self.n_vocab = llm.n_vocab()

    def invalidate(self) -> None:
        self.cached = []

    def _decode(self, tokens: list[int], pos: int, all_logits: bool) -> np.ndarray:
        llm = self.llm
        out = None
        n_batch = llm.n_batch
        for i in range(0, len(tokens), n_batch):
            chunk = tokens[i : i + n_batch]
            last = i + n_batch >= len(tokens)
            llm._batch.set_batch(chunk, n_past=pos + i, logits_all=all_logits and last)
            llm._ctx.decode(llm._batch)
            if last:
                rows = len(chunk) if all_logits else 1
                out = np.ctypeslib.as_array(llm._ctx.get_logits(), shape=(rows * self.n_vocab,)).reshape(rows, self.n_vocab)
        return out

    def _draft(self, ctx: list[int]) -> list[int]:
        arr = np.asarray(ctx, dtype=np.int64)
        n = len(arr)
        for size in range(min(self.max_ngram, n - 1), 0, -1):
            tail = arr[n - size :]
            windows = np.lib.stride_tricks.sliding_window_view(arr[: n - 1], size)
            hits = np.nonzero(np.all(windows == tail, axis=1))[0]
            if len(hits):
                start = int(hits[-1]) + size  # the latest occurrence: the scene, not an example
                return arr[start : start + self.max_draft].tolist()
        return []

    def generate(self, prompt: str, max_tokens: int, stop: str = "\n") -> tuple[str, int, int]:
        """Greedy continuation of ``prompt`` up to ``stop`` (excluded); returns (text, n_prompt, n_out)."""
        llm = self.llm
        tokens = llm.tokenize(prompt.encode("utf-8"), add_bos=True, special=False)
        common = 0
        for a, b in zip(self.cached, tokens):
            if a != b:
                break
            common += 1
        common = min(common, len(tokens) - 1)  # re-evaluate at least the last token for its logits
        llm._ctx.kv_cache_seq_rm(-1, common, -1)
        logits = self._decode(tokens[common:], common, all_logits=False)
        pos = len(tokens)
        ctx = list(tokens)
        nxt = int(np.argmax(logits[-1]))
        out: list[int] = []
        eos = llm.token_eos()
        text = b""
        while len(out) < max_tokens:
            if nxt == eos:
                break
            piece = llm.detokenize([nxt])
            if stop.encode() in piece and out:
                break
            out.append(nxt)
            ctx.append(nxt)
            text += piece
            if len(out) >= max_tokens:
                break
            draft = self._draft(ctx)[: max(0, max_tokens - len(out))]
            logits = self._decode([nxt, *draft], pos, all_logits=True)
            preds = np.argmax(logits, axis=1)
            accepted = 0
            stopped = False
            while accepted < len(draft) and int(preds[accepted]) == draft[accepted]:
                tok = draft[accepted]
                piece = llm.detokenize([tok])
                if tok == eos or stop.encode() in piece:
                    stopped = True
                    break
                out.append(tok)
                ctx.append(tok)
                text += piece
                accepted += 1
            pos += 1 + accepted
            llm._ctx.kv_cache_seq_rm(-1, pos, -1)
            if stopped:
                break
            nxt = int(preds[accepted])
        self.cached = ctx[:pos]
        return text.decode("utf-8", errors="ignore"), len(tokens), len(out)
