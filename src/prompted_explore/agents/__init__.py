"""Learners: SAC with LLM-guided collection (objective untouched)."""
