"""The few lines a finished run ends with: what was built, where to look, what matched."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from pipeline import registry
from pipeline.reproduction.ledger import summary


def run_summary(reports: Path) -> str:
    """Counts of the exhibits on disk, the report's path and the ledger's verdicts per kind."""
    built = {
        kind: sum(all(Path(p).exists() for p in registry.outputs(e)) for e in entries.values())
        for kind, entries in (("tables", registry.tables()), ("figures", registry.figures()))
    }
    lines = [
        f"Built {built['tables']}/{len(registry.tables())} tables and "
        f"{built['figures']}/{len(registry.figures())} figures in {reports}/.",
    ]
    if (reports / "report.html").exists():
        lines.append(f"Report: {reports / 'report.html'} (ledger: {reports / 'ledger.md'})")
    claims_csv = reports / "claims.csv"
    if claims_csv.exists():
        found = pd.read_csv(claims_csv, dtype=str).verdict.value_counts()
        lines.append(
            f"Claims ({int(found.sum())}, reports/claims.csv): "
            + ", ".join(f"{n} {v}" for v, n in found.items())
        )
    ledger_csv = reports / "ledger.csv"
    if ledger_csv.exists():
        counts = summary(pd.read_csv(ledger_csv, dtype={"table": str, "printed": str}))
        lines.append("Ledger, numbers per kind:")
        for kind, row in counts.iterrows():
            verdicts = ", ".join(f"{n} {v}" for v, n in row.items() if n)
            lines.append(f"  {kind}: {verdicts}")
    return "\n".join(lines)
