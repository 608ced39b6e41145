"""Policy evaluation over seeded or file-defined scenes (never calls an LLM)."""
