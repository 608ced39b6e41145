"""notebooks/analysis.ipynb executes top to bottom (a real Jupyter kernel) on a fixture store."""

from pathlib import Path

NOTEBOOK = Path(__file__).resolve().parents[1] / "notebooks" / "analysis.ipynb"


def test_analysis_notebook_executes(tmp_path, monkeypatch):
    import nbformat
    from nbclient import NotebookClient

    from fixture_store import build

    uri = f"sqlite:///{tmp_path}/fixture.db"
    build(uri)
    monkeypatch.setenv("PROMPTED_EXPLORE_TRACKING_URI", uri)
    monkeypatch.setenv("PROMPTED_EXPLORE_BUDGET", "quick")
    monkeypatch.setenv("PROMPTED_EXPLORE_NOTEBOOK_OUT", str(tmp_path / "figs"))
    nb = nbformat.read(NOTEBOOK, as_version=4)
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code")  # committed without outputs
    NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    text = "\n".join(o.get("text", "") + str(o.get("data", {}).get("text/markdown", ""))
                     for c in nb.cells if c.cell_type == "code" for o in c.outputs)
    assert "LLM+SAC + reward shaping | quick | 3 | 90.0 ± 24.8" in text  # Table I from the fixture, by hand (per budget)
    assert "| 1000 | 2 | 70.0 ± 254.1 |" in text  # the guidance-window row
    assert (tmp_path / "figs" / "time_to_success.png").stat().st_size > 1000
    assert (tmp_path / "figs" / "guidance_window.png").exists()
