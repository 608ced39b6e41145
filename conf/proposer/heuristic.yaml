# Geometric push-then-grasp rule (no LLM): is it the LLM, or any structured prior?
kind: heuristic
