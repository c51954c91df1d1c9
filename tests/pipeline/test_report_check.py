"""The report check finds what a reader would find broken: a dead link, an image that does
not decode, a missing animation, a page that does not open with the claims."""

import base64
import io

import matplotlib.image
import numpy as np

from pipeline.report.check import problems


def png_uri() -> str:
    buffer = io.BytesIO()
    matplotlib.image.imsave(buffer, np.zeros((2, 2)), format="png")
    return "data:image/png;base64," + base64.b64encode(buffer.getvalue()).decode()


def page(body: str) -> str:
    return f'<html><body><h2 id="claims">C</h2><h2 id="ledger">L</h2>{body}</body></html>'


def test_a_sound_page_has_no_problems(tmp_path):
    (tmp_path / "figures").mkdir()
    (tmp_path / "figures" / "anim.gif").write_bytes(b"GIF89a")
    path = tmp_path / "report.html"
    path.write_text(
        page(f'<a href="#t1">T</a><div id="t1"><img src="{png_uri()}"></div>'
             '<a href="figures/anim.gif">anim</a>')
    )  # fmt: skip
    assert problems(path) == []


def test_each_broken_part_is_named(tmp_path):
    path = tmp_path / "report.html"
    broken = "data:image/png;base64," + base64.b64encode(b"not a png").decode()
    path.write_text(
        '<html><h2 id="ledger">L</h2><a href="#nowhere">x</a>'
        f'<img src="{broken}"><a href="figures/missing.gif">m</a></html>'
    )
    found = problems(path)
    assert any("link #nowhere: no element has that id" in p for p in found)
    assert any("does not decode" in p for p in found)
    assert any("link figures/missing.gif: no such file" in p for p in found)
    assert any("expected ['claims', 'ledger']" in p for p in found)
