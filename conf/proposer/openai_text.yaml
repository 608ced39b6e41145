# A *base* model behind an OpenAI-compatible server's text-completion endpoint (/v1/completions), through
# litellm's text-completion-openai/ provider: the few-shot prompt goes in as one text, exactly as the
# embedded model gets it (guidance/prompt.flatten), and the newline stop ends the answer. Use this for base
# models (the packaged Gemma 3 270M); a chat endpoint wraps the prompt in the model's chat template.
# e.g. python -m llama_cpp.server --model <gguf> --host 127.0.0.1 --port 8011, then proposer=openai_text
kind: llm
model: text-completion-openai/local-model
endpoint: text
api_base: http://127.0.0.1:8011/v1
api_key_env: null
prompt: compact_v1
temperature: 0.0
max_tokens: 64
stop: ["\n"]
timeout_s: 30
num_retries: 2
response_format: null
max_calls: null
max_cost_usd: null
cache: true
