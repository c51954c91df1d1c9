"""Render a built table as Markdown, LaTeX (booktabs) and CSV, with its caption."""

from __future__ import annotations

from pathlib import Path

from pipeline.io import write_csv, write_text
from pipeline.tables import BuiltTable


def title(table_id: str, label: str | None = None) -> str:
    """'Table 5.1' for a thesis table, or the registry's label for one the thesis lacks."""
    return label or "Table " + table_id.removeprefix("table_").replace("_", ".")


def figure_title(figure_id: str) -> str:
    """'Figure 5.2' for fig_5_2."""
    return "Figure " + figure_id.removeprefix("fig_").replace("_", ".")


def markdown(table_id: str, caption: str, built: BuiltTable, label: str | None = None) -> str:
    lines = [
        f"**{title(table_id, label)}:** {caption}",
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


def latex(table_id: str, caption: str, built: BuiltTable) -> str:
    """A booktabs table (toprule / midrule / bottomrule) with caption and label."""
    frame = built.display.map(lambda v: _escape(str(v)))
    frame.columns = [_escape(str(c)) for c in frame.columns]
    body = frame.style.hide(axis="index").to_latex(
        hrules=True,
        caption=_escape(caption),
        label=f"tab:{table_id}",
        column_format="l" * frame.shape[1],
        position="htbp",
    )
    notes = "".join(f"% {note}\n" for note in built.notes)
    return notes + body


def write_all(
    table_id: str, caption: str, built: BuiltTable, prefix: Path, label: str | None = None
) -> None:
    """reports/tables/<id>.md, .tex and .csv (CSV: the thesis layout, one header row)."""
    write_text(prefix.with_suffix(".md"), markdown(table_id, caption, built, label))
    write_text(prefix.with_suffix(".tex"), latex(table_id, caption, built))
    write_csv(prefix.with_suffix(".csv"), built.display)


def caption_with_source(caption: str, data_label: str) -> str:
    return f"{caption} Data: {data_label}."
