# An *instruct* model behind any OpenAI-compatible chat endpoint (Ollama, vLLM, llama_cpp.server) through
# litellm's openai/ provider. No newline stop: a chat answer may begin with a newline, and the contract
# takes the first JSON object of the answer. A base model belongs on the text endpoint (proposer=openai_text).
# e.g. python -m llama_cpp.server --model <gguf> --port 8011, then proposer.api_base=http://127.0.0.1:8011/v1
kind: llm
model: openai/local-model
endpoint: chat             # chat (messages) | text (one flattened prompt: base models behind /v1/completions)
api_base: http://127.0.0.1:8011/v1
api_key_env: null          # name a variable here if the server wants a key
prompt: compact_v1
temperature: 0.0
max_tokens: 64
stop: null                 # max_tokens bounds the answer
timeout_s: 30
num_retries: 2
response_format: null      # json_schema sends {"type": "json_object", "schema": ...} (llama_cpp.server honours it)
max_calls: null
max_cost_usd: null
cache: true
