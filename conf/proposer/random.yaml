# Uniform over the primitive space, validated like every proposal (no LLM).
kind: random
seed: 0
