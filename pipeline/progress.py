"""Progress of a long job on the console, while its log gets plain lines.

Rules run a step with its stderr in the job's log and file descriptor 3 open on the
console (`3>&2 2> {log}`), so a long step (a GA fit, the PyMC table) can draw a bar the
person at the terminal sees. Run by hand, without fd 3, the bar goes to stderr.
"""

from __future__ import annotations

import os
import sys
from typing import TextIO

from tqdm import tqdm

CONSOLE_FD = 3


def console() -> TextIO:
    """The console stream: fd 3 when the rule opened it, else stderr."""
    try:
        os.fstat(CONSOLE_FD)
    except OSError:
        return sys.stderr
    return os.fdopen(CONSOLE_FD, "w", buffering=1, closefd=False)


def bar(**options) -> tqdm:
    """A tqdm bar on the console (options as tqdm's); none when the console is not a
    terminal (a CI log), where the job's log lines say the same."""
    return tqdm(file=console(), dynamic_ncols=True, disable=None, **options)
