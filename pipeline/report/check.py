"""What a reviewer's browser needs of reports/report.html, checked without one: every in-page
link lands on an element, every embedded image decodes, every linked file exists, and the
page opens with the claims and the ledger.

Parsed with the standard library's HTMLParser and the images decoded with matplotlib (both
already dependencies); a headless browser would also run scripts and lay out the page, but
the report has no scripts and its layout is static CSS.
"""

from __future__ import annotations

import base64
import binascii
import io
from html.parser import HTMLParser
from pathlib import Path

import matplotlib.image

FIRST_SECTIONS = ("claims", "ledger")  # the first h2 sections a reviewer sees, in order


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.ids: set[str] = set()
        self.links: list[str] = []
        self.images: list[str] = []
        self.sections: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        found = dict(attrs)
        if found.get("id"):
            self.ids.add(found["id"])
        if tag == "a" and found.get("href"):
            self.links.append(found["href"])
        if tag == "img" and found.get("src"):
            self.images.append(found["src"])
        if tag == "h2" and found.get("id"):
            self.sections.append(found["id"])


def _image_problem(source: str, folder: Path) -> str | None:
    if not source.startswith("data:"):
        return None if (folder / source).is_file() else f"image {source}: no such file"
    header, _, payload = source.partition(",")
    try:
        matplotlib.image.imread(io.BytesIO(base64.b64decode(payload, validate=True)))
    except (binascii.Error, ValueError, OSError, SyntaxError) as err:
        return f"image {header}: does not decode ({err})"
    return None


def problems(page: Path) -> list[str]:
    """Everything on the page a reader would find broken; empty when nothing is."""
    parser = _Page()
    parser.feed(Path(page).read_text(encoding="utf-8"))
    found = []
    for link in parser.links:
        if link.startswith("#"):
            if link[1:] not in parser.ids:
                found.append(f"link {link}: no element has that id")
        elif "://" not in link and not (page.parent / link).exists():
            found.append(f"link {link}: no such file beside the page")
    found += [p for p in (_image_problem(s, page.parent) for s in parser.images) if p]
    if tuple(parser.sections[: len(FIRST_SECTIONS)]) != FIRST_SECTIONS:
        found.append(
            f"the page opens with sections {parser.sections[:2]}; expected {list(FIRST_SECTIONS)}"
        )
    return found
