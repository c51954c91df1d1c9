"""Writing the exhibits of a step that has a rule of its own (Chapter 4, the closed loop):
the step builds its artefacts by builder name, the registry names the exhibit each one is
(`registry.by_id`), and this writes each where the rule's outputs say."""

from __future__ import annotations

import argparse
from collections.abc import Callable, Mapping
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from pipeline import registry
from pipeline.exhibits.figure_files import save_figure
from pipeline.exhibits.render import write_table
from pipeline.exhibits.table import BuiltTable
from pipeline.io import write_csv
from pipeline.reproduction.compare import compare

# A step's artefact: a table; a figure, alone or with the words that say which trial or
# moment it shows; or an animation, a function that writes it to the path it is given.
Artefact = BuiltTable | plt.Figure | tuple[plt.Figure, str] | Callable[[Path], None]


def write_rule_exhibits(
    rule: str,
    built: Mapping[str, Artefact],
    args: argparse.Namespace,
    *,
    label: str | None = None,
    reported: pd.DataFrame | None = None,
) -> None:
    """Write every exhibit `rule` builds: tables under args.tables_dir (and, for a table
    with printed numbers, its comparison under args.comparisons_dir: kind data, the motion
    cohort is not calibrated to them), figures and animations under args.figures_dir. The
    captions name `label` (args.data_label unless given; none for an entry drawn from no
    data)."""
    label = args.data_label if label is None else label
    for exhibit_id, artefact in registry.by_id(rule, built).items():
        entry = registry.entry(exhibit_id)
        if isinstance(artefact, BuiltTable):
            write_table(exhibit_id, artefact, label, Path(args.tables_dir) / exhibit_id)
            if registry.compared(entry):
                keys = entry["reported"]
                compared = pd.concat([compare(reported, key, artefact.values) for key in keys])
                write_csv(Path(args.comparisons_dir) / f"{exhibit_id}.csv", compared)
            continue
        prefix = Path(args.figures_dir) / exhibit_id
        if callable(artefact):
            artefact(prefix.with_suffix("." + entry["formats"][0]))
            continue
        fig, detail = artefact if isinstance(artefact, tuple) else (artefact, "")
        save_figure(fig, exhibit_id, None if entry.get("data") == "none" else label, prefix, detail)
