"""A copy of the embedded GGUF whose vocabulary keeps only the tokens our prompts and answers use.

Why: Gemma 3 270M ties its output layer to its 262,144-token embedding table (Q8_0, 178 MB of the
253 MB file). Every forward pass reads that table and every logits row multiplies against all of
it — measured here ~15 ms per pass and ~2.7 ms per row of a ~0.35 s proposal. A proposal is JSON
made of digits, punctuation and a handful of words that all occur in the prompt, so a model whose
embedding table holds only those tokens (~9k rows) computes the same hidden states and the same
logits for them; its greedy choice is the full model's whenever that choice is a kept token, and
otherwise the best kept token (decoding constrained to the kept vocabulary, like a grammar that
admits only these tokens).

Prompts are tokenised by the full vocabulary and mapped to kept ids, so the model sees exactly the
tokens it would have seen; a prompt with a token outside the kept set raises
:class:`OutsideVocabulary` and the caller uses the full model for that call. The kept set is
derived deterministically from the proposer's prompt template (``PromptTemplate.vocabulary_text``: that
template alone, so another template cannot change its answers) plus every token made only of digits,
punctuation and whitespace, and the pruned file is cached under a name that hashes it.
"""

from __future__ import annotations

import hashlib
import os
import string
from collections.abc import Iterable
from pathlib import Path

import numpy as np

# tokens made only of these characters are kept whatever the prompt ('▁' is SentencePiece's space)
NUMERIC_CHARS = frozenset(string.digits + string.punctuation + " \t\n\r▁")
NORMAL = 1  # GGUF token type of an ordinary token; control, user-defined and byte tokens are all kept
CACHE_DIR_ENV = "PROMPTED_EXPLORE_MODEL_CACHE"
FORMAT_VERSION = 1  # bump when the kept set's rule or the file layout changes


class OutsideVocabulary(ValueError):
    """The text has a token that the pruned vocabulary does not keep."""


def kept_token_ids(tokens: list[str], types: np.ndarray, covered: Iterable[int]) -> np.ndarray:
    """Sorted ids to keep: every non-ordinary token, every numeric/punctuation token, ``covered``."""
    keep = np.asarray(types) != NORMAL
    keep |= np.fromiter((set(t) <= NUMERIC_CHARS for t in tokens), dtype=bool, count=len(tokens))
    keep[np.fromiter(covered, dtype=np.int64)] = True
    return np.nonzero(keep)[0]


def _reader(path: Path):
    import gguf

    return gguf.GGUFReader(str(path))


def vocabulary(path: Path) -> tuple[list[str], np.ndarray]:
    """Token texts and types of a GGUF file."""
    r = _reader(path)
    return r.fields["tokenizer.ggml.tokens"].contents(), np.asarray(r.fields["tokenizer.ggml.token_type"].contents())


def build_pruned_gguf(src: Path, dst: Path, keep: np.ndarray) -> None:
    """Write ``src`` with its vocabulary and token embedding table reduced to the rows in ``keep``.

    Quantised rows are independent (Q8_0 blocks run along the embedding dimension), so a row subset
    is a byte-exact subset; everything else is copied unchanged."""
    import gguf

    reader = _reader(src)
    keep = np.asarray(keep, dtype=np.int64)
    remap = np.full(len(reader.fields["tokenizer.ggml.tokens"].contents()), -1, dtype=np.int64)
    remap[keep] = np.arange(len(keep))
    arch = reader.fields["general.architecture"].contents()
    tmp = dst.with_name(dst.name + f".tmp{os.getpid()}")
    writer = gguf.GGUFWriter(str(tmp), arch)
    for field in reader.fields.values():
        if field.name == "general.architecture" or field.name.startswith("GGUF."):
            continue
        vtype = field.types[0]
        sub = field.types[-1] if vtype == gguf.GGUFValueType.ARRAY else None
        value = field.contents()
        if field.name in ("tokenizer.ggml.tokens", "tokenizer.ggml.scores", "tokenizer.ggml.token_type"):
            value = [value[i] for i in keep]
        elif field.name.startswith("tokenizer.ggml.") and field.name.endswith("_token_id"):
            if remap[value] < 0:
                raise ValueError(f"{field.name}={value} is not kept")
            value = int(remap[value])
        elif field.name.startswith("tokenizer.ggml.merges"):
            raise ValueError("BPE merges cannot be pruned; this works for SentencePiece vocabularies only")
        writer.add_key_value(field.name, value, vtype, sub_type=sub)
    datas = []
    for t in reader.tensors:
        data = t.data
        if t.name == "token_embd.weight":
            data = np.ascontiguousarray(data[keep])
        elif t.name == "output.weight":
            raise ValueError("untied output layer: not supported")
        writer.add_tensor_info(t.name, data.shape, data.dtype, data.nbytes, t.tensor_type)
        datas.append(data)
    writer.write_header_to_file()
    writer.write_kv_data_to_file()
    writer.write_ti_data_to_file()
    for data in datas:
        writer.write_tensor_data(data, tensor_endianess=reader.endianess)
    writer.close()
    os.replace(tmp, dst)


def cache_dir() -> Path:
    return Path(os.environ.get(CACHE_DIR_ENV) or Path.home() / ".cache" / "prompted_explore")


def cache_paths(src: Path, covered: np.ndarray) -> tuple[Path, Path]:
    """Where the pruned file and its kept ids live: named by the source file and the covered set."""
    h = hashlib.sha256(f"v{FORMAT_VERSION}:{src.name}:{src.stat().st_size}:".encode())
    h.update(np.unique(np.asarray(covered, dtype=np.int64)).tobytes())
    stem = f"{src.stem}.pruned-{h.hexdigest()[:12]}"
    return cache_dir() / f"{stem}.gguf", cache_dir() / f"{stem}.keep.npy"


def pruned_model(src: Path, covered: Iterable[int]) -> tuple[Path, np.ndarray]:
    """The pruned copy of ``src`` keeping ``covered`` (and the numeric tokens), and its kept ids.

    Built once per (file, covered set), atomically (concurrent sweep jobs may race), then reused."""
    covered = np.unique(np.fromiter(covered, dtype=np.int64))
    gguf_path, keep_path = cache_paths(src, covered)
    if gguf_path.exists() and keep_path.exists():
        return gguf_path, np.load(keep_path)
    gguf_path.parent.mkdir(parents=True, exist_ok=True)
    tokens, types = vocabulary(src)
    keep = kept_token_ids(tokens, types, covered)
    build_pruned_gguf(src, gguf_path, keep)
    tmp = keep_path.with_name(keep_path.name + f".tmp{os.getpid()}.npy")
    np.save(tmp, keep)
    os.replace(tmp, keep_path)
    return gguf_path, keep


def prepare(src: Path, texts: bytes) -> tuple[Path, PrunedVocabulary]:
    """The pruned copy of ``src`` covering ``texts`` and its id maps (loads ``src``'s vocabulary only)."""
    full = vocab_model(src)
    path, keep = pruned_model(src, full.tokenize(texts, add_bos=True, special=False))
    return path, PrunedVocabulary(full, keep)


def vocab_model(src: Path):
    """The original file's vocabulary alone, as llama.cpp loads it (``vocab_only``), without a llama context.

    Why not ``Llama(..., vocab_only=True)``: that also opens a context, and a vocabulary-only model has no
    hyper-parameters, so llama.cpp warns ``n_ctx_seq (512) > n_ctx_train (0) -- possible training context
    overflow`` on every run's terminal (the pruned copy keeps the model's context length, 32,768). ``Llama``'s
    own tokenize / detokenize / n_vocab / token_eos are these methods of this object, so the ids are the same."""
    import llama_cpp
    from llama_cpp._internals import LlamaModel

    from prompted_explore.guidance.embedded.model import quiet_llama_log

    quiet_llama_log()
    params = llama_cpp.llama_model_default_params()
    params.vocab_only = True
    return LlamaModel(path_model=str(src), params=params, verbose=False)


class PrunedVocabulary:
    """Tokenise with the full vocabulary, compute with the pruned model: id maps both ways."""

    def __init__(self, full, keep: np.ndarray) -> None:
        self.full = full  # the original file's vocabulary (vocab_model)
        self.keep = np.asarray(keep, dtype=np.int64)
        self.to_pruned = np.full(full.n_vocab(), -1, dtype=np.int64)
        self.to_pruned[self.keep] = np.arange(len(self.keep))

    def tokenize(self, text: bytes, add_bos: bool = True, special: bool = False) -> list[int]:
        ids = self.to_pruned[np.asarray(self.full.tokenize(text, add_bos=add_bos, special=special), dtype=np.int64)]
        if np.any(ids < 0):
            raise OutsideVocabulary("the prompt has tokens outside the pruned vocabulary")
        return ids.tolist()

    def detokenize(self, ids: list[int]) -> bytes:
        return self.full.detokenize(self.keep[np.asarray(ids, dtype=np.int64)].tolist(), special=False)

    def token_eos(self) -> int:
        return int(self.to_pruned[self.full.token_eos()])

    def close(self) -> None:
        self.full.close()
