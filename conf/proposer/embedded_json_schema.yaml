# The embedded model with grammar-constrained decoding (the contract's JSON schema): every answer parses,
# ~10x slower here and the model then always grasps (README). The grammar path ignores the drafting options.
defaults:
  - embedded
  - _self_
stop: null
response_format: json_schema
embedded:
  key_constraint: false
