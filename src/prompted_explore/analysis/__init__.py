"""Analysis of MLflow runs: Table I, per-level breakdowns (figures and reproduce-table come with issue 5)."""
