"""Prompt-lookup decoding on the real embedded model: the answers of plain greedy decoding, bit for bit, in
fewer forward passes, on a build whose logits do not depend on batching; its draft policy on token lists
(no model needed)."""

import os

import numpy as np
import pytest

from prompted_explore.envs.scene import LEVELS
from prompted_explore.guidance.embedded import flatten, model_path
from prompted_explore.guidance.embedded.lookup_decoding import LookupGenerator
from prompted_explore.guidance.embedded.model import load_llama
from prompted_explore.guidance.prompt import PromptTemplate


class _Vocab:
    """Stand-in for the llama handle in the pure draft-policy tests: token i is the byte chr(i)."""

    def n_vocab(self):
        return 256

    def token_eos(self):
        return 0

    def detokenize(self, toks):
        return bytes(toks)


def _gen(**kw):
    return LookupGenerator(_Vocab(), **kw)


def test_opening_draft_is_what_every_earlier_occurrence_shares():
    text = b"Q:1\nA: {u:1,x}\nQ:2\nA: {u:0,y}\nQ:3\nA:"
    draft = bytes(_gen()._opening(list(text)))
    assert draft == b" {u:"  # the examples' shared opening, never one example's values


def test_opening_draft_needs_two_occurrences():
    assert _gen()._opening(list(b"xyz A: {u:1}\nA:")) == []


def test_draft_follows_the_latest_occurrence_and_ends_before_the_stop():
    g = _gen(ngram=4, max_draft=48)
    ctx = list(b'ex {"u":1,"x":5}\nscene {"u":1,"x":7}\nanswer {"u":1')
    draft = g._draft(ctx)
    assert bytes(draft).startswith(b',"x":7}')  # the scene (latest), not the example
    assert bytes(g._until_stop(draft, b"\n")) == b',"x":7}'


@pytest.fixture(scope="module")
def llm():
    model = load_llama(model_path(), 2048, 2, 0)
    yield model
    model.close()


@pytest.fixture(scope="module")
def prompts(env):
    tpl = PromptTemplate.load("compact_v1")
    return [flatten(tpl.messages(env.reset(seed=20 + i, options={"occlusion": lv})[1]["abstraction"]))
            for lv in LEVELS for i in range(2)]


def test_a_token_has_the_same_logits_alone_or_in_a_batch(llm, prompts):
    """The guarantee load_llama makes (model.batch_invariant): a prompt and its greedy answer evaluated in one pass give,
    row for row, the logits of one-token passes, bit for bit (with llamafile's sgemm on, 3 rows of 312 were)."""
    gen = LookupGenerator(llm, max_draft=0, opening_ngram=0)
    for prompt in prompts[:3]:
        tokens = llm.tokenize(prompt.encode(), add_bos=True, special=False)
        gen.invalidate()
        one_by_one, answer = [gen._decode(tokens, 0, 1)[0].copy()], []
        for _ in range(12):
            answer.append(int(np.argmax(one_by_one[-1])))
            one_by_one.append(gen._decode(answer[-1:], len(tokens) + len(answer) - 1, 1)[0].copy())
        gen.invalidate()
        batched = gen._decode(tokens + answer, 0, len(answer) + 1)
        assert all(np.array_equal(a, b) for a, b in zip(one_by_one, batched, strict=True))
    gen.invalidate()


def test_drafted_answers_are_plain_greedy_answers_in_two_passes(llm, prompts):
    plain = LookupGenerator(llm, max_draft=0, opening_ngram=0)
    lookup = LookupGenerator(llm)
    passes = []
    for prompt in prompts:
        plain.invalidate()
        want, _, n_plain = plain.generate(prompt, 64)
        lookup.invalidate()
        lookup.passes = 0
        got, _, n_out = lookup.generate(prompt, 64)
        assert got == want and n_plain > 20 and want.strip().startswith("{")
        passes.append(lookup.passes)
    assert np.median(passes) <= 3  # prompt + opening, then the copied candidate: two passes each


@pytest.fixture(scope="module")
def chats(env):
    tpl = PromptTemplate.load("compact_v1")
    return [tpl.messages(env.reset(seed=700 + i, options={"occlusion": lv})[1]["abstraction"]) for lv in LEVELS
            for i in range(2)]


def _ask(gen: LookupGenerator, chat: list[dict]) -> tuple[str, bytes]:
    text, _, _ = gen.generate(flatten(chat), 64)
    return text, gen.first_logits.tobytes()


def test_an_answer_is_a_function_of_its_prompt_alone(llm, chats):
    """The same prompt gives the same answer and bit-equal first-pass logits whatever was asked before
    it (a fresh context, after the other prompts, in reversed order, twice in a row), though each call
    reuses the KV prefix it shares with the previous prompt: the static text, more of the scene, or
    (asked twice) all but its last token."""
    gen = LookupGenerator(llm)
    gen.keep_first_logits = True
    alone = []
    for chat in chats:
        gen.invalidate()  # nothing in the KV cache: this prompt alone
        alone.append(_ask(gen, chat))
    in_order = [_ask(gen, chat) for chat in chats]
    reverse = [_ask(gen, chat) for chat in reversed(chats)][::-1]
    twice = [_ask(gen, chat) for chat in chats for _ in range(2)][1::2]
    assert all(a[0].strip().startswith("{") for a in alone)
    assert in_order == alone and reverse == alone and twice == alone
    assert len({a[1] for a in alone}) == len(chats)  # the logits do tell the prompts apart


def test_the_kv_cache_keeps_the_prompt_for_the_next_call(llm, chats):
    gen = LookupGenerator(llm)
    first, second = (llm.tokenize(flatten(c).encode(), add_bos=True, special=False) for c in chats[:2])
    gen.invalidate()
    gen.generate(flatten(chats[0]), 64)
    assert gen.cached == first
    shared = next(i for i, (a, b) in enumerate(zip(first, second)) if a != b)
    assert gen._reuse(second) == shared > 500  # the static text and the scene's opening
    assert gen.cached == first[:shared]


def test_the_thread_count_changes_no_logits(chats):
    """One thread (a job of a two-job sweep on two cores) and two (a lone run): the same logits, bit for
    bit (measured here: 9 of 9 prompts), so the thread share a sweep gives a job is no part of a result."""
    got = {}
    for threads in (1, 2):
        model = load_llama(model_path(), 2048, threads, 0)
        gen = LookupGenerator(model)
        gen.keep_first_logits = True
        got[threads] = [_ask(gen, chat) for chat in chats[:3]]
        model.close()
    assert got[1] == got[2]


def test_switching_threads_between_calls_changes_no_answer(chats):
    """A sweep's LLM job takes a freed core from its next call on (handler._fit_threads): one context whose thread
    count changes between calls, each call reusing a KV prefix computed at the other count, answers bit for bit
    (first-pass logits too) as one that stays at one thread."""
    from prompted_explore.guidance.embedded.model import set_threads

    model = load_llama(model_path(), 2048, 1, 0)
    gen = LookupGenerator(model)
    gen.keep_first_logits = True
    fixed = [_ask(gen, chat) for chat in chats[:4]]
    gen.invalidate()
    switched = []
    for i, chat in enumerate(chats[:4]):
        set_threads(model, 2 - i % 2)
        switched.append(_ask(gen, chat))
    assert model.n_threads == model.n_threads_batch == 1
    model.close()
    assert switched == fixed


def test_a_batching_dependent_build_is_refused(monkeypatch):
    from prompted_explore.guidance.embedded import model

    line = "CPU : SSE3 = 1 | AVX2 = 1 | F16C = 1 | FMA = 1 | LLAMAFILE = 1 | OPENMP = 1 | REPACK = 1 | "
    assert model.batch_dependent_features(line) == ["LLAMAFILE", "REPACK"]
    assert model.batch_dependent_features(line.replace("LLAMAFILE = 1", "LLAMAFILE = 0").replace(" REPACK = 1 |", "")) == []
    monkeypatch.setattr(model, "llama_cpu_features", lambda: line)
    with pytest.raises(RuntimeError, match="LLAMAFILE = 1, REPACK = 1.*make install"):
        model.load_llama(model_path(), 256, 1, 0)
    assert os.environ["GGML_CPU_TILED_MM"] == "0"  # set before any llama pass of the process
