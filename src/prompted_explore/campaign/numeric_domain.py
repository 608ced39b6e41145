"""Which numeric domain each stored run belongs to, and which runs a reproduction counts by it.

A run's numbers are bit-reproducible only inside its numeric domain (``core.cpu_pin.numeric_domain``: the pin
level, the CPU vendor and, outside Intel, the ISA MKL picks): the same config on an Intel and an AMD machine is two
runs of one seed (docs/reproducibility.md, "On an AMD CPU"). The config hash names the config, not the machine, so a
store filled on two machines mixes domains in one row of Table I. Runs since a3938d7 tag their domain
(``runtime.numeric_domain``); earlier ones tag the pin level and the CPU model, from which an Intel run's domain
follows (MKL honours the pin on every Intel CPU with AVX2); an earlier AMD run's ISA branch was not recorded.

The default counts every domain and *reports* the mix (``domain_counts``, written to summary.md and runs.csv);
``current`` counts only runs of this machine's domain, so every other row is relaunched here — a decision of hours
on two cores, hence not the default.
"""

from __future__ import annotations

import pandas as pd

from prompted_explore.core.cpu_pin import numeric_domain

DOMAIN_TAG = "tags.runtime.numeric_domain"
CHOICES = ("any", "current")
UNRECORDED = "unrecorded"  # runs from before the pin's tags


def _column(runs: pd.DataFrame, name: str) -> pd.Series:
    return runs[name] if name in runs else pd.Series([None] * len(runs), index=runs.index, dtype=object)


def _derived(pin: str, model: str) -> str:
    """The domain of a run made before the tag, from its pin level and CPU model."""
    if not pin:
        return UNRECORDED
    if pin == "off":
        return f"off-{model}"
    if "intel" in model.lower():
        return f"{pin}-intel"
    if "amd" in model.lower():
        return f"{pin}-amd-{UNRECORDED}-isa"
    return f"{pin}-{model or UNRECORDED}"


def run_domains(runs: pd.DataFrame) -> pd.Series:
    """Each run's numeric domain: its tag, else derived from ``runtime.cpu_pin`` and ``runtime.cpu_model``."""
    pins = _column(runs, "tags.runtime.cpu_pin").fillna("").astype(str)
    models = _column(runs, "tags.runtime.cpu_model").fillna("").astype(str)
    derived = pd.Series([_derived(p, m) for p, m in zip(pins, models)], index=runs.index, dtype=object)
    tagged = _column(runs, DOMAIN_TAG)
    return tagged.where(tagged.notna() & tagged.astype(str).ne(""), derived)


def counted_runs(runs: pd.DataFrame, choice: str, domain: str | None = None) -> tuple[pd.DataFrame, int]:
    """The runs a reproduction counts, and how many of another numeric domain it left out."""
    if choice not in CHOICES:
        raise ValueError(f"numeric_domain={choice!r}: one of {CHOICES}")
    if choice == "any" or runs.empty:
        return runs, 0
    same = run_domains(runs).eq(domain or numeric_domain())
    return runs[same], int((~same).sum())


def domain_counts(runs: pd.DataFrame) -> pd.DataFrame:
    """Per method, how many counted runs come from each numeric domain (a row mixing domains says so)."""
    if runs.empty or "tags.method" not in runs:
        return pd.DataFrame(columns=["method", "numeric_domain", "runs"])
    frame = pd.DataFrame({"method": runs["tags.method"], "numeric_domain": run_domains(runs)})
    return frame.value_counts(["method", "numeric_domain"]).rename("runs").reset_index().sort_values(
        ["method", "numeric_domain"], ignore_index=True)


def domains_markdown(counts: pd.DataFrame) -> str:
    """The counts as a markdown table, with the sentence a reader needs."""
    lines = ["Each method's runs by numeric domain (`runtime.numeric_domain`, derived for runs made before the tag; "
             "bits repeat only inside a domain):", "", "| method | numeric domain | runs |", "|---|---|---|"]
    lines += [f"| {r.method} | {r.numeric_domain} | {r.runs} |" for r in counts.itertuples()]
    return "\n".join(lines)
