"""The report in a real browser (headless Chromium through Playwright): console errors,
undecoded images, unresolved links and a first screen without the claims are found."""

import base64
import io

import matplotlib
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from pipeline.cli.main import main  # noqa: E402
from pipeline.report import browser as browser_module  # noqa: E402
from pipeline.report.browser import browser, check_in_browser  # noqa: E402

CHROMIUM = browser()
needs_browser = pytest.mark.skipif(
    CHROMIUM is None,
    reason="no headless Chromium: apt-get install chromium-headless-shell (make check-browser)",
)


def _png() -> str:
    fig, ax = plt.subplots(figsize=(1, 1))
    ax.plot([0, 1], [0, 1])
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    plt.close(fig)
    return base64.b64encode(buffer.getvalue()).decode()


def _page(tmp_path, body: str):
    path = tmp_path / "report.html"
    path.write_text(f"<!DOCTYPE html><html><body>{body}</body></html>", encoding="utf-8")
    return path


@needs_browser
def test_a_sound_page_passes_and_leaves_a_screenshot(tmp_path):
    page = _page(
        tmp_path,
        f'<h1>Report</h1><a href="#claims">claims</a><h2 id="claims">Claims</h2>'
        f'<img alt="fig" src="data:image/png;base64,{_png()}">',
    )
    found = check_in_browser(page, tmp_path / "shot.png", CHROMIUM)
    assert found.problems == [] and found.images == 1 and found.first_heading_top < 800
    assert (tmp_path / "shot.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@needs_browser
def test_what_a_reader_would_find_broken_is_named(tmp_path):
    page = _page(
        tmp_path,
        '<script>console.error("planted")</script><a href="#nowhere">x</a>'
        '<img alt="broken figure" src="data:image/png;base64,AAAA">'
        '<div style="height: 2000px"></div><h2 id="claims">Claims</h2>',
    )
    problems = check_in_browser(page, tmp_path / "shot.png", CHROMIUM).problems
    assert any("console error" in p for p in problems)
    assert "image broken figure: does not decode" in problems
    assert "link #nowhere: no element has that id" in problems
    assert any(p.startswith("the claims begin") and "below a 800 px" in p for p in problems)


def test_without_a_browser_the_check_says_it_was_skipped_and_why(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr("pipeline.cli.check_browser.browser", lambda: None)
    page = _page(tmp_path, "<h2 id='claims'>Claims</h2>")
    assert main(["check-browser", str(page), "--screenshot", str(tmp_path / "s.png")]) == 0
    out = capsys.readouterr().out
    assert "SKIPPED" in out and "chromium-headless-shell" in out
    assert browser_module.BROWSERS[0] == "chromium-headless-shell"
