"""The pruned-vocabulary copy of the embedded model: what it keeps, that the file is a byte-exact row
subset, that real scenes stay inside it and get the full model's answers, and that a prompt outside it
falls back to the full model through the litellm provider."""

import numpy as np
import pytest

from prompted_explore.envs.scene import LEVELS
from prompted_explore.guidance.embedded import flatten, model_path
from prompted_explore.guidance.embedded import pruned_vocab as pv
from prompted_explore.guidance.embedded.lookup_decoding import LookupGenerator
from prompted_explore.guidance.embedded.model import load_llama
from prompted_explore.guidance.prompt import PromptTemplate


def test_kept_ids_are_specials_numeric_tokens_and_the_covered_ones():
    tokens = ["<pad>", "▁the", "12", '":', "▁grasp", "x", "▁-0", "é"]
    types = np.array([3, 1, 1, 1, 1, 1, 1, 1])
    keep = pv.kept_token_ids(tokens, types, covered=[4])
    assert keep.tolist() == [0, 2, 3, 4, 6]  # not "▁the", "x" (letters, not covered) or "é"


@pytest.fixture(scope="module")
def full_vocab():
    from llama_cpp import Llama

    v = Llama(model_path=str(model_path()), vocab_only=True, verbose=False)
    yield v
    v.close()


@pytest.fixture(scope="module")
def pruned(full_vocab):
    covered = full_vocab.tokenize(PromptTemplate.load("compact_v1").vocabulary_text(), add_bos=True, special=False)
    return pv.pruned_model(model_path(), covered)


def test_pruned_file_is_a_row_subset_with_remapped_special_ids(pruned):
    import gguf

    path, keep = pruned
    src, dst = gguf.GGUFReader(str(model_path())), gguf.GGUFReader(str(path))
    src_emb = next(t for t in src.tensors if t.name == "token_embd.weight").data
    dst_emb = next(t for t in dst.tensors if t.name == "token_embd.weight").data
    assert dst_emb.shape == (len(keep), src_emb.shape[1])
    pick = np.linspace(0, len(keep) - 1, 50).astype(int)
    assert np.array_equal(np.asarray(dst_emb[pick]), np.asarray(src_emb[keep[pick]]))
    src_tokens = src.fields["tokenizer.ggml.tokens"].contents()
    dst_tokens = dst.fields["tokenizer.ggml.tokens"].contents()
    assert dst_tokens == [src_tokens[i] for i in keep]
    for key in ("bos", "eos", "unknown", "padding"):
        field = f"tokenizer.ggml.{key}_token_id"
        assert dst_tokens[dst.fields[field].contents()] == src_tokens[src.fields[field].contents()]
    other = [t.name for t in src.tensors if t.name != "token_embd.weight"]
    assert other == [t.name for t in dst.tensors if t.name != "token_embd.weight"]
    assert len(keep) < 20_000 < len(src_tokens)


@pytest.fixture(scope="module")
def models(pruned, full_vocab):
    path, keep = pruned
    small, big = load_llama(path, 2048, 2, 0), load_llama(model_path(), 2048, 2, 0)
    yield small, big, pv.PrunedVocabulary(full_vocab, keep)
    small.close()
    big.close()


def test_real_scenes_stay_inside_and_get_the_full_models_answers(models, env):
    small, big, vocab = models
    tpl = PromptTemplate.load("compact_v1")
    prompts = [flatten(tpl.messages(env.reset(seed=40 + i, options={"occlusion": lv})[1]["abstraction"]))
               for lv in LEVELS for i in range(3)]
    g_small, g_big = LookupGenerator(small, vocab=vocab), LookupGenerator(big)
    equal = 0
    for p in prompts:
        got, n_in, _ = g_small.generate(p, 64)  # raises OutsideVocabulary if a scene leaves the vocabulary
        want, n_in_full, _ = g_big.generate(p, 64)
        assert n_in == n_in_full  # the same tokens, mapped
        equal += got == want
        assert got.strip().startswith('{"u":')
    # on the batch-invariant build (make install) a kept token's logit does not depend on which other rows the
    # output matrix has, so the answer is the full model's whenever its choice lies in the kept set: every one
    # here, as in all 201 of bench_lookup_2026-12-17 (the earlier build flipped float near-ties)
    assert equal == len(prompts)


def test_a_prompt_outside_the_vocabulary_is_refused_before_touching_the_cache(models):
    small, _, vocab = models
    g = LookupGenerator(small, vocab=vocab)
    before = list(g.cached)
    with pytest.raises(pv.OutsideVocabulary):
        g.generate("The quick brown fox jumps over the lazy dog:", 8)
    assert g.cached == before


def test_provider_falls_back_to_the_full_model_outside_the_vocabulary(caplog):
    from prompted_explore.guidance import embedded

    litellm = embedded.import_litellm()
    handler = embedded.register(n_threads=2, n_ctx=2048, prompt_lookup=True, seed=0, pruned_vocab=True, key_constraint=False,
                                 prompt="compact_v1")
    before = handler.outside_vocab_calls
    msgs = [{"role": "user", "content": "Name of a big grey animal with a trunk: the"}]
    out = litellm.completion(model="embedded/gemma-3-270m", messages=msgs, temperature=0.0, max_tokens=6,
                             stop=["\n"], timeout=30)
    assert handler.outside_vocab_calls == before + 1
    assert handler._llm is not None  # the full model answered
    assert isinstance(out.choices[0].message.content, str) and out.usage.completion_tokens >= 1


def test_cached_files_are_named_by_the_covered_set(tmp_path, monkeypatch, pruned, full_vocab):
    path, _ = pruned
    covered = full_vocab.tokenize(PromptTemplate.load("compact_v1").vocabulary_text(), add_bos=True, special=False)
    assert pv.cache_paths(model_path(), np.asarray(covered))[0] == path and ".pruned-" in path.name
    monkeypatch.setenv(pv.CACHE_DIR_ENV, str(tmp_path))
    a = pv.cache_paths(model_path(), np.array([5, 7]))
    assert a == pv.cache_paths(model_path(), np.array([7, 5, 5]))  # a set: order and repeats do not matter
    other = pv.cache_paths(model_path(), np.array([5, 8]))
    assert a[0].parent == tmp_path and a[0].name.endswith(".gguf") and a[1].name.endswith(".keep.npy")
    assert a[0] != other[0] and a[1] != other[1]


def test_a_pruned_copy_that_cannot_be_prepared_leaves_the_full_model_answering(monkeypatch, caplog):
    from prompted_explore.guidance import embedded

    def broken(*_a, **_k):
        raise ValueError("truncated GGUF")

    monkeypatch.setattr(pv, "prepare", broken)
    handler = embedded.make_handler(n_threads=2, n_ctx=2048, prompt_lookup=True, seed=0, pruned_vocab=True,
                                    key_constraint=False, prompt="compact_v1")
    try:
        with caplog.at_level("WARNING"):
            text, n_in, n_out = handler._greedy("Count: 1, 2, 3,", 4)
        assert handler.pruned_failed and handler._llm is not None and n_in > 0 and n_out >= 1
        assert "truncated GGUF" in caplog.text and "using the full model" in caplog.text
        handler._greedy("Count: 4, 5, 6,", 4)  # later calls go straight to the full model
        assert caplog.text.count("cannot prepare") == 1
    finally:
        handler._llm.close()


def test_the_vocabulary_loads_without_a_context_warning_and_tokenizes_as_llama_does(capfd, full_vocab):
    """``vocab_model`` is the tokenizer ``Llama(vocab_only=True)`` uses, without the context that made llama.cpp
    print ``n_ctx_seq (512) > n_ctx_train (0)`` on every run's terminal; the pruned copy keeps the model's
    context length (the warning was never about it)."""
    import gguf

    capfd.readouterr()
    vocab = pv.vocab_model(model_path())
    err = capfd.readouterr().err
    assert "n_ctx_train" not in err and "overflow" not in err, err
    texts = [PromptTemplate.load("compact_v1").vocabulary_text(), b"Push the red block", bytes(range(32, 127))]
    for text in texts:
        for bos in (True, False):
            assert vocab.tokenize(text, add_bos=bos, special=False) == full_vocab.tokenize(text, add_bos=bos, special=False)
    ids = full_vocab.tokenize(texts[0], add_bos=True, special=False)
    assert vocab.detokenize(ids, special=False) == full_vocab.detokenize(ids)
    assert (vocab.n_vocab(), vocab.token_eos()) == (full_vocab.n_vocab(), full_vocab.token_eos())
    vocab.close()
    path, _ = pv.pruned_model(model_path(), ids)
    field = gguf.GGUFReader(str(path)).fields["gemma3.context_length"]
    assert int(field.contents()) == 32768


def test_llama_cpps_warnings_stay_off_the_terminal(capfd):
    """A context and a completion print none of llama.cpp's warnings (its Python callback reads ggml's warning level
    as an error: "llama_kv_cache_iswa: using full-size SWA cache" on every run's terminal); errors still show."""
    from prompted_explore.guidance.embedded import model as embedded_model

    capfd.readouterr()
    llama = load_llama(model_path(), 512, 1, 0)
    llama("Push the", max_tokens=2)
    err = capfd.readouterr().err
    assert "llama_" not in err and "SWA" not in err, err
    assert embedded_model._log_state["callback"] is not None
    llama.close()
