"""Stage I: action proposals (LLM and non-LLM) for guided exploration."""
