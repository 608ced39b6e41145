"""MLflow's dashboard as a user sees it, in headless Chromium: the runs table of the experiment with a
sweep's children under their parent and the columns the sweep varies, and the comparison of one metric
across runs. Used by the browser tests and ``experiments/dashboard_screenshot.py`` (docs/dashboard.md).

Debian's ``chromium`` is driven through Python ``playwright`` (the dev extra); no browser is downloaded.
The UI of MLflow 3.18 opens an experiment on its GenAI (traces) page unless the URL or the browser's
last choice says "Model training" (see tracking.mlflow_store.EXPERIMENT_KIND), so every link here
carries ``workflowType=machine_learning``. The selectors below are MLflow 3.18's; a newer UI that moves
them fails the browser tests, which is what they are for.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
import urllib.parse
from collections.abc import Iterator
from contextlib import contextmanager

MODEL_TRAINING = "workflowType=machine_learning"
# Chromium on a closed network: without the background-networking flags it keeps opening connections
# to Google services that are refused many at a time; a fresh profile per session.
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
TIMEOUT_MS = 120_000  # the UI's first load takes tens of seconds on two busy cores
# (group in MLflow's column selector, name): what a T_guide x seed sweep varies and what tells runs apart
SWEEP_COLUMNS = (("Tags", "method"), ("Tags", "seed"), ("Parameters", "guidance.t_guide"))
COLUMN_ID = {"Tags": "tags", "Parameters": "params", "Metrics": "metrics"}


def chromium_path() -> str:
    """Debian's chromium (``make install`` installs it); ``CHROMIUM=/path`` for another build."""
    return os.environ.get("CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"


def runs_page_url(ui: str, experiment_id: str) -> str:
    """The experiment's runs table (not the GenAI overview MLflow 3.18 opens by default)."""
    return f"{ui.rstrip('/')}/#/experiments/{experiment_id}?{MODEL_TRAINING}"


def metric_page_url(ui: str, experiment_id: str, run_ids: list[str], metric: str) -> str:
    """MLflow's comparison of ``metric`` across ``run_ids``: one line per run over env steps."""
    q = urllib.parse.quote
    return (f"{ui.rstrip('/')}/#/metric?runs={q(json.dumps(run_ids))}&metric={q(json.dumps(metric))}"
            f"&experiments={q(json.dumps([experiment_id]))}&plot_metric_keys={q(json.dumps([metric]))}"
            f"&x_axis=step&{MODEL_TRAINING}")


@contextmanager
def browser_page(width: int = 2200, height: int = 1000) -> Iterator:
    """A playwright page in headless Debian chromium with a fresh profile, closed at the end. Wide:
    the runs table renders only the columns that fit (column virtualisation)."""
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory(prefix="chromium-profile-") as profile, sync_playwright() as pw:
        context = pw.chromium.launch_persistent_context(
            profile, executable_path=chromium_path(), headless=True, args=CHROMIUM_ARGS,
            viewport={"width": width, "height": height})
        try:
            context.set_default_timeout(TIMEOUT_MS)
            yield context.pages[0] if context.pages else context.new_page()
        finally:
            context.close()


def close_assistant(page) -> None:
    """MLflow 3.18 opens its Assistant chat panel on the first visit; it covers a third of the page."""
    close = page.locator("[data-assistant-ui] button[aria-label=Close]")
    if close.count() and close.first.is_visible():
        close.first.click()


def landing(page, ui: str, experiment_id: str) -> str:
    """Open the experiment's link; returns "runs" when it shows the runs table, "genai" when MLflow's
    traces onboarding ("Send your first trace") came up instead."""
    page.goto(runs_page_url(ui, experiment_id))
    genai = page.get_by_text(re.compile("Send your first trace"))
    table = page.locator("[role=grid] [role=row][row-id]")
    table.or_(genai).first.wait_for()
    close_assistant(page)
    return "runs" if table.count() and not genai.count() else "genai"


def choose_columns(page, columns=SWEEP_COLUMNS) -> None:
    """Tick each (group, name) in MLflow's column selector, as a user does: search, tick, close."""
    page.get_by_role("button", name="Columns").click()
    box = page.get_by_placeholder("Search columns")
    nodes = page.get_by_test_id("column-selector-tree").locator(".du-bois-light-tree-treenode")
    for group, name in columns:
        box.fill(name)
        head = nodes.filter(has_text=re.compile(rf"^{group} \(\d+\)$"))
        head.wait_for()
        if "switcher-close" in (head.get_attribute("class") or ""):  # a group the search left folded
            head.locator(".du-bois-light-tree-switcher").click()
        nodes.filter(has_text=re.compile(rf"^{re.escape(name)}$")).first.wait_for()
        texts = nodes.evaluate_all("ns => ns.map(n => n.textContent.trim())")
        start = next(i for i, t in enumerate(texts) if re.match(rf"{group} \(\d+\)$", t))
        index = next(i for i, t in enumerate(texts) if i > start and t == name)  # the name may be in two groups
        nodes.nth(index).locator(".du-bois-light-tree-checkbox").click()
    page.keyboard.press("Escape")


def expand_run(page, run_id: str) -> None:
    """Unfold a parent run's children (the +/- button in front of its name)."""
    cell = page.locator(f"[role=row][row-id='{run_id}'] [col-id='attributes.`Run Name`']")
    cell.locator("button").first.click()


def column_id(group: str, name: str) -> str:
    return f"{COLUMN_ID[group]}.`{name}`"


def table_rows(page, columns=SWEEP_COLUMNS) -> list[dict]:
    """The rows of the runs table as shown, top to bottom: run id, name and the ``columns``' cells."""
    ids = [column_id(g, n) for g, n in columns]
    return page.evaluate(
        """ids => {
          const rows = {};
          for (const r of document.querySelectorAll("[role=grid] [role=row][row-id]")) {
            const row = rows[r.getAttribute("row-id")] ||= {run_id: r.getAttribute("row-id"), index: +r.getAttribute("row-index")};
            for (const c of r.querySelectorAll("[col-id]")) {
              const id = c.getAttribute("col-id");
              if (id === "attributes.`Run Name`") row.name = (c.querySelector("a") || c).innerText.trim();
              if (ids.includes(id)) row[id] = c.innerText.trim();
            }
          }
          return Object.values(rows).sort((a, b) => a.index - b.index);
        }""", ids)


def open_runs_table(page, ui: str, experiment_id: str, parent_id: str, columns=SWEEP_COLUMNS) -> str:
    """The runs table with the sweep's columns and ``parent_id`` unfolded; returns the landing kind."""
    kind = landing(page, ui, experiment_id)
    if kind == "runs":
        choose_columns(page, columns)
        expand_run(page, parent_id)
    return kind


def open_metric_comparison(page, ui: str, experiment_id: str, run_ids: list[str], metric: str) -> dict:
    """MLflow's chart of ``metric`` for ``run_ids``; returns what it drew: ``legend`` (the run names it
    labels), ``vertices`` (points per drawn line; MLflow draws each run twice, the line and a faint
    unsmoothed copy, and only the lines are counted) and ``table`` (run name -> its "Latest" cell, e.g. "0.5 (step=120)")."""
    page.goto(metric_page_url(ui, experiment_id, run_ids, metric))
    page.locator(".js-plotly-plot .scatterlayer .trace .js-line").first.wait_for(state="attached")  # a flat line has no height
    close_assistant(page)
    page.get_by_role("cell", name=re.compile(r"step=")).first.wait_for()
    suffix = f" ({metric})"
    legend = [t.removesuffix(suffix) for t in page.get_by_text(suffix, exact=False).all_inner_texts() if t.endswith(suffix)]
    drawn = page.evaluate(
        """() => ({
          paths: [...document.querySelectorAll(".js-plotly-plot .scatterlayer .trace .js-line")]
            .filter(p => getComputedStyle(p).strokeOpacity === "1").map(p => p.getAttribute("d") || ""),
          table: [...document.querySelectorAll("table tbody tr")].map(
            tr => [...tr.querySelectorAll("td")].map(td => td.innerText.trim())).filter(c => c.length > 1 && c[0]),
        })""")
    return {"legend": legend, "vertices": sorted(len(re.findall(r"[ML]", d)) for d in drawn["paths"]),
            "table": {c[0]: c[1] for c in drawn["table"]}}


def main(argv=None) -> int:
    """Print the link to the experiment's runs table (``make mlflow-ui`` / ``make mlflow-server``)."""
    import argparse
    from pathlib import Path

    ap = argparse.ArgumentParser(description="the dashboard link of the project's experiment")
    ap.add_argument("--store", type=Path, required=True, help="the SQLite file the UI serves")
    ap.add_argument("--ui", default="http://127.0.0.1:5000")
    ap.add_argument("--experiment", default="prompted-explore")
    args = ap.parse_args(argv)
    exp = None
    if args.store.is_file():  # never create a store just to print a link
        from prompted_explore.tracking.mlflow_store import import_mlflow

        exp = import_mlflow().MlflowClient(tracking_uri=f"sqlite:///{args.store.resolve()}").get_experiment_by_name(args.experiment)
    if exp is None:
        print(f"runs table: {args.ui}/#/experiments (pick the experiment, then 'Model training' top left)")
    else:
        print(f"runs table: {runs_page_url(args.ui, exp.experiment_id)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
