"""Prompt-lookup decoding on the real embedded model: same answers as plain greedy decoding, in
fewer forward passes; its draft policy on token lists (no model needed)."""

import numpy as np
import pytest

from prompted_explore.envs.scene import LEVELS
from prompted_explore.guidance.embedded import flatten, model_path
from prompted_explore.guidance.embedded.lookup_decoding import LookupGenerator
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
    from llama_cpp import Llama

    model = Llama(model_path=str(model_path()), n_ctx=2048, n_threads=2, n_threads_batch=2, n_batch=512, seed=0,
                  verbose=False)
    yield model
    model.close()


@pytest.fixture(scope="module")
def prompts(env):
    tpl = PromptTemplate.load("compact_v1")
    return [flatten(tpl.messages(env.reset(seed=20 + i, options={"occlusion": lv})[1]["abstraction"]))
            for lv in LEVELS for i in range(2)]


def test_drafted_answers_equal_plain_greedy_in_two_passes(llm, prompts):
    plain = LookupGenerator(llm, max_draft=0, opening_ngram=0)
    lookup = LookupGenerator(llm)
    equal, passes = 0, []
    for prompt in prompts:
        want, _, n_plain = plain.generate(prompt, 64)
        lookup.cached = list(plain.cached)  # the KV cache now holds the plain run's tokens
        lookup.passes = 0
        got, _, n_out = lookup.generate(prompt, 64)
        plain.cached = list(lookup.cached)
        equal += got == want
        passes.append(lookup.passes)
        assert n_plain > 20 and want.strip().startswith("{")
    # llama.cpp's float rounding depends on the batch shape, so a near-tie may flip (measured: 29-30 of 30)
    assert equal >= len(prompts) - 1
    assert np.median(passes) <= 3  # prompt + opening, then the copied candidate: two passes each


@pytest.fixture(scope="module")
def chats(env):
    tpl = PromptTemplate.load("compact_v1")
    return [tpl.messages(env.reset(seed=700 + i, options={"occlusion": lv})[1]["abstraction"]) for lv in LEVELS
            for i in range(2)]


def _ask(gen: LookupGenerator, chat: list[dict]) -> tuple[str, bytes]:
    text, _, _ = gen.generate(flatten(chat), 64, static=flatten(chat[:-1]))
    return text, gen.first_logits.tobytes()


def test_an_answer_is_a_function_of_its_prompt_alone(llm, chats):
    """The same prompt gives the same answer and bit-equal first-pass logits whatever was asked before
    it (a fresh context, after the other prompts, in reversed order). The KV cache keeps only the
    static prefix, evaluated alone: before, the longest prefix shared with the previous prompt was
    reused, and its batch split changed the rounding (first-pass logits up to 0.9 apart)."""
    gen = LookupGenerator(llm)
    gen.keep_first_logits = True
    alone = []
    for chat in chats:
        gen.invalidate()  # nothing in the KV cache: this prompt alone
        alone.append(_ask(gen, chat))
    in_order = [_ask(gen, chat) for chat in chats]
    reverse = [_ask(gen, chat) for chat in reversed(chats)][::-1]
    assert all(a[0].strip().startswith("{") for a in alone)
    assert in_order == alone and reverse == alone
    assert len({a[1] for a in alone}) == len(chats)  # the logits do tell the prompts apart


def test_the_thread_count_changes_no_logits(chats):
    """One thread (a job of a two-job sweep on two cores) and two (a lone run): the same logits, bit for
    bit (measured here: 9 of 9 prompts), so the thread share a sweep gives a job is no part of a result."""
    from llama_cpp import Llama

    got = {}
    for threads in (1, 2):
        model = Llama(model_path=str(model_path()), n_ctx=2048, n_threads=threads, n_threads_batch=threads,
                      n_batch=512, seed=0, verbose=False)
        gen = LookupGenerator(model)
        gen.keep_first_logits = True
        got[threads] = [_ask(gen, chat) for chat in chats[:3]]
        model.close()
    assert got[1] == got[2]


def test_a_static_text_that_is_not_a_token_prefix_evaluates_the_whole_prompt(llm, chats):
    gen = LookupGenerator(llm)
    gen.keep_first_logits = True
    prompt = flatten(chats[0])
    static = flatten(chats[0][:-1])
    cut = static[: static.rindex(" ") + 2]  # ends inside a word: its tokens are not the prompt's
    fixed = llm.tokenize(cut.encode(), add_bos=True, special=False)
    assert llm.tokenize(prompt.encode(), add_bos=True, special=False)[: len(fixed)] != fixed
    want, _, _ = gen.generate(prompt, 64, static="")
    want_logits = gen.first_logits.tobytes()
    got, _, _ = gen.generate(prompt, 64, static=cut)
    assert (got, gen.first_logits.tobytes()) == (want, want_logits) and gen.cached == []
