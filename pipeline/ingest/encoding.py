"""Text inputs in the encodings spreadsheets and lab software write, or a clear message.

UTF-8 (with or without a byte-order mark) and UTF-16 with its byte-order mark are read; any
other bytes are rejected with the file, the line and the byte that is not UTF-8, since a
Latin-1 or Windows-1252 file would otherwise be misread without a word. Written by hand
because the rule is three byte-order marks and a strict decode: no library is needed.
"""

from __future__ import annotations

import codecs
from pathlib import Path

from pipeline.errors import InputError

ACCEPTED = "UTF-8 (with or without a byte-order mark) or UTF-16 with a byte-order mark"
_BOMS = (
    (codecs.BOM_UTF8, "utf-8-sig"),
    (codecs.BOM_UTF16_LE, "utf-16"),
    (codecs.BOM_UTF16_BE, "utf-16"),
)


def read_text(path: Path) -> str:
    """The text of an input file, decoded by its byte-order mark or as strict UTF-8."""
    path = Path(path)
    if path.is_dir():
        raise InputError(f"{path}: is a directory; expected a file")
    try:
        data = path.read_bytes()
    except FileNotFoundError as err:
        raise InputError(f"{path}: file not found") from err
    encoding = next((name for bom, name in _BOMS if data.startswith(bom)), "utf-8")
    try:
        return data.decode(encoding)
    except UnicodeDecodeError as err:
        line = data[: err.start].count(b"\n") + 1
        raise InputError(
            f"{path}: line {line}, byte {err.start}: {data[err.start : err.start + 1]!r} is not "
            f"{encoding.upper()}; expected {ACCEPTED} (re-save the file as UTF-8)"
        ) from err
