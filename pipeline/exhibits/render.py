"""Render a built table as Markdown, LaTeX (booktabs) and CSV; the captions of exhibits.

Titles and captions come from the registry, so every table and figure is named one way;
the data source is appended to every caption ("Data: synthetic cohort, seed N.").
"""

from __future__ import annotations

from pathlib import Path

from pipeline import registry
from pipeline.exhibits.table import BuiltTable
from pipeline.io import write_csv, write_text


def caption(exhibit_id: str, data_label: str | None, detail: str = "") -> str:
    """The registry caption, what this instance shows (`detail`), and the data source
    (none for an exhibit drawn from no data)."""
    parts = [registry.entry(exhibit_id)["caption"], detail]
    if data_label is not None:
        parts.append(f"Data: {data_label}.")
    return " ".join(p for p in parts if p)


def markdown(title: str, caption_text: str, built: BuiltTable) -> str:
    lines = [
        f"**{title}:** {caption_text}",
        "",
        built.display.to_markdown(index=False, disable_numparse=True),
        "",
        *[f"- {note}" for note in built.notes],
    ]
    return "\n".join(lines) + "\n"


def _escape(text: str) -> str:
    for char in ("\\", "&", "%", "$", "#", "_", "{", "}"):
        text = text.replace(char, "\\" + char)
    return text


def latex(table_id: str, caption_text: str, built: BuiltTable) -> str:
    """A booktabs table (toprule / midrule / bottomrule) with caption and label."""
    frame = built.display.map(lambda v: _escape(str(v)))
    frame.columns = [_escape(str(c)) for c in frame.columns]
    body = frame.style.hide(axis="index").to_latex(
        hrules=True,
        caption=_escape(caption_text),
        label=f"tab:{table_id}",
        column_format="l" * frame.shape[1],
        position="htbp",
    )
    notes = "".join(f"% {note}\n" for note in built.notes)
    return notes + body


def write_table(table_id: str, built: BuiltTable, data_label: str, prefix: Path) -> None:
    """reports/tables/<id>.md, .tex and .csv (CSV: the thesis layout, one header row)."""
    text = caption(table_id, data_label)
    write_text(prefix.with_suffix(".md"), markdown(registry.title(table_id), text, built))
    write_text(prefix.with_suffix(".tex"), latex(table_id, text, built))
    write_csv(prefix.with_suffix(".csv"), built.display)
