# The paper's proposer: GPT-4o mini through litellm. Needs OPENAI_API_KEY (checked at start-up).
kind: llm
model: gpt-4o-mini
endpoint: chat             # chat (messages) | text (one flattened prompt: base models behind /v1/completions)
api_base: null
api_key_env: OPENAI_API_KEY
prompt: full_v1
temperature: 0.0
max_tokens: 80
stop: null
timeout_s: 20
num_retries: 3             # with backoff on rate limits / connection errors (needs tenacity)
response_format: json_object
max_calls: 6000            # at most one call per env step of a 5k-step window, plus slack
max_cost_usd: 2.0
cache: true
