"""Command: open the report in headless Chromium and check what a reviewer sees
(`make check-browser` installs the browser first)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pipeline.errors import InputError
from pipeline.report.browser import browser, check_in_browser

INSTALL = "apt-get install chromium-headless-shell (or `sudo make check-browser`)"


def _check(args: argparse.Namespace) -> None:
    executable = browser()
    if executable is None:
        print(f"check-browser: SKIPPED, no headless Chromium on this machine; {INSTALL}")
        return
    found = check_in_browser(Path(args.page), Path(args.screenshot), executable)
    if found.problems:
        raise InputError(f"{args.page} in {executable}:\n" + "\n".join(found.problems))
    print(
        f"check-browser: {args.page} in {executable}: no console error, {found.images} images "
        f"decode, every in-page link resolves, the claims begin {found.first_heading_top:.0f} px "
        f"down the first screen; screenshot {args.screenshot}",
        file=sys.stdout,
    )


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "check-browser", help="the report in headless Chromium, as a reviewer sees it"
    )
    p.add_argument("page", help="reports/report.html")
    p.add_argument(
        "--screenshot", default="reports/first_screen.png", help="where the first screen goes"
    )
    p.set_defaults(func=_check)
