"""The report as a reviewer's browser shows it: reports/report.html opened in headless
Chromium (Debian's chromium-headless-shell, driven by Playwright) at a laptop's window size.
It must log no console error, decode every image, resolve every in-page link, and show the
claims' heading on the first screen; a screenshot of that screen is saved beside the page.

`pipeline.report.check` checks the same page without a browser; this one also lays it out.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

VIEWPORT = {"width": 1280, "height": 800}  # a laptop's first screen
BROWSERS = ("chromium-headless-shell", "chromium")
FIRST_HEADING = "claims"

_BROKEN_IMAGES = """Array.from(document.images)
  .filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.alt || i.src.slice(0, 60))"""
_UNRESOLVED_LINKS = """Array.from(document.querySelectorAll('a[href^="#"]'))
  .map(a => a.getAttribute('href'))
  .filter(h => !document.getElementById(decodeURIComponent(h.slice(1))))"""
_FIRST_HEADING = """(() => { const h = document.querySelector('h2');
  return h ? [h.id, h.getBoundingClientRect().top] : [null, null]; })()"""


@dataclass(frozen=True)
class BrowserCheck:
    problems: list[str]
    images: int
    first_heading_top: float | None


def browser() -> str | None:
    """The path of a headless Chromium on this machine, or None."""
    return next((found for name in BROWSERS if (found := shutil.which(name))), None)


def check_in_browser(page: Path, screenshot: Path, executable: str) -> BrowserCheck:
    """Open the page, collect what a reader would find broken, save the first screen."""
    from playwright.sync_api import sync_playwright  # a dev tool: only this check needs it

    problems: list[str] = []
    with sync_playwright() as playwright:
        chromium = playwright.chromium.launch(executable_path=executable, args=["--no-sandbox"])
        tab = chromium.new_page(viewport=VIEWPORT)
        tab.on(
            "console",
            lambda m: problems.append(f"console error: {m.text}") if m.type == "error" else None,
        )
        tab.on("pageerror", lambda e: problems.append(f"script error: {e}"))
        tab.goto(Path(page).resolve().as_uri())
        problems += [f"image {i}: does not decode" for i in tab.evaluate(_BROKEN_IMAGES)]
        problems += [f"link {h}: no element has that id" for h in tab.evaluate(_UNRESOLVED_LINKS)]
        heading, top = tab.evaluate(_FIRST_HEADING)
        if heading != FIRST_HEADING:
            problems.append(f"the first section is {heading!r}; expected {FIRST_HEADING!r}")
        elif top >= VIEWPORT["height"]:
            problems.append(
                f"the claims begin {top:.0f} px down, below a {VIEWPORT['height']} px first screen"
            )
        images = tab.evaluate("document.images.length")
        Path(screenshot).parent.mkdir(parents=True, exist_ok=True)
        tab.screenshot(path=str(screenshot))
        chromium.close()
    return BrowserCheck(problems, int(images), top)
