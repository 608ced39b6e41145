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
