# Embedded default: Gemma 3 270M in-process (llama-cpp-python) through litellm's custom provider.
# No key, no server. Greedy decoding with prompt-lookup drafting over a pruned vocabulary, the answer's keys
# constrained to the primitive u selected (chosen on experiments/eval_proposer.py, README); the compact prompt.
kind: llm
model: embedded/gemma-3-270m
endpoint: chat             # chat (messages) | text (one flattened prompt: base models behind /v1/completions)
api_base: null
api_key_env: null
prompt: compact_v1
temperature: 0.0
max_tokens: 64
stop: ["\n"]
timeout_s: 30
num_retries: 0
response_format: null      # json_schema: grammar-constrained decoding (measured ~2-3x slower here)
max_calls: null            # call budget per run (null: unlimited)
max_cost_usd: null         # cost budget per run
cache: true                # SQLite proposal cache under the run's output folder
embedded:
  n_threads: auto          # the cores the machine's other jobs leave, call by call (core/cpu_share): every core alone, cores / running jobs beside others; answers do not depend on it (docs/reproducibility.md); threads per call in proposals.jsonl
  n_ctx: 2048
  prompt_lookup: true
  pruned_vocab: true       # greedy answers from a copy whose vocabulary keeps only our prompts' tokens (guidance/embedded/pruned_vocab.py)
  key_constraint: true     # after "u", only that primitive's keys (guidance/embedded/lookup_decoding.KeyConstraint); numbers untouched
