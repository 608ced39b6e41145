# The attribution arm "the LLM without ready answers" (issue 25.3) with a grammar-constrained answer: the prompt of
# embedded_no_candidates (full_v1: xi(s) as JSON, the primitives' schema, no candidates, no rule, no examples) and
# the decoding of embedded_json_schema (the contract's JSON schema as a grammar: every answer parses), so its
# validity is the validator's verdict on what the model chose, not on whether it wrote JSON.
#   python experiments/eval_proposer.py --proposers embedded_no_candidates_json_schema --per-level 5
defaults:
  - embedded_no_candidates
  - _self_
stop: null
response_format: json_schema
embedded:
  key_constraint: false
timeout_s: 120  # token-by-token sampling through llama-cpp-python's grammar on a ~1,300-token prompt: tens of seconds
