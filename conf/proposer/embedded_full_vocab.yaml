# Embedded Gemma on its full 262k-token vocabulary: plain greedy decoding of the unpruned model, for
# comparison with embedded.yaml (the default, pruned vocabulary: same answers in ~all scenes, faster).
kind: llm
model: embedded/gemma-3-270m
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
  n_threads: 2
  n_ctx: 2048
  prompt_lookup: true
  pruned_vocab: false
  key_constraint: true     # as the default: the two differ only in the vocabulary
