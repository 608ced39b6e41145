"""The front page stays one screen and every relative link in the docs resolves (issue 44.3): the README at most
12,000 bytes and 150 lines, with the set-up commands and Table I within its first 40 lines; a link in the README,
docs/ or a current results folder's README that names a file of the repository names one that exists."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def pages() -> list[Path]:
    results = ROOT / "experiments" / "results"
    current = [p for p in results.rglob("README.md") if "archive" not in p.relative_to(results).parts]
    return [README, *sorted((ROOT / "docs").glob("*.md")), *sorted(current), *sorted((ROOT / "experiments" / "protocols").glob("*.md"))]


def broken_links(page: Path, root: Path = ROOT) -> list[str]:
    """Relative links of ``page`` whose file is missing (anchors and web addresses are not followed)."""
    bad = []
    for target in LINK.findall(page.read_text()):
        if re.match(r"^[a-z]+:", target) or target.startswith("#"):
            continue
        path = target.split("#", 1)[0]
        if path and not (page.parent / path).exists():
            bad.append(f"{page.relative_to(root)}: {target}")
    return bad


def test_readme_is_one_screen():
    text = README.read_text()
    assert len(text.encode()) <= 12_000, f"README.md is {len(text.encode()):,} bytes"
    assert len(text.splitlines()) <= 150


def test_readme_opens_with_the_commands_and_table_one():
    head = "\n".join(README.read_text().splitlines()[:40])
    assert "make train" in head and "make test" in head
    for row in ("LLM+SAC + reward shaping", "LLM+SAC + PPO gate", "SAC + reward shaping, unguided",
                "guided by the heuristic", "heuristic policy (no learning)"):
        assert row in head, row
    assert "89.5" in head and "78.5" in head and "68.0" in head  # the paper's three rows beside ours


def test_every_relative_link_resolves():
    bad = [b for page in pages() for b in broken_links(page)]
    assert not bad, "\n".join(bad)


def test_the_link_check_sees_a_missing_file(tmp_path):
    page = tmp_path / "p.md"
    (tmp_path / "there.md").write_text("x")
    page.write_text("[a](there.md) [b](missing.md#x) [c](https://example.org) [d](#anchor) [e](there.md#y)")
    assert broken_links(page, tmp_path) == ["p.md: missing.md#x"]


NUMBER = re.compile(r"\d[\d,]*\.\d+")


def _tables_text(folders: list[Path]) -> str:
    """The committed tables of these folders (every .md but READMEs: the files make tables rebuilds), commas dropped."""
    text = "".join(p.read_text() for f in folders for p in sorted(f.glob("*.md")) if p.name != "README.md")
    return text.replace(",", "")


def _section(text: str, start: str, end: str) -> str:
    return text[text.index(start):text.index(end)]


def test_readme_numbers_come_from_the_tables_it_links():
    """Every decimal number of the README's Table I and findings is in a committed table of the folder its line links
    (tables that tests/test_tables.py rebuilds from the run records), so no README number is typed by hand."""
    text = README.read_text()
    table = _section(text, "## Table I", "## What was found")
    results = ROOT / "experiments" / "results"
    have = _tables_text([results / "table1"])
    missing = [n for n in NUMBER.findall(table) if n.replace(",", "") not in have]
    for line in _section(text, "## What was found", "Every row").splitlines():
        if not line.startswith("- "):
            continue
        folders = [(ROOT / t).parent for t in LINK.findall(line) if t.startswith("experiments/results/")]
        assert folders, f"a finding without a results folder: {line[:60]}"
        have = _tables_text(folders)
        missing += [f"{n} ({line[2:40]}...)" for n in NUMBER.findall(line) if n.replace(",", "") not in have]
    assert not missing, missing
