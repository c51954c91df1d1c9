"""The HTML report: the thesis's claims and their verdicts, the ledger, every table by
chapter with its caption, provenance.

A self-contained page (no scripts, CSS inline) rather than Snakemake's ``--report``:
Snakemake's report records run times and dates, so two runs would never be byte-identical,
and a page laid out like the thesis reads better for a reviewer.
"""

from __future__ import annotations

import base64
import html
import subprocess
from importlib import metadata, resources
from pathlib import Path

import jinja2
import pandas as pd
import yaml

from pipeline import registry
from pipeline.exhibits.render import caption
from pipeline.ingest.sources import input_warnings, simulated_roles
from pipeline.reproduction import claims as claims_module
from pipeline.reproduction import ledger as ledger_module

PACKAGES = (
    "numpy",
    "scipy",
    "pandas",
    "statsmodels",
    "pandera",
    "pyarrow",
    "matplotlib",
    "snakemake",
    "pymc",
    "arviz",
    "baycomp",
    "pingouin",
    "deap",
)
CHAPTERS = {
    "4": "Chapter 4: policy models",
    "5": "Chapter 5: HRC experiments",
    "6": "Chapter 6: car assembly",
    "A": "Appendix A: ANOVA tables",
}


def _html_table(frame: pd.DataFrame, heading: str | None = None) -> str:
    """A booktabs-looking HTML table; numbers right-aligned."""
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in frame.columns)
    body = []
    for row in frame.itertuples(index=False):
        cells = []
        for column, value in zip(frame.columns, row, strict=True):
            text = "" if pd.isna(value) else str(value)
            numeric = (
                column != "table"
                and text.replace(".", "", 1).replace("-", "", 1).replace("e", "", 1).isdigit()
            )
            css = ' class="num"' if numeric else ""
            if text in ("match", "differs"):
                css = f' class="verdict-{text}"'
            cells.append(f"<td{css}>{html.escape(text)}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    cap = f"<caption>{heading}</caption>" if heading else ""
    return f"<table>{cap}<thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def _image(path: Path) -> str:
    """A PNG embedded as base64, so the page stays one self-contained file; an animation
    is linked (relative to reports/), not embedded, to keep the page small."""
    if path.suffix != ".png":
        return f"{path.parent.name}/{path.name}"
    return f"data:image/png;base64,{base64.b64encode(path.read_bytes()).decode()}"


def _numbered(entry: dict) -> bool:
    """A table or figure the thesis numbers (the project's own exhibits carry a label)."""
    return "label" not in entry


def _figure_item(entry: dict, figures_dir: Path) -> dict:
    """A figure under its title; its caption is the one the image prints."""
    name = registry.title(entry["id"])
    fmt = entry.get("formats", registry.FIGURE_FORMATS)[0]
    image = _image(figures_dir / f"{entry['id']}.{fmt}")
    # The image prints its own caption with the data source its step names, so the page
    # shows only the title (the caption once, and no second, page-wide source beside it).
    alt = html.escape(f"{name}: {caption(entry['id'], None)}")
    return {
        "id": entry["id"],
        "title": name,
        "html": f'<figure><img src="{image}" alt="{alt}" style="max-width:100%">'
        f"<figcaption><strong>{html.escape(name)}</strong></figcaption></figure>",
        "notes": [],
        "compared": None,
        "numbers": "",
        "target": f"reports/figures/{entry['id']}.{fmt}",
    }


def _table_item(markdown_path: Path, compared: str, numbers: str = "") -> dict:
    """A rendered table: its CSV, the caption and notes of its Markdown (which name its data
    source), and what the ledger found for it."""
    frame = pd.read_csv(markdown_path.with_suffix(".csv"), dtype=str, keep_default_na=False)
    first = markdown_path.read_text().splitlines()[0]  # "**Title:** caption"
    label, _, text = first.removeprefix("**").partition(":** ")
    return {
        "id": markdown_path.stem,
        "title": label,
        "html": _html_table(frame, f"<strong>{html.escape(label)}:</strong> {html.escape(text)}"),
        "notes": _notes(markdown_path),
        "compared": compared,
        "numbers": numbers,
        "target": f"reports/tables/{markdown_path.stem}.md",
    }


def _notes(markdown_path: Path) -> list[str]:
    return [ln[2:] for ln in markdown_path.read_text().splitlines() if ln.startswith("- ")]


def _commit(project: Path) -> str:
    try:
        head = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=project, capture_output=True, text=True, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=project,
            capture_output=True,
            text=True,
            check=True,
        ).stdout
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"
    return head + (" (with uncommitted changes)" if dirty.strip() else "")


COMPARED_COLUMNS = ["row", "column", "printed", "recomputed", "difference", "verdict", "kind"]


def _compared(comparisons_dir: Path, entry: dict) -> tuple[str, str]:
    """What the comparison found for a table: the counts per verdict, and every printed
    number beside the recomputed one with its verdict and kind (an HTML table)."""
    if not registry.compared(entry):
        return "none (nothing printed to compare)", ""
    frame = pd.read_csv(comparisons_dir / f"{entry['id']}.csv", dtype={"printed": str})
    counts = frame["verdict"].value_counts()
    if frame.empty:
        return "none", ""
    shown = frame[COMPARED_COLUMNS].assign(
        recomputed=frame["recomputed"].map(lambda v: "" if pd.isna(v) else f"{v:.6g}"),
        difference=frame["difference"].map(lambda v: "" if pd.isna(v) else f"{v:+.3g}"),
    )
    return ", ".join(f"{n} {v}" for v, n in counts.items()), _html_table(shown)


def exhibit_anchors() -> dict[str, str]:
    """data/reported table key -> the id of the exhibit that prints it (its anchor)."""
    anchors = {}
    for entry in registry.tables().values():
        keys = entry["reported"] if isinstance(entry["reported"], list) else [entry["reported"]]
        for key in keys:
            anchors.setdefault(key, entry["id"])
    return anchors


def _claims_html(claims: pd.DataFrame, anchors: dict[str, str]) -> str:
    """The claims table: verdict first, each claim's evidence linked to its exhibits."""
    rows = []
    for c in claims.fillna("").itertuples(index=False):
        tables = [t for t in c.tables.split("; ") if t]
        links = ", ".join(
            f'<a href="#{anchors[t]}">{html.escape(t)}</a>' if t in anchors else html.escape(t)
            for t in tables
        )
        css = "claim-" + c.verdict.split()[0]
        detail = "; ".join(x for x in (c.why, c.note) if x)
        rows.append(
            f'<tr id="claim-{html.escape(c.id)}"><td class="{css}">{html.escape(c.verdict)}</td>'
            f'<td>{html.escape(c.claim)}<div class="notes">{html.escape(c.section)}'
            f"{' &middot; ' + html.escape(detail) if detail else ''}</div></td>"
            f"<td>{html.escape(c.thesis_numbers)}</td><td>{html.escape(c.simulation)}</td>"
            f"<td>{links}</td></tr>"
        )
    head = "".join(
        f"<th>{h}</th>"
        for h in ("Verdict", "Claim", "Thesis's own numbers", "Simulation", "Evidence")
    )
    return f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(rows)}</tbody></table>"


def build(
    *,
    tables_dir: Path,
    figures_dir: Path,
    comparisons_dir: Path,
    ledger_csv: Path,
    claims_csv: Path,
    config: dict,
    sources: list[dict],
    data_label: str,
) -> str:
    """The report page as a string: the claims' verdicts, the ledger's summary, every
    registry exhibit by chapter (the thesis's tables, its figures, then the project's own
    exhibits), provenance."""
    ledger = pd.read_csv(ledger_csv, dtype={"table": str, "printed": str})
    claims = pd.read_csv(claims_csv, dtype=str, keep_default_na=False)
    chapters = []
    for key, name in CHAPTERS.items():
        figures = [f for f in registry.figures().values() if f["chapter"] == key]
        tables = [e for e in registry.tables().values() if e["chapter"] == key]
        items = []
        for thesis in (True, False):  # the thesis's own tables and figures, then the project's
            items += [
                _table_item(tables_dir / f"{e['id']}.md", *_compared(comparisons_dir, e))
                for e in tables
                if _numbered(e) == thesis
            ]
            items += [_figure_item(e, figures_dir) for e in figures if _numbered(e) == thesis]
        if items:
            chapters.append({"name": name, "tables": items})
    summary = ledger_module.summary(ledger).reset_index()
    inconsistent = ledger_module.inconsistencies(ledger)
    dz = ledger_module.dz_diagnostics(ledger)
    provenance = {
        "commit": _commit(Path.cwd()),
        "config": html.escape(yaml.safe_dump(config, sort_keys=False)),
        "inputs": _html_table(
            pd.DataFrame(sources, columns=["role", "path", "kind", "rows", "sha256"]).assign(
                warnings=["; ".join(r.get("warnings", [])) for r in sources]
            )
        ),
        "packages": _html_table(
            pd.DataFrame({"package": PACKAGES, "version": [metadata.version(p) for p in PACKAGES]})
        ),
    }
    template = jinja2.Template(
        resources.files("pipeline.report").joinpath("templates/report.html.j2").read_text(),
        autoescape=False,
        undefined=jinja2.StrictUndefined,
    )
    return template.render(
        title="A Novel Decision-Making Architecture for Human-Robot Collaboration",
        data_label=html.escape(data_label),
        simulated=simulated_roles(sources),
        input_warnings=[html.escape(w) for w in input_warnings(sources)],
        chapters=chapters,
        claims=_claims_html(claims, exhibit_anchors()),
        claim_counts=_html_table(claims_module.counts(claims)),
        n_claims=len(claims),
        ledger_summary=_html_table(summary),
        n_inconsistent=len(inconsistent),
        inconsistencies=_html_table(inconsistent),
        dz=_html_table(dz),
        provenance=provenance,
    )
