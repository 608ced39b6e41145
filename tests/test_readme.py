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
