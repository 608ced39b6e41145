# Embedded Gemma with JSON-schema-constrained decoding (llama.cpp grammar): the contract is enforced while sampling.
# Same model and prompt as embedded.yaml; slower (measured in the README).
kind: llm
model: embedded/gemma-3-270m
api_base: null
api_key_env: null
prompt: compact_v1
temperature: 0.0
max_tokens: 64
stop: null
timeout_s: 30
num_retries: 0
response_format: json_schema   # grammar-constrained decoding from the contract schema
max_calls: null            # call budget per run (null: unlimited)
max_cost_usd: null         # cost budget per run
cache: true                # SQLite proposal cache under the run's output folder
embedded:
  n_threads: 2
  n_ctx: 2048
  prompt_lookup: true
